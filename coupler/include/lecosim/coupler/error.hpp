// lecosim::coupler - the two kinds of checks (see docs/coupler.md, "Checks"):
//  * user errors: always on, throw InputError naming the keyword, the value and the valid range;
//  * internal invariants: plain assert (debug builds only).
#pragma once

#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

namespace lecosim::coupler {

/// A wrong input from a user or an adapter (bad parameter, unknown model name, particle outside
/// the grid, mismatching mesh, ...). The message says what was given and what is allowed.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Shortest round-trip decimal form of a double, for error messages.
std::string formatValue(double value);

/// "(x, y, z)" of three doubles, each as formatValue.
std::string formatVector(const double* v);

/// Throws InputError("<keyword> = <value>: <rule>").
[[noreturn]] inline void failInput(const std::string& keyword, const std::string& value,
                                   const std::string& rule) {
  throw InputError(keyword + " = " + value + ": " + rule);
}

/// failInput unless `ok`. The arguments are built either way: in per-call checks write
/// `if (!ok) failInput(...)` so that a passing check allocates nothing.
inline void requireInput(bool ok, const std::string& keyword, const std::string& value,
                         const std::string& rule) {
  if (!ok) failInput(keyword, value, rule);
}

/// Whether an interval end belongs to the valid range.
enum class Bound { closed, open };

/// Checks lower <= value <= upper (or < for open ends); NaN always fails. `unit` is the SI unit,
/// "-" for dimensionless. Message: "gasDensity = -1 [kg/m^3]: must lie in (0, inf)".
void requireRange(const std::string& keyword, double value, double lower, double upper,
                  const std::string& unit, Bound lowerBound = Bound::closed,
                  Bound upperBound = Bound::closed);

inline constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace lecosim::coupler

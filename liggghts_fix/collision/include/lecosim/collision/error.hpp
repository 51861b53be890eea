#pragma once
// Errors of the collision engine. User errors (bad parameters, bad particle data) are exceptions
// that name the parameter, the value and the rule; they are always on. Internal invariants are
// plain assert()s (debug builds only).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lecosim::collision {

/// Base class of every error the engine throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parameter outside its valid range: "<name> = <value> is invalid: must be <rule>".
class ParameterError : public Error {
 public:
  ParameterError(const std::string& name, double value, const std::string& rule);
  ParameterError(const std::string& name, const std::string& value, const std::string& rule);
  const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
};

/// Particle data that the engine cannot start from (overlapping pair, particle behind a wall, ...).
/// particles() lists the indices (in the caller's arrays) of the particles concerned, if any.
class StateError : public Error {
 public:
  explicit StateError(const std::string& what, std::vector<long> particles = {})
      : Error(what), particles_(std::move(particles)) {}
  const std::vector<long>& particles() const noexcept { return particles_; }

 private:
  std::vector<long> particles_;
};

/// Throws ParameterError unless lo <= value <= hi (NaN fails).
void check_range(const std::string& name, double value, double lo, double hi);
/// Throws ParameterError unless value > 0 and finite.
void check_positive(const std::string& name, double value);

}  // namespace lecosim::collision

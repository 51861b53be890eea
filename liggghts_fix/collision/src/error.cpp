#include "lecosim/collision/error.hpp"

#include <cmath>
#include <sstream>

namespace lecosim::collision {

namespace {
std::string format_value(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

ParameterError::ParameterError(const std::string& name, double value, const std::string& rule)
    : ParameterError(name, format_value(value), rule) {}

ParameterError::ParameterError(const std::string& name, const std::string& value, const std::string& rule)
    : Error(name + " = " + value + " is invalid: must be " + rule), name_(name) {}

void check_range(const std::string& name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw ParameterError(name, value, "in [" + format_value(lo) + ", " + format_value(hi) + "]");
  }
}

void check_positive(const std::string& name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) throw ParameterError(name, value, "> 0 and finite");
}

}  // namespace lecosim::collision

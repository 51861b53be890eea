#include "lecosim/coupler/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lecosim::coupler {

std::string formatValue(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {  // shortest form that reads back
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string formatVector(const double* v) {
  return "(" + formatValue(v[0]) + ", " + formatValue(v[1]) + ", " + formatValue(v[2]) + ")";
}

void requireRange(const std::string& keyword, double value, double lower, double upper,
                  const std::string& unit, Bound lowerBound, Bound upperBound) {
  const bool aboveLower = lowerBound == Bound::closed ? value >= lower : value > lower;
  const bool belowUpper = upperBound == Bound::closed ? value <= upper : value < upper;
  if (aboveLower && belowUpper) return;
  const std::string range = (lowerBound == Bound::closed ? "[" : "(") + formatValue(lower) + ", " +
                            formatValue(upper) + (upperBound == Bound::closed ? "]" : ")");
  requireInput(false, keyword, formatValue(value) + " [" + unit + "]", "must lie in " + range);
}

}  // namespace lecosim::coupler

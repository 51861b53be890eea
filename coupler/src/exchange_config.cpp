// ExchangeConfig: validation, the echo of every parameter, and the selection of its models.
#include <iterator>
#include <sstream>

#include "lecosim/coupler/exchange.hpp"

namespace lecosim::coupler {
namespace {

// The scalar parameters of ExchangeConfig: one table drives validate() and describe().
struct ScalarParameter {
  const char* keyword;
  const char* unit;
  double lower, upper;
  Bound lowerBound, upperBound;
  double (*value)(const ExchangeConfig&);
  const char* meaning;
};

Span<const ScalarParameter> scalarParameters() {
  static constexpr ScalarParameter table[] = {
      {"gasDensity", "kg/m^3", 0.0, infinity, Bound::open, Bound::open,
       [](const ExchangeConfig& c) { return c.gasDensity; }, "rho_g, gas density (Table 1)"},
      {"gasViscosity", "Pa s", 0.0, infinity, Bound::open, Bound::open,
       [](const ExchangeConfig& c) { return c.gasViscosity; }, "mu_g, gas viscosity (Table 1)"},
      {"minGasFraction", "-", 0.0, 1.0, Bound::open, Bound::open,
       [](const ExchangeConfig& c) { return c.minGasFraction; },
       "lower clamp of eps_g (default: FCC packing 1 - pi/(3 sqrt 2))"},
      {"maxGasFraction", "-", 0.0, 1.0, Bound::open, Bound::closed,
       [](const ExchangeConfig& c) { return c.maxGasFraction; }, "upper clamp of eps_g"},
      {"nu", "-", 0.0, 1.0 / fccPackingFraction, Bound::open, Bound::closed,
       [](const ExchangeConfig& c) { return c.porosityParameters.nu; },
       "eq. (19)-(20) packing factor (porosity B)"},
      {"depth", "m", 0.0, infinity, Bound::closed, Bound::open,
       [](const ExchangeConfig& c) { return c.porosityParameters.depth; },
       "eq. (18) slab depth, 0 = each particle's d_p (porosity XuYu)"},
      {"smoothingLength", "m", 0.0, infinity, Bound::closed, Bound::open,
       [](const ExchangeConfig& c) { return c.smoothingLength; },
       "standard deviation of the smoothing kernel per direction (smoothing diffusion)"},
  };
  return {table, std::size(table)};
}

}  // namespace

void ExchangeConfig::validate() const {
  for (const ScalarParameter& p : scalarParameters()) {
    requireRange(p.keyword, p.value(*this), p.lower, p.upper, p.unit, p.lowerBound, p.upperBound);
  }
  requireInput(minGasFraction < maxGasFraction, "minGasFraction", formatValue(minGasFraction),
               "must be below maxGasFraction = " + formatValue(maxGasFraction));
}

std::string ExchangeConfig::describe() const {
  const ExchangeConfig defaults;
  std::ostringstream out;
  out << "lecosim::coupler exchange parameters:\n";
  const auto model = [&](const char* keyword, const std::string& value, const std::string& valid) {
    out << "  " << keyword << " = " << value << "  (one of: " << valid << ")\n";
  };
  model("dragLaw", dragLaw, joinedNames(dragLaws().names()));
  model("porosity", porosity, joinedNames(porosityStrategies().names()));
  model("solidsAveraging", solidsAveraging, joinedNames(averagingSchemes().names()));
  model("interpolation", interpolation, joinedNames(averagingSchemes().names()));
  model("smoothing", smoothing, joinedNames(smoothings().names()));
  model("coupling", coupling, joinedNames(couplings().names()));
  for (const ScalarParameter& p : scalarParameters()) {
    out << "  " << p.keyword << " = " << formatValue(p.value(*this)) << " [" << p.unit << "]  "
        << (p.lowerBound == Bound::closed ? "[" : "(") << formatValue(p.lower) << ", "
        << formatValue(p.upper) << (p.upperBound == Bound::closed ? "]" : ")") << ", default "
        << formatValue(p.value(defaults)) << ": " << p.meaning << "\n";
  }
  out << "  shearForce = " << (shearForce ? "on" : "off")
      << "  (default off): V_p div(tau) of eq. (1)\n";
  out << "  pressureGradientForce = " << (pressureGradientForce ? "on" : "off")
      << "  (default on): - V_p grad P of eq. (1)\n";
  return out.str();
}

ExchangeModels ExchangeModels::fromConfig(const ExchangeConfig& config) {
  return {dragLaws().create(config.dragLaw),
          porosityStrategies().create(config.porosity, config.porosityParameters),
          averagingSchemes("solidsAveraging").create(config.solidsAveraging),
          averagingSchemes("interpolation").create(config.interpolation),
          smoothings().create(config.smoothing, config.smoothingLength),
          couplings().create(config.coupling)};
}

}  // namespace lecosim::coupler

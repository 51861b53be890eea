// lecosim::coupler - interphase momentum transfer coefficient beta (drag laws).
//
// A drag law is a formula, nothing else: the particle loop lives in Exchange. Every law returns
// beta / eps_s [kg m^-3 s^-1], the factor of eq. (1)'s drag force on one particle,
//     F_drag = V_p * (beta / eps_s) * (v_g - v_p)                                     (eq. 1)
// which stays finite for an isolated particle (eps_s -> 0), where beta itself vanishes.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

#include "lecosim/coupler/fast_math.hpp"
#include "lecosim/coupler/registry.hpp"

namespace lecosim::coupler {

/// Local state a drag law needs; all SI.
struct DragInput {
  double gasFraction;   ///< eps_g = 1 - eps_s at the particle [-], in (0, 1]
  double slipSpeed;     ///< |v_g - v_p| [m/s], >= 0
  double diameter;      ///< d_p [m], > 0
  double gasDensity;    ///< rho_g [kg/m^3], > 0
  double gasViscosity;  ///< mu_g [Pa s], > 0
};

/// A batch of particles in one gas, as arrays of `count` values each (what the exchange passes).
struct DragBatch {
  const double* gasFraction;  ///< eps_g at each particle [-], in (0, 1]
  const double* slipSpeed;    ///< |v_g - v_p| [m/s], >= 0
  const double* diameter;     ///< d_p [m], > 0
  double gasDensity;          ///< rho_g [kg/m^3], > 0
  double gasViscosity;        ///< mu_g [Pa s], > 0
  std::size_t count;
};

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  /// beta / eps_s [kg m^-3 s^-1], finite and >= 0 for every valid input (zero slip included).
  virtual double betaOverSolidsFraction(const DragInput& in) const = 0;
  /// beta / eps_s of each particle of `batch` into out[0, count): the formula above, particle by
  /// particle. A law may override it with a loop the compiler vectorises; it must give the same
  /// values as the formula.
  virtual void batchBetaOverSolidsFraction(const DragBatch& batch, double* out) const;
};

/// beta [kg m^-3 s^-1] of eq. (4): eps_s * (beta / eps_s).
inline double beta(const DragLaw& law, const DragInput& in) {
  return (1.0 - in.gasFraction) * law.betaOverSolidsFraction(in);
}

/// Particle Reynolds number, eq. (6): Re_p = d_p rho_g |v_g - v_p| / mu_g.
inline double particleReynolds(const DragInput& in) {
  return in.diameter * in.gasDensity * in.slipSpeed / in.gasViscosity;
}

/// Rowe's drag coefficient, eq. (5), times Re_p (finite at Re_p = 0):
///   C_D Re_p = 24 / eps_g [1 + 0.15 (eps_g Re_p)^0.687]   if eps_g Re_p < 1000
///            = 0.44 Re_p                                    otherwise.
inline double roweDragCoefficientTimesReynolds(double reynolds, double gasFraction) {
  const double dilute = gasFraction * reynolds;  // (1 - eps_s) Re_p of eq. (5)
  // x^0.687 by powPositive (fast_math.hpp: no call, no branch, to < 7e-15 relative here), the
  // largest cost of the drag law evaluated for every particle every step. Below the smallest
  // normal double (zero slip included) the power is 0: 0.15 x^0.687 < 1e-210 there, and ln 0
  // would raise the divide-by-zero trap OpenFOAM arms (FOAM_SIGFPE). Both sides are computed and
  // one selected, so that a loop over particles vectorises.
  const double anyPower = powPositive(dilute >= DBL_MIN ? dilute : DBL_MIN, 0.687);
  const double power = dilute >= DBL_MIN ? anyPower : 0.0;
  const double low = 24.0 / gasFraction * (1.0 + 0.15 * power);
  return dilute < 1000.0 ? low : 0.44 * reynolds;
}

/// Rowe's C_D itself, eq. (5) (infinite at Re_p = 0; for tests and output only).
double roweDragCoefficient(double reynolds, double gasFraction);

/// "WenYu": Wen & Yu, eq. (4), with Rowe's C_D (eq. 5):
///   beta / eps_s = 3/4 C_D eps_g rho_g |v_g - v_p| / d_p * eps_g^-2.65
///                = 3/4 (C_D Re_p) eps_g^-1.65 mu_g / d_p^2.
/// Correlated for 0.01 <= eps_s <= 0.63.
class WenYu final : public DragLaw {
 public:
  double betaOverSolidsFraction(const DragInput& in) const override;
  void batchBetaOverSolidsFraction(const DragBatch& batch, double* out) const override;
  /// The formula itself, inline: 3/4 (C_D Re_p) eps_g^-1.65 mu_g/d_p^2 with Rowe's C_D Re_p of
  /// eq. (5) written out, i.e. 18 mu_g/d_p^2 eps_g^-2.65 (1 + 0.15 (eps_g Re_p)^0.687) below
  /// eps_g Re_p = 1000 and 0.33 Re_p eps_g mu_g/d_p^2 eps_g^-2.65 above: one power of eps_g and
  /// no division by it (powPositive; both sides computed and one selected, see roweDrag...).
  static double formula(double gasFraction, double slipSpeed, double diameter, double gasDensity,
                        double gasViscosity) {
    const double reynolds = diameter * slipSpeed * (gasDensity / gasViscosity);  // eq. (6)
    const double dilute = gasFraction * reynolds;
    const double anyPower = powPositive(dilute >= DBL_MIN ? dilute : DBL_MIN, 0.687);
    const double power = dilute >= DBL_MIN ? anyPower : 0.0;
    const double viscous = gasViscosity / (diameter * diameter) * powPositive(gasFraction, -2.65);
    const double low = 18.0 * viscous * (1.0 + 0.15 * power);
    const double high = 0.33 * reynolds * gasFraction * viscous;
    return dilute < 1000.0 ? low : high;
  }
};

/// "Gidaspow": Ergun for eps_g < 0.8, Wen-Yu (eq. 4-6) above:
///   beta / eps_s = 150 eps_s mu_g / (eps_g d_p^2) + 1.75 rho_g |v_g - v_p| / d_p.
/// (Discontinuous at eps_g = 0.8, as published.)
class Gidaspow final : public DragLaw {
 public:
  double betaOverSolidsFraction(const DragInput& in) const override;
  static constexpr double ergunLimit = 0.8;  ///< eps_g below which Ergun applies [-]
};

/// Built-in drag laws: "Gidaspow", "WenYu".
Registry<DragLaw> dragLaws();

}  // namespace lecosim::coupler

// The drag law's log, exp and pow (fast_math.hpp) against the C library over the ranges the drag
// law uses them in, and the batched drag law against the formula particle by particle.
#include <cfloat>
#include <limits>

#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// n points log-uniformly spaced in [lo, hi], then n uniformly random ones in [lo, hi]
std::vector<double> samples(double lo, double hi, int n, unsigned seed) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(lo * std::pow(hi / lo, double(i) / (n - 1)));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) x.push_back(lo + (hi - lo) * unit(rng));
  return x;
}

TEST(FastMath, LogMatchesTheLibraryOverAllPositiveNormalDoubles) {
  double worstRelative = 0.0, worstAbsolute = 0.0;
  for (double x : samples(DBL_MIN, DBL_MAX, 200000, 1)) {
    const double reference = std::log(x);
    if (std::abs(reference) > 0.1)
      worstRelative = std::max(worstRelative, relativeError(logPositive(x), reference));
  }
  for (double x : samples(0.9, 1.1, 200000, 2))  // near 1, where log x -> 0: absolute
    worstAbsolute = std::max(worstAbsolute, std::abs(logPositive(x) - std::log(x)));
  EXPECT_LT(worstRelative, 4e-16);
  EXPECT_LT(worstAbsolute, 4e-17);
  EXPECT_EQ(logPositive(1.0), 0.0);
}

TEST(FastMath, ExpMatchesTheLibraryAndSaturates) {
  double worst = 0.0;
  for (double y : samples(1e-300, 709.78, 100000, 3)) {
    worst = std::max(worst, relativeError(expBounded(y), std::exp(y)));
    if (y < 708.0) worst = std::max(worst, relativeError(expBounded(-y), std::exp(-y)));
  }
  EXPECT_LT(worst, 4e-16);
  EXPECT_EQ(expBounded(0.0), 1.0);
  EXPECT_EQ(expBounded(710.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(expBounded(-709.0), 0.0);  // std::exp is subnormal there
  EXPECT_TRUE(std::isnan(expBounded(std::nan(""))));
}

TEST(FastMath, PowersOfTheDragLawMatchStdPow) {
  // Rowe's (eps_g Re)^0.687, eps_g Re in (0, 1000) (eq. 5), and Wen-Yu's eps_g^-2.65 (eq. 4 with
  // eq. 5's 24/eps_g) for eps_g from 1e-3 (far below any packing) to 1; the bound
  // (1 + |a ln x|) 4e-16 of fast_math.hpp
  double worstRowe = 0.0, worstWenYu = 0.0, worstTiny = 0.0;
  for (double x : samples(1e-10, 1000.0, 200000, 4))
    worstRowe = std::max(worstRowe, relativeError(powPositive(x, 0.687), std::pow(x, 0.687)));
  for (double eps : samples(1e-3, 1.0, 200000, 5))
    worstWenYu = std::max(worstWenYu, relativeError(powPositive(eps, -2.65), std::pow(eps, -2.65)));
  for (double x : samples(DBL_MIN, 1e-10, 100000, 6))  // |a ln x| up to 487
    worstTiny = std::max(worstTiny, relativeError(powPositive(x, 0.687), std::pow(x, 0.687)));
  EXPECT_LT(worstRowe, 7e-15);
  EXPECT_LT(worstWenYu, 8e-15);
  EXPECT_LT(worstTiny, 2e-13);
  EXPECT_EQ(powPositive(1.0, 0.687), 1.0);
}

TEST(FastMath, BatchedDragLawIsTheFormulaParticleByParticle) {
  // batches of every length up to 70 (the vector loop's remainder included), slips from rest to
  // eps Re beyond Rowe's 1000, gas fractions from the packing to 1: bit for bit
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& name : dragLaws().names()) {
    const auto law = dragLaws().create(name);
    for (std::size_t n = 1; n <= 70; ++n) {
      std::vector<double> eps(n), slip(n), d(n), out(n);
      for (std::size_t i = 0; i < n; ++i) {
        eps[i] = 0.26 + 0.74 * unit(rng);
        slip[i] = i % 7 == 0 ? 0.0 : std::pow(10.0, -6.0 + 8.0 * unit(rng));
        d[i] = 1e-4 + 3e-3 * unit(rng);
      }
      law->batchBetaOverSolidsFraction({eps.data(), slip.data(), d.data(), 1.28, 1.7e-5, n},
                                       out.data());
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(out[i], law->betaOverSolidsFraction({eps[i], slip[i], d[i], 1.28, 1.7e-5}))
            << name << " n " << n << " i " << i;
    }
  }
}

}  // namespace
}  // namespace lecosim::coupler

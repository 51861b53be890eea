// lecosim::coupler - log, exp and pow of positive arguments without branches or calls, for the drag
// laws evaluated for every particle every step (Wen-Yu's eps_g^-2.65, Rowe's (eps_g Re)^0.687).
// Written so that a loop over a batch of particles vectorises (64-bit integer and double
// operations only, selects instead of branches). Accuracy against the C library (tested over the
// ranges the drag law uses, tests/unit/coupler/test_fast_math.cpp):
//   logPositive(x): x a positive normal double; relative error < 4e-16 for |log x| > 0.1, absolute
//     error < 4e-17 near x = 1;
//   expBounded(y): relative error < 4e-16 for y in [-708.39, 709.78]; 0 below (where e^y is
//     subnormal), +inf above, NaN for NaN;
//   powPositive(x, a) = expBounded(a logPositive(x)): relative error < (1 + |a log x|) 4e-16,
//     i.e. < 7e-15 for Rowe's x^0.687 with x in [1e-10, 1000] and < 8e-15 for Wen-Yu's eps^-2.65
//     with eps in [1e-3, 1] (measured: 2.3e-15 and 3.2e-15 at most).
// No floating-point exception is raised for a positive normal x or a finite y (OpenFOAM traps
// them), and none for x = 0 or subnormal, where the result is meaningless (the caller selects).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace lecosim::coupler {
namespace fastmath {

inline std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline double doubleOf(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// ln 2 in two parts: hi has 32 trailing zero bits, so k * hi is exact for |k| < 2^20
inline constexpr double ln2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000
inline constexpr double ln2Lo = 1.90821492927058770002e-10;
inline constexpr double log2e = 1.44269504088896338700e+00;
inline constexpr std::uint64_t exponentOne = 1023;                    // the exponent bias
inline constexpr std::uint64_t sqrtHalfBits = 0x3fe6a09e667f3bcdULL;  // sqrt(1/2)
inline constexpr double twoTo52 = 4503599627370496.0;        // 2^52, bits 0x4330000000000000
inline constexpr double roundingShift = 6755399441055744.0;  // 1.5 * 2^52
inline constexpr double lowest = -708.3964185322641;  // ln of the smallest normal double
inline constexpr double highest = 709.782712893384;   // ln of the largest double

}  // namespace fastmath

/// Natural logarithm of a positive normal double (see the top of this file).
inline double logPositive(double x) {
  using namespace fastmath;
  // x = 2^k m with m in [sqrt(1/2), sqrt(2)): u = k + 1023 from the bits of x / sqrt(1/2)
  const std::uint64_t bits = bitsOf(x);
  const std::uint64_t u = (bits - sqrtHalfBits + (exponentOne << 52)) >> 52;
  const double m = doubleOf(bits - (u << 52) + (exponentOne << 52));
  const double k = (doubleOf(u | bitsOf(twoTo52)) - twoTo52) - double(exponentOne);  // exact
  // log m = 2 atanh(s), s = (m - 1)/(m + 1), |s| <= 0.1716: the series 2 s sum z^j / (2j + 1),
  // z = s^2, to j = 9 (the next term is below 3e-17 of the sum); m - 1 is exact.
  const double f = m - 1.0;
  const double s = f / (2.0 + f), z = s * s;
  // sum_{j=0..8} z^j / (2j + 3) by Estrin's scheme (pairs, then z^2, z^4, z^8): a quarter of
  // Horner's chain of dependent operations, so that a loop of them is not bound by latency
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p01 = 1.0 / 3.0 + z * (1.0 / 5.0), p23 = 1.0 / 7.0 + z * (1.0 / 9.0),
               p45 = 1.0 / 11.0 + z * (1.0 / 13.0), p67 = 1.0 / 15.0 + z * (1.0 / 17.0);
  const double series = (p01 + z2 * p23) + z4 * (p45 + z2 * p67) + z8 * (1.0 / 19.0);
  const double logM = 2.0 * s + 2.0 * s * z * series;
  return k * ln2Hi + (logM + k * ln2Lo);
}

/// e^y (see the top of this file).
inline double expBounded(double y) {
  using namespace fastmath;
  // clamped to where e^y is a normal double; NaN stays NaN (std::max(NaN, b) is NaN, as std::min)
  const double inRange = std::min(std::max(y, lowest), highest);
  // y = k ln 2 + r, k the nearest integer to y / ln 2 (the 1.5 * 2^52 shift rounds), |r| <= 0.347
  const double shifted = inRange * log2e + roundingShift;
  const double k = shifted - roundingShift;
  const double r = (inRange - k * ln2Hi) - k * ln2Lo;
  // e^r by its Taylor series to r^13 (the rest is below 5e-18 of e^r), as 1 + (r + r^2 P(r)) with
  // P by Estrin's scheme (pairs, then r^2, r^4): a third of Horner's chain of dependent
  // operations, so that a loop of them is not bound by latency
  const double r2 = r * r, r4 = r2 * r2;
  const double c23 = 1.0 / 2.0 + r * (1.0 / 6.0), c45 = 1.0 / 24.0 + r * (1.0 / 120.0),
               c67 = 1.0 / 720.0 + r * (1.0 / 5040.0), c89 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
               c1011 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0),
               c1213 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const double P = (c23 + r2 * c45) + r4 * ((c67 + r2 * c89) + r4 * (c1011 + r2 * c1213));
  const double p = 1.0 + (r + r2 * P);
  // 2^k from the low bits of `shifted`, which hold k: (k - 1 + 1023) << 52 is the double 2^(k-1)
  // (k reaches 1024 near the top, where 2^k itself is no double), times 2
  const double halfScale = doubleOf((bitsOf(shifted) + (exponentOne - 1)) << 52);
  const double value = (p * halfScale) * 2.0;
  const double nonNegative = y < lowest ? 0.0 : value;
  return y > highest ? __builtin_inf() : nonNegative;
}

/// x^a for a positive normal x: e^(a ln x) (see the top of this file).
inline double powPositive(double x, double a) { return expBounded(a * logPositive(x)); }

}  // namespace lecosim::coupler

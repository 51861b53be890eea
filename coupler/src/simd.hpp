// lecosim::coupler (internal) - four doubles (or four 64-bit indices) as one value for the batch
// loops, and the clones of a function for AVX2 processors. GCC and Clang vector extensions: one
// AVX register in the AVX2 clone, two SSE2 registers in the default one. No contraction into FMA
// (the files using this are compiled with -ffp-contract=off: coupler/CMakeLists.txt), so every
// clone gives the same numbers.
#pragma once

#include <cstdint>

// (LECOSIM_NO_VECTOR_CLONES: the default clone only, e.g. to compare the two)
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && \
    !defined(LECOSIM_NO_VECTOR_CLONES)
#define LECOSIM_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define LECOSIM_VECTOR_CLONES
#endif

namespace lecosim::coupler::simd {

typedef double Four __attribute__((vector_size(32), aligned(32)));
typedef std::uint64_t FourIndices __attribute__((vector_size(32), aligned(32)));
typedef double FourUnaligned __attribute__((vector_size(32), aligned(8)));
typedef std::uint64_t FourIndicesUnaligned __attribute__((vector_size(32), aligned(8)));

inline FourIndices bitsOf(Four v) { return __builtin_bit_cast(FourIndices, v); }
inline Four load(const double* p) { return *reinterpret_cast<const FourUnaligned*>(p); }
inline void store(double* p, Four v) { *reinterpret_cast<FourUnaligned*>(p) = v; }
inline void store(std::uint64_t* p, FourIndices v) {
  *reinterpret_cast<FourIndicesUnaligned*>(p) = v;
}

}  // namespace lecosim::coupler::simd

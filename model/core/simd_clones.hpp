#pragma once
/// WTSIM_AVX2_CLONES: compile a hot loop function twice, for generic x86-64 (the build's
/// target) and for AVX2, and let the loader pick the AVX2 copy on CPUs that have it (GCC's
/// target_clones, an ifunc). The AVX2 copy only widens the vectors: FMA is not enabled and the
/// build is ISO C++ (-ffp-contract=off, no reassociation), so both copies perform the same
/// roundings in the same order and give bitwise equal results (tests/solver/test_vector_ops.cpp).
/// Only for loops over plain arrays (Eigen picks its packets at compile time and stays SSE2).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && !defined(WTSIM_NO_SIMD_CLONES)
#define WTSIM_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WTSIM_AVX2_CLONES
#endif

namespace wtsim::core {
/// Four doubles as one GCC vector (unaligned; vector types may alias their element type):
/// element-wise IEEE operations, one AVX or two SSE2 registers. For loops the vectoriser would
/// otherwise vectorise along the wrong index (with gathers) or not at all.
using Vec4 = double __attribute__((vector_size(32), aligned(8)));
inline const Vec4& at4(const double* p) { return *reinterpret_cast<const Vec4*>(p); }
inline Vec4& at4(double* p) { return *reinterpret_cast<Vec4*>(p); }
}  // namespace wtsim::core

// LX_AVX2_CLONE: the function is compiled twice, for AVX2 and for plain
// x86-64 (what Debian builds for), and the dynamic loader picks one by the
// CPU (GCC's target_clones, an ifunc). The "avx2" target enables neither
// FMA nor any reassociation, so both compute the same floats, bit for bit;
// only the instructions differ (three-operand VEX forms, roundss for floor,
// pmovzx for texel widening). Put on the tracer's per-hit functions, whose
// callees inline into each copy. Off for other compilers and CPUs.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define LX_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#else
#define LX_AVX2_CLONE
#endif

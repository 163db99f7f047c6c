#pragma once
//! Function multiversioning for the few hot SIMD loops (gravity walk sums,
//! SPH pair sums). A function marked VIRIAL_SIMD_CLONES is compiled for
//! x86-64-v4 (AVX-512), x86-64-v3 (AVX2 + FMA) and the generic baseline, and
//! the loader picks the best the CPU has (GCC target_clones, an ifunc), so one
//! binary runs everywhere and uses the wide vectors where they exist. The
//! price: the clones round differently (FMA, reduction order), so results agree
//! between machines to round-off, not bit for bit; on one machine they are
//! reproducible (restarts, thread counts).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define VIRIAL_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define VIRIAL_SIMD_CLONES
#endif

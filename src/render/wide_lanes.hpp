#pragma once
// The renderer's loops over packet lanes, compiled twice: for the baseline x86-64 the
// project builds for, and for AVX-512 (x86-64-v4), chosen once when the program loads
// (GCC's target_clones). The wide copy fills and reads Embree's 16-ray packets with
// whole-vector moves, which Embree's own 16-wide loads can take straight from the
// store buffer; lane by lane, each of those loads waits for 16 stores to land.
//
// Both copies compute the same pixels: the project builds with -ffp-contract=off and
// no -ffast-math, so the wider instructions do the same IEEE operations in the same
// order (the goldens are checked at threshold 0 on an AVX-512 machine).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) && \
    !defined(QUATRAY_NO_WIDE_LANES)
#define QUATRAY_WIDE_LANES __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define QUATRAY_WIDE_LANES
#endif

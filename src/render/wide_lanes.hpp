#pragma once
// The renderer's loops over packet lanes, compiled twice: for the baseline x86-64 the
// project builds for, and for AVX-512 (x86-64-v4), chosen once when the program loads
// (GCC's target_clones). The wide copy fills and reads Embree's 16-ray packets with
// whole-vector moves, which Embree's own 16-wide loads can take straight from the
// store buffer; lane by lane, each of those loads waits for 16 stores to land.
//
// What it buys (bench/RESULTS.md): one thread, 640x360, N = 1, 0.0743 s a frame with the
// baseline copy alone, 0.0649 s with the AVX-512 one; `quatray_bench --one 1` (frame
// against the bare packet loop, 2026-12-18, a loaded machine, 16 runs each) efficiency
// median 0.64 without, 0.815 with: without it the 0.75 target is missed at N = 1.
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

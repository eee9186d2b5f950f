// SAFEPATH_HOST_CLONES: on an x86-64 host built for the baseline instruction
// set, the planner's hot loops are compiled twice, for AVX2 and for the
// baseline, and the loader picks one for the CPU it runs on (GCC's function
// multiversioning, target_clones). The four-lane min/max of the sweep need
// SSE4.1 and the map passes run twice as wide with AVX2, which halves the
// sweep and cuts the map phase by about five on an AVX2 part, while the
// binary still runs on any x86-64. Results are bit-identical either way
// (no FMA: -ffp-contract=off, fixed lane order).
//
// Only GCC: Clang 14 emits each clone's resolver in every translation unit
// that instantiates the template and the link then fails, so Clang builds,
// the microcontroller images and -march builds get the plain functions.
#pragma once

#if defined(SAFEPATH_HOST_CLONES) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SAFEPATH_HOT_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define SAFEPATH_HOT_LOOP
#endif

// A helper of a hot loop: inlined into each clone, so that it is compiled
// for the clone's instruction set (called out of line it would be the
// baseline's, and the AVX2 clone would lose what it is for).
#define SAFEPATH_HOT_HELPER __attribute__((always_inline)) inline

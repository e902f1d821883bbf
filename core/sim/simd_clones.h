#pragma once

// Private to keyswarm_sim (and the bench's reference loop): the hot loops are compiled three times,
// for AVX-512, AVX2 and baseline x86-64, and one is picked at load time (GNU ifunc), so the .deb
// runs on any x86-64 and uses 16- or 8-wide vectors where the CPU has them. Every clone performs
// the same IEEE operations per particle in the same order (no FMA: -ffp-contract=off; no
// approximate reciprocals without -ffast-math), so the results are bit-identical whichever runs.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define KS_SIM_CLONES [[gnu::target_clones("arch=x86-64-v4", "avx2", "default")]]
#else
#define KS_SIM_CLONES
#endif

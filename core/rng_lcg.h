/* rng_lcg.h: ns-2.1b5's default random number generator (1999), the "minimal standard" LCG of
 * Park and Miller (CACM 31(10), 1988): s' = 16807 s mod (2^31 - 1). ns-2.1b5's rng.cc returns
 * s' * 4.656612875e-10 as its uniform double (a rounded 1/(2^31-1), not the exact one), and its
 * Tcl library seeds the default stream with `$defaultRNG seed 1` (tcl/lib/ns-random.tcl:103),
 * which sets s = 1. MRG32k3a (core/rng.h) replaced it in ns-2 in late 2001. No globals. */
#ifndef TC_RNG_LCG_H
#define TC_RNG_LCG_H

#include <stdint.h>

/* Which generator a scenario draws boot_time_ from (scenario key `rng`). */
enum rng_kind { RNG_MRG32K3A = 0, RNG_LCG16807 = 1 };

#define RNG_LCG_DEFAULT_SEED 1u /* ns-2.1b5 tcl/lib/ns-random.tcl:103 `$defaultRNG seed 1` */

/* One step: the new state in 1 .. 2^31-2 (ns-2.1b5 RNGImplementation::next). */
uint32_t rng_lcg_next(uint32_t *state);
/* ns-2.1b5 RNG::uniform(): the new state times 4.656612875e-10. */
double rng_lcg_u01(uint32_t *state);

/* boot_time_ of nflows Agent/TCP/Reno agents under ns-2.1b5: each agent draws
 * Random::uniform(tcpTick_) once when created (TcpAgent constructor -> reset(), tcp.cc:135,233)
 * and once more at `$ns run` (node reset -> agent reset, tcl/lib/ns-lib.tcl:286); the second
 * draw, in flow order, is kept. Seed as `$defaultRNG seed S` (1 <= S <= 2^31-2).
 * 0, or -1 on a bad seed or nflows < 0. */
int rng_lcg_boot_times_seeded(uint32_t seed, int nflows, const double *tick, double *out);

#endif

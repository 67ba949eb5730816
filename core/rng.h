/* rng.h: ns-2.35's default random number generator, reproduced so that the simulator draws the
 * same numbers ns-2 draws. ns-2.35's RNG is L'Ecuyer's MRG32k3a (two combined multiple-recursive
 * generators, 6 x 32-bit state); Random::uniform(x) returns x * U01(). ns-2's Tcl library seeds the
 * default stream with `$defaultRNG seed 1`, i.e. all six state words = 1 (measured: see
 * docs/ns2-compatibility.md). Pure functions of an explicit state; no globals. */
#ifndef TC_RNG_H
#define TC_RNG_H

#include <stdint.h>

struct rng {
    double s[6]; /* s[0..2]: component 1 (mod m1), s[3..5]: component 2 (mod m2) */
};

#define RNG_NS2_DEFAULT_SEED 1u /* what ns-2.35's ns-random.tcl gives defaultRNG */

/* State of `$rng seed S` in ns-2.35 (1 <= S < 2^31 - 1): all six words = S. 0 or -1 (bad S). */
int rng_seed_ns2(struct rng *r, uint32_t seed);
/* One MRG32k3a step: a double in (0, 1), bit-identical to ns-2.35's RNG::U01(). */
double rng_u01(struct rng *r);
/* ns-2's Random::uniform(x) = x * U01(). */
double rng_uniform(struct rng *r, double x);
/* The state words, as `$rng all-seeds` prints them. */
void rng_state(const struct rng *r, uint32_t out[6]);

/* boot_time_ of each of nflows Agent/TCP/Reno agents as ns-2.35 gives them when a script made by
 * `tcpchaos export-ns2` runs: every agent draws once when created (TcpAgent constructor ->
 * reset()), in flow order, then once more at `$ns run` (Node reset -> agent reset), again in flow
 * order; the second draw is the one kept. tick[k] is flow k's tcpTick_. Seed as rng_seed_ns2.
 * 0, or -1 on a bad seed or nflows < 0. */
int rng_ns2_boot_times_seeded(uint32_t seed, int nflows, const double *tick, double *out);
/* The same with ns-2's default seed and one tcpTick_ for all flows. */
int rng_ns2_boot_times(int nflows, double tick, double *out);

#endif

/* rng_lcg.c: ns-2.1b5's minimal-standard generator, written from Park and Miller's recurrence.
 * ns-2.1b5 computed it with Carta's 16-bit split in 32-bit longs (rng.cc RNGImplementation::next);
 * that split is exact, so 64-bit arithmetic gives the same states (checked against the paper's
 * known values s_10000 = 1043618065 and s_551246 = 1003 from s_0 = 1 in tests/test_rng.c). */
#include "core/rng_lcg.h"

#define LCG_A 16807u
#define LCG_M 2147483647u /* 2^31 - 1 */
/* ns-2.1b5 rng.cc: #define INVERSE_M ((double)4.656612875e-10), used as the uniform's scale */
#define LCG_INVERSE_M 4.656612875e-10

uint32_t rng_lcg_next(uint32_t *state)
{
    *state = (uint32_t)(((uint64_t)*state * LCG_A) % LCG_M);
    return *state;
}

double rng_lcg_u01(uint32_t *state)
{
    /* next_double(): `long i = next(); return i * INVERSE_M;` */
    return (double)rng_lcg_next(state) * LCG_INVERSE_M;
}

int rng_lcg_boot_times_seeded(uint32_t seed, int nflows, const double *tick, double *out)
{
    /* RNG::command "seed" refuses s <= 0 and s >= 2^31; s = 2^31 - 1 would be the fixed point 0 */
    if (nflows < 0 || seed == 0 || seed >= LCG_M) return -1;
    uint32_t s = seed;
    for (int k = 0; k < nflows; k++) /* `new Agent/TCP/Reno`: reset() draws, value discarded */
        (void)rng_lcg_next(&s);
    for (int k = 0; k < nflows; k++) /* `$ns run`: reset() again; RNG::uniform(r) = r * uniform() */
        out[k] = tick[k] * rng_lcg_u01(&s);
    return 0;
}

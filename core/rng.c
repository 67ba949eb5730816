/* rng.c: MRG32k3a (P. L'Ecuyer, "Good parameters and implementations for combined multiple
 * recursive random number generators", Operations Research 47(1), 1999), written from the paper's
 * recurrences. All arithmetic is on doubles holding integers below 2^53, so every step is exact
 * and the output matches any other exact implementation bit for bit. */
#include "core/rng.h"

#include <math.h>
#include <stdlib.h>

#define RNG_M1 4294967087.0 /* 2^32 - 209 */
#define RNG_M2 4294944443.0 /* 2^32 - 22853 */
#define RNG_NORM (1.0 / (RNG_M1 + 1.0))
#define RNG_A12 1403580.0
#define RNG_A13N 810728.0
#define RNG_A21 527612.0
#define RNG_A23N 1370589.0

int rng_seed_ns2(struct rng *r, uint32_t seed)
{
    /* ns-2 rejects 0 (it means "heuristic seed") and values >= MAXINT = 2^31 - 1. */
    if (seed == 0 || seed >= 2147483647u) return -1;
    for (int i = 0; i < 6; i++)
        r->s[i] = (double)seed;
    return 0;
}

/* x mod m for an exact integer-valued double x in (-m * 2^21, m * 2^21), result in [0, m). */
static double mod_m(double x, double m)
{
    double k = trunc(x / m);
    x -= k * m;
    return x < 0.0 ? x + m : x;
}

double rng_u01(struct rng *r)
{
    double *s = r->s;
    /* component 1: x_n = (a12 x_{n-2} - a13n x_{n-3}) mod m1 */
    double p1 = mod_m(RNG_A12 * s[1] - RNG_A13N * s[0], RNG_M1);
    s[0] = s[1];
    s[1] = s[2];
    s[2] = p1;
    /* component 2: y_n = (a21 y_{n-1} - a23n y_{n-3}) mod m2 */
    double p2 = mod_m(RNG_A21 * s[5] - RNG_A23N * s[3], RNG_M2);
    s[3] = s[4];
    s[4] = s[5];
    s[5] = p2;
    /* combination: (x_n - y_n) mod m1, scaled into (0, 1) */
    return p1 > p2 ? (p1 - p2) * RNG_NORM : (p1 - p2 + RNG_M1) * RNG_NORM;
}

double rng_uniform(struct rng *r, double x)
{
    return x * rng_u01(r);
}

void rng_state(const struct rng *r, uint32_t out[6])
{
    for (int i = 0; i < 6; i++)
        out[i] = (uint32_t)r->s[i];
}

int rng_ns2_boot_times_seeded(uint32_t seed, int nflows, const double *tick, double *out)
{
    struct rng r;
    if (nflows < 0 || rng_seed_ns2(&r, seed) != 0) return -1;
    for (int k = 0; k < nflows; k++) /* `new Agent/TCP/Reno`: reset() draws, value discarded */
        (void)rng_u01(&r);
    for (int k = 0; k < nflows; k++) /* `$ns run`: reset() again, in flow order */
        out[k] = rng_uniform(&r, tick[k]);
    return 0;
}

int rng_ns2_boot_times(int nflows, double tick, double *out)
{
    if (nflows < 0) return -1;
    double *ticks = malloc(sizeof *ticks * (size_t)(nflows > 0 ? nflows : 1));
    if (!ticks) return -1;
    for (int k = 0; k < nflows; k++)
        ticks[k] = tick;
    int rc = rng_ns2_boot_times_seeded(RNG_NS2_DEFAULT_SEED, nflows, ticks, out);
    free(ticks);
    return rc;
}

/* xorshift.h: the tests' pseudo-random numbers (xorshift64, Marsaglia 2003): a fixed seed, so
 * every run of a test draws the same sequence. One generator per test file. */
#ifndef TC_TEST_XORSHIFT_H
#define TC_TEST_XORSHIFT_H

#include <stdint.h>

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static inline uint64_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

#endif

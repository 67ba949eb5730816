/* numfmt.c: integers, ns times and %.17g without printf (see numfmt.h). */
#include "engine/numfmt.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* The digits of v, backwards from end; returns the first. */
static char *put_u64(char *end, uint64_t v)
{
    do
        *--end = (char)('0' + v % 10);
    while (v /= 10);
    return end;
}

size_t fmt_i64(char *buf, int64_t v)
{
    char tmp[24], *end = tmp + sizeof tmp, *p = put_u64(end, v < 0 ? 0 - (uint64_t)v : (uint64_t)v);
    if (v < 0) *--p = '-';
    memcpy(buf, p, (size_t)(end - p));
    return (size_t)(end - p);
}

size_t fmt_time(char *buf, tc_time t)
{
    if (t < 0) {
        int n = snprintf(buf, 32, "%" PRId64 ".%09" PRId64, t / TC_S, t % TC_S);
        return n < 0 ? 0 : (size_t)n;
    }
    size_t n = fmt_i64(buf, t / TC_S);
    int64_t r = t % TC_S;
    buf[n++] = '.';
    for (int i = 8; i >= 0; i--, r /= 10)
        buf[n + (size_t)i] = (char)('0' + r % 10);
    return n + 9;
}

/* %.17g of a v in [1, 1e15) that is not whole, exactly as printf rounds it: v = M / 2^f with
 * M < 2^53 and 1 <= f <= 52, so v * 10^(17-d) (d integer digits) is the integer
 * M * 10^(17-d) < 2^107 shifted right by f, its remainder exact: rounded half to even, as
 * glibc rounds the exact binary value. Then %g's fixed layout: d digits, the point, the other
 * 17 - d digits without trailing zeros. */
static size_t g17_fixed(char *buf, double v)
{
    static const uint64_t p10[18] = {1ULL,
                                     10ULL,
                                     100ULL,
                                     1000ULL,
                                     10000ULL,
                                     100000ULL,
                                     1000000ULL,
                                     10000000ULL,
                                     100000000ULL,
                                     1000000000ULL,
                                     10000000000ULL,
                                     100000000000ULL,
                                     1000000000000ULL,
                                     10000000000000ULL,
                                     100000000000000ULL,
                                     1000000000000000ULL,
                                     10000000000000000ULL,
                                     100000000000000000ULL};
    int e;
    double m = frexp(v, &e); /* v = m * 2^e, m in [0.5, 1), e in [1, 50] */
    uint64_t mant = (uint64_t)ldexp(m, 53);
    int f = 53 - e;
    int d = 1;
    while (d < 15 && (uint64_t)v >= p10[d])
        d++;
    unsigned __int128 prod = (unsigned __int128)mant * p10[17 - d];
    uint64_t n = (uint64_t)(prod >> f);
    unsigned __int128 rem = prod & (((unsigned __int128)1 << f) - 1),
                      half = (unsigned __int128)1 << (f - 1);
    if (rem > half || (rem == half && (n & 1))) n++;
    if (n == p10[17]) { /* rounded up to the next power of ten: one more integer digit */
        n = p10[16];
        d++;
    }
    char dig[17];
    for (int i = 16; i >= 0; i--, n /= 10)
        dig[i] = (char)('0' + n % 10);
    int last = 16;
    while (last >= d && dig[last] == '0')
        last--;
    memcpy(buf, dig, (size_t)d);
    if (last < d) return (size_t)d;
    buf[d] = '.';
    memcpy(buf + d + 1, dig + d, (size_t)(last - d + 1));
    return (size_t)(last + 2);
}

size_t fmt_g17(char *buf, double v)
{
    /* A whole number below 10^15 prints as its digits (no exponent below 10^17, no point, no
     * trailing zeros); most windows at a loss are whole. */
    if (v >= 0 && v < 1e15 && !signbit(v) && v == (double)(int64_t)v)
        return fmt_i64(buf, (int64_t)v);
    if (v > 1 && v < 1e15) return g17_fixed(buf, v);
    char tmp[FMT_G17_MAX + 8];
    int n = snprintf(tmp, sizeof tmp, "%.17g", v);
    if (n < 0 || n > FMT_G17_MAX) return 0; /* cannot happen: %.17g is at most 24 characters */
    memcpy(buf, tmp, (size_t)n);
    return (size_t)n;
}

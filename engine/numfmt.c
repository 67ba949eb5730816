/* numfmt.c: integers, ns times, %.17g, and %.Pg / %.Pf in any precision, without printf (see
 * numfmt.h). */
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
static const uint64_t nf_pow10[20] = {1ULL,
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
                                      100000000000000000ULL,
                                      1000000000000000000ULL,
                                      10000000000000000000ULL};

static size_t g17_fixed(char *buf, double v)
{
    int e;
    double m = frexp(v, &e); /* v = m * 2^e, m in [0.5, 1), e in [1, 50] */
    uint64_t mant = (uint64_t)ldexp(m, 53);
    int f = 53 - e;
    int d = 1;
    while (d < 15 && (uint64_t)v >= nf_pow10[d])
        d++;
    unsigned __int128 prod = (unsigned __int128)mant * nf_pow10[17 - d];
    uint64_t n = (uint64_t)(prod >> f);
    unsigned __int128 rem = prod & (((unsigned __int128)1 << f) - 1),
                      half = (unsigned __int128)1 << (f - 1);
    if (rem > half || (rem == half && (n & 1))) n++;
    if (n == nf_pow10[17]) { /* rounded up to the next power of ten: one more integer digit */
        n = nf_pow10[16];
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

/* ---- %.Pg and %.Pf in general (the analysis's CSVs) ----
 * A finite double is m * 2^e exactly (m < 2^53), so v * 10^k = m * 5^k * 2^(e+k) is an exact
 * 128-bit integer shifted by e+k bits: the digits are its quotient, rounded to nearest, ties to
 * even, on the exact remainder. k runs from 0 to 31 (m * 5^k stays below 2^128) and the digits
 * must fit 64 bits; other numbers go to snprintf. The %g layout follows C11 7.21.6.1: exponent
 * X of the rounded value; fixed with P - 1 - X decimals when -4 <= X < P, else d.ddde-XX;
 * trailing zeros and a bare point removed. */

typedef unsigned __int128 u128;

static const uint64_t nf_pow5[28] = {1ULL,
                                     5ULL,
                                     25ULL,
                                     125ULL,
                                     625ULL,
                                     3125ULL,
                                     15625ULL,
                                     78125ULL,
                                     390625ULL,
                                     1953125ULL,
                                     9765625ULL,
                                     48828125ULL,
                                     244140625ULL,
                                     1220703125ULL,
                                     6103515625ULL,
                                     30517578125ULL,
                                     152587890625ULL,
                                     762939453125ULL,
                                     3814697265625ULL,
                                     19073486328125ULL,
                                     95367431640625ULL,
                                     476837158203125ULL,
                                     2384185791015625ULL,
                                     11920928955078125ULL,
                                     59604644775390625ULL,
                                     298023223876953125ULL,
                                     1490116119384765625ULL,
                                     7450580596923828125ULL};

/* floor(m * 2^e * 10^k) in *q, and how the rest compares with one half: -1 below, 0 equal,
 * 1 above (2: no rest at all). 0, or -1 when it does not fit (then snprintf). */
static int scale(uint64_t m, int e, int k, uint64_t *q, int *rest)
{
    u128 p = (u128)m * nf_pow5[k < 27 ? k : 27];
    if (k > 27) p *= nf_pow5[k - 27]; /* m * 5^31 < 2^125 */
    int s = e + k;
    if (s >= 0) {
        if (s > 60 || p >> (127 - s) != 0) return -1;
        u128 v = p << s;
        if (v >> 64) return -1;
        *q = (uint64_t)v;
        *rest = 2;
        return 0;
    }
    int sh = -s;
    if (sh > 126) return -1;
    u128 v = p >> sh, r = p - (v << sh), half = (u128)1 << (sh - 1);
    if (v >> 64) return -1;
    *q = (uint64_t)v;
    *rest = r == 0 ? 2 : r < half ? -1 : r == half ? 0 : 1;
    return 0;
}

static size_t slow(char *buf, size_t len, const char *fmt, int prec, double v)
{
    int n = snprintf(buf, len, fmt, prec, v);
    return n < 0 ? 0 : (size_t)n < len ? (size_t)n : len - 1; /* what it wrote */
}

/* |v| = m * 2^e with its sign written to *p; 0 for zero (written), -1 for what snprintf does */
static int parts(double v, char **p, uint64_t *m, int *e)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    if (bits >> 63) *(*p)++ = '-';
    bits &= ~(1ULL << 63);
    int be = (int)(bits >> 52);
    if (bits == 0) return 0;
    if (be == 0 || be == 2047) return -1; /* subnormal, infinite, NaN */
    *m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    *e = be - 1075;
    return 1;
}

static uint64_t round_even(uint64_t q, int rest)
{
    return rest == 1 || (rest == 0 && (q & 1)) ? q + 1 : q;
}

size_t numfmt_g(char *buf, size_t len, double v, int P)
{
    if (len < 32 || P < 1 || P > 17) return slow(buf, len, "%.*g", P, v);
    char *p = buf;
    uint64_t m = 0, q = 0;
    int e = 0, z = parts(v, &p, &m, &e);
    if (z < 0) return slow(buf, len, "%.*g", P, v);
    if (z == 0) {
        *p++ = '0';
        return (size_t)(p - buf);
    }
    /* X = floor(log10 |v|): log10's estimate, corrected on the exact quotient */
    int X = (int)floor(log10(fabs(v))), rest = 2;
    for (int tries = 0;; tries++) {
        int k = P - 1 - X;
        if (tries > 2 || k < 0 || k > 31 || scale(m, e, k, &q, &rest))
            return slow(buf, len, "%.*g", P, v);
        if (q < nf_pow10[P - 1])
            X--;
        else if (q >= nf_pow10[P])
            X++;
        else
            break;
    }
    q = round_even(q, rest);
    if (q == nf_pow10[P]) { /* rounded up to the next power of ten */
        q = nf_pow10[P - 1];
        X++;
    }
    char d[17];
    for (int i = P - 1; i >= 0; i--, q /= 10)
        d[i] = (char)('0' + q % 10);
    int last = P - 1; /* the last significant digit: trailing zeros go */
    while (last > 0 && d[last] == '0')
        last--;
    if (X < -4 || X >= P) {
        *p++ = d[0];
        if (last > 0) {
            *p++ = '.';
            memcpy(p, d + 1, (size_t)last);
            p += last;
        }
        *p++ = 'e';
        *p++ = X < 0 ? '-' : '+';
        int a = X < 0 ? -X : X;
        if (a >= 100) *p++ = (char)('0' + a / 100);
        *p++ = (char)('0' + a / 10 % 10);
        *p++ = (char)('0' + a % 10);
    } else if (X >= 0) {
        memcpy(p, d, (size_t)X + 1);
        p += X + 1;
        if (last > X) {
            *p++ = '.';
            memcpy(p, d + X + 1, (size_t)(last - X));
            p += last - X;
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -X - 1; i++)
            *p++ = '0';
        memcpy(p, d, (size_t)last + 1);
        p += last + 1;
    }
    return (size_t)(p - buf);
}

size_t numfmt_f(char *buf, size_t len, double v, int P)
{
    if (len < 48 || P < 0 || P > 17) return slow(buf, len, "%.*f", P, v);
    char *p = buf;
    uint64_t m = 0, q = 0;
    int e = 0, rest = 2, z = parts(v, &p, &m, &e);
    if (z < 0 || (z > 0 && scale(m, e, P, &q, &rest))) return slow(buf, len, "%.*f", P, v);
    if (z == 0) q = 0;
    if (q == UINT64_MAX) return slow(buf, len, "%.*f", P, v); /* rounding would wrap */
    q = z ? round_even(q, rest) : 0;
    uint64_t ip = q / nf_pow10[P], fp = q % nf_pow10[P];
    char tmp[24], *end = tmp + sizeof tmp, *d = end;
    do
        *--d = (char)('0' + ip % 10);
    while (ip /= 10);
    memcpy(p, d, (size_t)(end - d));
    p += end - d;
    if (P > 0) {
        *p++ = '.';
        for (int i = P - 1; i >= 0; i--, fp /= 10)
            p[i] = (char)('0' + fp % 10);
        p += P;
    }
    return (size_t)(p - buf);
}

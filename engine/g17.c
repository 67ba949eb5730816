/* g17.c: "%.17g" without printf (g17.h). A finite double is m * 2^e exactly (m < 2^53), so
 * v * 10^k = m * 5^k * 2^(e+k) is an exact 128-bit integer shifted by e+k bits: the 17 digits
 * are its quotient and the rounding (to nearest, ties to even, as glibc's printf in the default
 * rounding mode) is decided on the exact remainder. That covers 10^-15 <= |v| < 10^17 (k from
 * 0 to 31 keeps m * 5^k below 2^128); other numbers go to snprintf. The %g layout follows C11
 * 7.21.6.1: exponent X of the rounded value; fixed with 16 - X decimals when -4 <= X < 17, else
 * d.ddde-XX; trailing zeros and a bare point removed. tests/test_g17.c compares both on
 * millions of numbers, ties and powers of ten included. */
#include "engine/g17.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef unsigned __int128 u128;

static const uint64_t pow5[28] = {1ULL,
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

#define E16 10000000000000000ULL
#define E17 100000000000000000ULL

/* floor(m * 2^e * 10^k) in *q, and how the rest compares with one half: -1 below, 0 equal,
 * 1 above (2: no rest at all). 0, or -1 when it does not fit (then snprintf). */
static int scale(uint64_t m, int e, int k, uint64_t *q, int *rest)
{
    u128 p = (u128)m * pow5[k < 27 ? k : 27];
    if (k > 27) p *= pow5[k - 27]; /* m * 5^31 < 2^125 */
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

static size_t slow(char *buf, size_t len, double v)
{
    int n = snprintf(buf, len, "%.17g", v);
    return n < 0 ? 0 : (size_t)n;
}

size_t g17_format(char *buf, size_t len, double v)
{
    if (len < 32 || !isfinite(v)) return slow(buf, len, v);
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    char *p = buf;
    if (bits >> 63) *p++ = '-';
    bits &= ~(1ULL << 63);
    if (bits == 0) {
        *p++ = '0';
        return (size_t)(p - buf);
    }
    int be = (int)(bits >> 52);
    if (be == 0) return slow(buf, len, v); /* subnormal */
    uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    int e = be - 1075;
    /* X = floor(log10 |v|): log10's estimate, corrected on the exact quotient */
    int X = (int)floor(log10(fabs(v))), rest = 2;
    uint64_t q = 0;
    for (int tries = 0;; tries++) {
        int k = 16 - X;
        if (tries > 2 || k < 0 || k > 31 || scale(m, e, k, &q, &rest)) return slow(buf, len, v);
        if (q < E16)
            X--;
        else if (q >= E17)
            X++;
        else
            break;
    }
    if (rest == 1 || (rest == 0 && (q & 1))) q++;
    if (q == E17) { /* rounded up to the next power of ten */
        q = E16;
        X++;
    }
    char d[17];
    for (int i = 16; i >= 0; i--, q /= 10)
        d[i] = (char)('0' + q % 10);
    int last = 16; /* the last significant digit: trailing zeros go */
    while (last > 0 && d[last] == '0')
        last--;
    if (X < -4 || X >= 17) {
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

/* test_numfmt_gf.c: engine/numfmt.c's numfmt_g and numfmt_f against glibc's snprintf("%.*g") and
 * ("%.*f"), the definitions it replaces, byte for byte, in the precisions the writers use (%.17g of
 * loss rows,
 * %.10g, %.9f and %.12f of the analysis's CSVs) on every number and in all others on a part:
 * random bit patterns over the whole range (most go to the fallback, which must still agree),
 * random windows and times as the engines print them, halves, quarters and 1/64ths (decimal
 * expansions that end early), ties at the last digit (to even), both sides of every power of
 * ten, integers near 2^53, the subnormal and special values. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "engine/numfmt.h"
#include "tests/xorshift.h"

static double unit(void)
{
    return (double)(rnd() >> 11) / 9007199254740992.0;
}

static long checked, mismatches;

static void one(double v, char conv, int P)
{
    char want[400], got[400];
    const char *fmt = conv == 'g' ? "%.*g" : "%.*f";
    int n = snprintf(want, sizeof want, fmt, P, v);
    memset(got, 'x', sizeof got);
    size_t k = conv == 'g' ? numfmt_g(got, sizeof got, v, P) : numfmt_f(got, sizeof got, v, P);
    checked++;
    if ((size_t)n != k || memcmp(want, got, k) != 0) {
        if (mismatches++ < 10)
            print_error("%a %%.%d%c: snprintf \"%s\", numfmt \"%.*s\"\n", v, P, conv, want, (int)k,
                        got);
    }
}

static long every; /* a share of the numbers gets every precision */

static void same(double v)
{
    one(v, 'g', 17);
    one(v, 'g', 10);
    one(v, 'f', 9);
    one(v, 'f', 12);
    if (every++ % 16 == 0) {
        for (int P = 1; P <= 17; P++)
            one(v, 'g', P);
        for (int P = 0; P <= 17; P++)
            one(v, 'f', P);
    }
}

static void both_signs(double v)
{
    same(v);
    same(-v);
}

static void test_special(void **state)
{
    (void)state;
    double v[] = {0.0,       -0.0,      1.0,        0.5,
                  0.1,       1e-4,      9.99999e-5, 1e-5,
                  1e-15,     1e-16,     1e16,       1e17,
                  1e18,      DBL_MAX,   DBL_MIN,    5e-324,
                  INFINITY,  -INFINITY, NAN,        123.456,
                  2.5,       1.5,       0.3,        2.0 / 3.0,
                  1.0 / 3.0, 100.0,     1e15,       99999999999999999.0,
                  0.0001,    0.00012,   12345678.9, 9007199254740993.0};
    for (size_t i = 0; i < sizeof v / sizeof *v; i++)
        both_signs(v[i]);
    assert_int_equal(mismatches, 0);
}

static void test_powers_of_ten(void **state)
{
    (void)state;
    for (int e = -20; e <= 20; e++) {
        double p = pow(10, e);
        double x = p;
        for (int k = 0; k < 40; k++)
            x = nextafter(x, 0);
        for (int k = 0; k < 80; k++, x = nextafter(x, INFINITY))
            both_signs(x);
    }
    assert_int_equal(mismatches, 0);
}

static void test_ties(void **state)
{
    (void)state;
    /* I + f with I of 16 digits and f in quarters: 18 significant digits ending in 5 (a tie
     * at the 17th) for .25 and .75, exact ones for .5 */
    for (int k = 0; k < 40000; k++) {
        double I = (double)(1000000000000000ULL + rnd() % 1250000000000000ULL);
        both_signs(I + 0.25);
        both_signs(I + 0.5);
        both_signs(I + 0.75);
        both_signs(I);
    }
    /* the same one and two digits lower: ties at other positions */
    for (int k = 0; k < 40000; k++) {
        double I = (double)(rnd() % 100000000000000ULL);
        both_signs(I + 0.125);
        both_signs(I / 64);
        both_signs(I / 1024 + 0.0009765625); /* 10 decimals ending in 5: a %.9f tie */
        /* 11 digits ending in 5: a %.10g tie */
        both_signs((double)(1000000000ULL + rnd() % 9000000000ULL) + 0.5);
    }
    assert_int_equal(mismatches, 0);
}

static void test_random(void **state)
{
    (void)state;
    for (int k = 0; k < 60000; k++) {
        uint64_t b = rnd();
        double v;
        memcpy(&v, &b, sizeof v);
        same(v);                                      /* any bit pattern */
        same(unit() * 2000);                          /* windows */
        same(floor(unit() * 400) + unit());           /* windows, fractional */
        same(ldexp(unit(), (int)(rnd() % 120) - 60)); /* 2^-60 .. 2^60 */
        same(unit() * 1e-3);                          /* small: the exponent style */
    }
    assert_int_equal(mismatches, 0);
    assert_true(checked > 2000000);
    {
        char b[8];
        assert_int_equal(numfmt_g(b, sizeof b, 0.5, 17), 3);
    } /* short buffer: snprintf's */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_special),
        cmocka_unit_test(test_powers_of_ten),
        cmocka_unit_test(test_ties),
        cmocka_unit_test(test_random),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

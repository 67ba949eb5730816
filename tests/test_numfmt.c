/* test_numfmt.c: engine/numfmt.c writes the bytes printf writes: fmt_g17 against "%.17g" on
 * random doubles of every magnitude, on windows as TCP grows them (w += 1/w), on halfway
 * cases (rounded to even) and on carries into the next power of ten; fmt_time and fmt_i64
 * against their printf formats. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "engine/numfmt.h"
#include "tests/xorshift.h"

static void same_g17(double v)
{
    char want[64], got[FMT_G17_MAX + 1];
    snprintf(want, sizeof want, "%.17g", v);
    size_t n = fmt_g17(got, v);
    got[n] = 0;
    if (strcmp(want, got) != 0) fail_msg("%a: printf %s, fmt_g17 %s", v, want, got);
}

static void test_g17_random(void **state)
{
    (void)state;
    for (int i = 0; i < 500000; i++) {
        double u = (double)(rnd() >> 11) / 9007199254740992.0; /* [0, 1) */
        same_g17(pow(10, 19 * u - 2));                         /* 1e-2 .. 1e17 */
        uint64_t bits = rnd();
        double v;
        memcpy(&v, &bits, sizeof v); /* any double, NaN and infinities included */
        same_g17(v);
    }
}

static void test_g17_windows(void **state)
{
    (void)state;
    for (int start = 1; start < 200; start += 7) {
        double w = start;
        for (int k = 0; k < 20000; k++) {
            w += 1 / w; /* congestion avoidance */
            same_g17(w);
            same_g17(w / 2);
        }
    }
}

static void test_g17_edges(void **state)
{
    (void)state;
    /* halfway cases: x.125 with 15 integer digits has 2 decimals to keep: .12|5 -> .12 (even),
     * .375 -> .38 */
    same_g17(123456789012345.125);
    same_g17(123456789012345.375);
    same_g17(123456789012345.625);
    same_g17(12345678901234.5625);
    /* around powers of ten: the carry into one more integer digit */
    for (int p = 0; p <= 15; p++) {
        double t = pow(10, p);
        double v = t;
        for (int k = 0; k < 50; k++) {
            v = nextafter(v, 0);
            same_g17(v);
        }
        v = t;
        for (int k = 0; k < 50; k++) {
            v = nextafter(v, 1e300);
            same_g17(v);
        }
    }
    same_g17(1e15);
    same_g17(nextafter(1e15, 0));
    same_g17(nextafter(1, 2));
    same_g17(0);
    same_g17(-0.0);
    same_g17(0.5);
    same_g17(-2.5);
    same_g17(1.0 / 3);
}

static void test_time_i64(void **state)
{
    (void)state;
    char want[64], got[40];
    for (int i = 0; i < 200000; i++) {
        int64_t t = (int64_t)(rnd() >> (rnd() % 64));
        if (i % 3 == 0) t = -t;
        snprintf(want, sizeof want, "%" PRId64 ".%09" PRId64, t / 1000000000, t % 1000000000);
        size_t n = fmt_time(got, t);
        got[n] = 0;
        assert_string_equal(got, want);
        snprintf(want, sizeof want, "%" PRId64, t);
        n = fmt_i64(got, t);
        got[n] = 0;
        assert_string_equal(got, want);
    }
    char got2[24];
    got2[fmt_i64(got2, INT64_MIN)] = 0;
    assert_string_equal(got2, "-9223372036854775808");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_g17_random),
        cmocka_unit_test(test_g17_windows),
        cmocka_unit_test(test_g17_edges),
        cmocka_unit_test(test_time_i64),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_rng.c: core/rng against numbers measured from ns-2.35 itself (Debian ns2 2.35+dfsg-5).
 *
 * Reference 1 (states and draws of defaultRNG), script rng4.tcl, run as `ns rng4.tcl`:
 *     for {set i 0} {$i < 6} {incr i} {
 *         puts "[$defaultRNG testdouble 0.01] [$defaultRNG all-seeds]" }
 * testdouble prints Random::uniform(0.01) with %6e, all-seeds the six state words after it.
 *
 * Reference 2 (boot_time_ draws), script rng2.tcl: paper-3tcp's topology, three
 * `new Agent/TCP/Reno` attached to r0 in flow order, with
 *     Agent/TCP/Reno instproc reset {} {
 *         puts "reset [$self set fid_] before: [$defaultRNG all-seeds]"; $self cmd reset }
 * It printed one draw per `new` and, inside `$ns run`, resets of fid 1, 2, 3 in that order
 * consuming draws 4, 5, 6 (the states below), then nothing more before t = 0.
 *
 * Reference 3: `for {...10000...} { set r [$defaultRNG next-random] }; puts $r` printed
 * 1179983147 (next-random = (long)(2^31 * U01)); `$defaultRNG seed 7; testdouble 1` printed
 * 2.345407e-03. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "core/rng.h"

static const uint32_t ns2_states[6][6] = {
    {1u, 1u, 592852u, 1u, 1u, 4294101466u},
    {1u, 592852u, 592852u, 1u, 4294101466u, 1908070559u},
    {592852u, 592852u, 3185751641u, 4294101466u, 1908070559u, 3124743091u},
    {592852u, 3185751641u, 3581159857u, 1908070559u, 3124743091u, 3202675884u},
    {3185751641u, 3581159857u, 1808333264u, 3124743091u, 3202675884u, 4208475195u},
    {3581159857u, 1808333264u, 1821863892u, 3202675884u, 4208475195u, 2684484608u},
};
static const double ns2_testdouble_001[6] = {3.395772e-06, 5.558807e-03, 1.420466e-04,
                                             8.812267e-04, 4.411734e-03, 7.991555e-03};

/* %6e keeps 7 significant digits: agreement to half a unit in the last printed place. */
static void assert_e6(double got, double want)
{
    double ulp = pow(10.0, floor(log10(fabs(want))) - 6);
    assert_true(fabs(got - want) <= 0.5 * ulp);
}

static void test_states_match_ns2(void **st)
{
    (void)st;
    struct rng r;
    assert_int_equal(rng_seed_ns2(&r, RNG_NS2_DEFAULT_SEED), 0);
    for (int i = 0; i < 6; i++) {
        double u = rng_uniform(&r, 0.01);
        uint32_t s[6];
        rng_state(&r, s);
        for (int j = 0; j < 6; j++)
            assert_int_equal(s[j], ns2_states[i][j]);
        assert_e6(u, ns2_testdouble_001[i]);
    }
}

static void test_next_random_10000(void **st)
{
    (void)st;
    struct rng r;
    rng_seed_ns2(&r, 1);
    long v = 0;
    for (int i = 0; i < 10000; i++)
        v = (long)(2147483648.0 * rng_u01(&r));
    assert_int_equal(v, 1179983147L);
}

static void test_other_seed(void **st)
{
    (void)st;
    struct rng r;
    assert_int_equal(rng_seed_ns2(&r, 7), 0);
    assert_e6(rng_uniform(&r, 1.0), 2.345407e-03);
    assert_int_equal(rng_seed_ns2(&r, 0), -1);           /* ns-2: heuristic seed */
    assert_int_equal(rng_seed_ns2(&r, 2147483647u), -1); /* ns-2: >= MAXINT refused */
}

static void test_boot_times_paper_3tcp(void **st)
{
    (void)st;
    double bt[3];
    assert_int_equal(rng_ns2_boot_times(3, 0.01, bt), 0);
    /* draws 4, 5, 6 of the stream, exact from the measured state words */
    for (int k = 0; k < 3; k++) {
        double p1 = ns2_states[3 + k][2], p2 = ns2_states[3 + k][5];
        double u = (p1 > p2 ? p1 - p2 : p1 - p2 + 4294967087.0) * (1.0 / 4294967088.0);
        assert_true(bt[k] == 0.01 * u);
        assert_e6(bt[k], ns2_testdouble_001[3 + k]);
    }
    /* one flow: draw 2; per-flow ticks scale each draw */
    double one;
    rng_ns2_boot_times(1, 0.01, &one);
    assert_e6(one, ns2_testdouble_001[1]);
    double ticks[2] = {0.5, 0.1}, two[2];
    assert_int_equal(rng_ns2_boot_times_seeded(1, 2, ticks, two), 0);
    assert_e6(two[0], ns2_testdouble_001[2] * 50.0);
    assert_e6(two[1], ns2_testdouble_001[3] * 10.0);
    assert_int_equal(rng_ns2_boot_times(-1, 0.01, bt), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_states_match_ns2),
        cmocka_unit_test(test_next_random_10000),
        cmocka_unit_test(test_other_seed),
        cmocka_unit_test(test_boot_times_paper_3tcp),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

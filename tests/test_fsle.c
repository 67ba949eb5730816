/* test_fsle.c: the finite-size Lyapunov exponent's core (chaos/fsle.h), the code
 * `tcpchaos lyapunov --fsle` uses, on known answers: hand-made separations (exact durations,
 * crossings in one step, collapses), the logistic map x -> 4x(1-x) (lambda = ln 2) and the skew
 * tent map with break p (lambda = -p ln p - (1-p) ln(1-p), its invariant density being
 * uniform), both at scales between 1e-7 and 1e-2, and the saturation at the attractor's size. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chaos/fsle.h"

#define NEAR(a, b, eps) assert_true(fabs((double)(a) - (double)(b)) <= (eps))

/* d = delta0 r^(t/2): every interval takes exactly 2 steps, lambda = ln(r)/2. */
static void test_exact_growth(void **state)
{
    (void)state;
    struct fsle_grid g = {1e-3, 2, 6};
    static struct fsle_acc acc[3];
    memset(acc, 0, sizeof acc);
    for (int grp = 0; grp < 3; grp++)
        for (int cyc = 0; cyc < 4; cyc++) {
            struct fsle_cycle c;
            fsle_begin(&c, &acc[grp], 0, 0, 0, g.delta0);
            int done = 0;
            for (int t = 1; t <= 100 && !done; t++)
                done = fsle_observe(&c, &acc[grp], &g, t, 10.0 * t,
                                    g.delta0 * pow(2, t / 2.0) * (1 + 1e-12));
            assert_true(done);
            assert_int_equal(c.level, -1);
        }
    for (int k = 0; k < g.n; k++) {
        struct fsle_est e, es;
        fsle_estimate(&g, acc, 3, k, k, 0, &e);
        fsle_estimate(&g, acc, 3, k, k, 1, &es);
        NEAR(e.tau, 2, 1e-12);
        NEAR(e.lambda, log(2) / 2, 1e-12);
        NEAR(es.lambda, log(2) / 20, 1e-12); /* 10 s per step */
        assert_true(e.se < 1e-9); /* every group the same */
        NEAR(e.n, 12, 0);
    }
    NEAR(acc[0].cycles, 4, 0);
    NEAR(acc[0].complete, 4, 0);
}

/* A wait, then one step across three thresholds; a collapse; a truncated cycle. */
static void test_jumps_and_collapses(void **state)
{
    (void)state;
    struct fsle_grid g = {1, 2, 4}; /* 1, 2, 4, 8, 16 */
    struct fsle_acc a;
    struct fsle_cycle c;
    memset(&a, 0, sizeof a);
    fsle_begin(&c, &a, 0, 0, 0, 1);
    assert_int_equal(fsle_observe(&c, &a, &g, 1, 1, 1.5), 0);
    assert_int_equal(fsle_observe(&c, &a, &g, 2, 2, 0.9), 0); /* shrinking is allowed */
    assert_int_equal(fsle_observe(&c, &a, &g, 5, 5, 10), 0);  /* 1 -> 10: crosses 2, 4, 8 */
    assert_int_equal(c.level, 3);
    NEAR(a.tau[0], 5, 0);
    NEAR(a.tau[1], 0, 0);
    NEAR(a.tau[2], 0, 0);
    NEAR(a.growth[0], log(10), 1e-12); /* the overshoot is counted once */
    NEAR(a.growth[1], 0, 0);
    assert_int_equal(fsle_observe(&c, &a, &g, 7, 7, 20), 1);
    NEAR(a.tau[3], 2, 0);
    NEAR(a.growth[3], log(2), 1e-12);
    fsle_begin(&c, &a, 1, 7, 7, 2); /* restart at delta_1 */
    assert_int_equal(fsle_observe(&c, &a, &g, 8, 8, 5), 0);
    fsle_end(&c, &a, FSLE_COLLAPSED);
    NEAR(a.collapsed[2], 1, 0);
    assert_int_equal(fsle_observe(&c, &a, &g, 9, 9, 100), 0); /* no cycle: ignored */
    fsle_begin(&c, &a, 0, 9, 9, 1);
    fsle_end(&c, &a, FSLE_TRUNCATED);
    NEAR(a.truncated[0], 1, 0);
    NEAR(a.entered[0], 2, 0);
    NEAR(a.entered[1], 2, 0);
    NEAR(a.grown[1], 2, 0);
    NEAR(a.cycles, 3, 0);
    NEAR(a.complete, 1, 0);
    struct fsle_est e;
    fsle_estimate(&g, &a, 1, 2, 2, 0, &e); /* its one crossing of 4 -> 8 took no step */
    assert_true(isinf(e.lambda));
    assert_true(isnan(e.lambda_g));
    fsle_estimate(&g, &a, 1, 1, 1, 0, &e); /* 2 -> 4: 0 and 1 steps */
    NEAR(e.lambda, log(2) / 0.5, 1e-12);
    fsle_estimate(&g, &a, 1, 0, 3, 0, &e); /* 1 -> 16: <tau> 5 + 0.5 + 0 + 2 */
    NEAR(e.lambda, 4 * log(2) / 7.5, 1e-12);
    assert_true(isnan(e.se));              /* one group */
    fsle_estimate(&g, &a, 1, 3, 4, 0, &e); /* beyond the thresholds */
    assert_true(isnan(e.lambda));
}

static double logistic(double x)
{
    return 4 * x * (1 - x);
}

#define SKEW_P 0.3
static double skew_tent(double x)
{
    return x < SKEW_P ? x / SKEW_P : (1 - x) / (1 - SKEW_P);
}

/* lambda(delta) of a map over 2e6 steps in 20 groups, delta from 1e-10 by 2. */
static void map_fsle(double (*f)(double), double x0, double expect)
{
    struct fsle_grid g = {1e-10, 2, 32};
    static struct fsle_acc acc[20];
    assert_int_equal(fsle_map(f, x0, 0, 1, &g, 100, 2000000, 20, acc), 0);
    int checked = 0;
    for (int k = 0; k < g.n; k++) {
        double d = fsle_delta(&g, k);
        if (d < 1e-7 || fsle_delta(&g, k + 1) > 1e-2) continue;
        struct fsle_est e;
        fsle_estimate(&g, acc, 20, k, k, 0, &e);
        /* every interval: <ln(d'/d)>/<tau> within 2 % (and 4 standard errors) of the
         * exponent; ln r/<tau> within 8 % (in discrete time the crossing steps beat with the
         * ratio: on the skew tent it alternates by +-5 % from one interval to the next) */
        assert_true(fabs(e.lambda_g - expect) < 0.02 * expect);
        assert_true(fabs(e.lambda_g - expect) < 4 * e.se_g + 0.002);
        assert_true(fabs(e.lambda - expect) < 0.08 * expect);
        assert_true(e.se > 0 && e.se < 0.01);
        checked++;
    }
    assert_true(checked >= 12);
    /* the plateau 1e-7 .. 1e-2, pooled (the beat averages out): within 1 % */
    int lo = (int)ceil(log(1e-7 / g.delta0) / log(2)),
        hi = (int)floor(log(1e-2 / g.delta0) / log(2)) - 1;
    struct fsle_est p;
    fsle_estimate(&g, acc, 20, lo, hi, 0, &p);
    assert_true(fabs(p.lambda - expect) < 0.01 * expect);
    assert_true(fabs(p.lambda_g - expect) < 0.01 * expect);
    /* at the attractor's size growth saturates: the last interval (0.1 .. 0.2) well below */
    struct fsle_est top;
    fsle_estimate(&g, acc, 20, g.n - 1, g.n - 1, 0, &top);
    assert_true(top.lambda < 0.85 * expect);
    /* and right after a renormalisation (the first two intervals) the classic estimate is off
     * by more than 10 %: the reason scales next to delta0 are not read */
    struct fsle_est first;
    fsle_estimate(&g, acc, 20, 0, 0, 0, &first);
    assert_true(fabs(first.lambda - expect) > 0.1 * expect);
}

static void test_logistic(void **state)
{
    (void)state;
    map_fsle(logistic, 0.3, log(2));
}

static void test_skew_tent(void **state)
{
    (void)state;
    map_fsle(skew_tent, 0.2137, -SKEW_P * log(SKEW_P) - (1 - SKEW_P) * log(1 - SKEW_P));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_growth),
        cmocka_unit_test(test_jumps_and_collapses),
        cmocka_unit_test(test_logistic),
        cmocka_unit_test(test_skew_tent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

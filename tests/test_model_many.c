/* test_model_many.c: the model sized from the scenario (issue 9: no fixed flow cap). A 300-flow
 * dumbbell sets up with every flow ranked once; a memory limit below the model's estimate is
 * refused by model_setup, naming the field, before anything is allocated; a model_copy runs on
 * independently and ends in the same state, with the same losses, as the model it was copied
 * from; every packet the model delivers went through the bottleneck's slots; the zone test
 * fluid_at_least (which decides from products with reciprocals when it can) answers as the sum
 * of quotients it stands for, at sums within a few units of the last place of 1. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "model/fluid.h"
#include "model/model.h"

static struct scenario sc;

/* dumbbell-300 with the duration set, its model switches in p */
static void load(const char *duration, struct model_params *p)
{
    char err[512];
    const char *set = duration;
    if ((scenario_free(&sc), scenario_load)(&sc, "scenarios/dumbbell-300.cfg", &set, 1, err,
                                            sizeof err))
        fail_msg("%s", err);
    if (model_params_parse(p, &sc, err, sizeof err) != 0) fail_msg("%s", err);
}

static void count(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    (void)t, (void)flow, (void)seqno, (void)w;
    ++*(uint64_t *)ctx;
}

static void test_setup_300(void **st)
{
    (void)st;
    struct model_params p;
    struct model_setup su;
    char err[512];
    load("duration=3", &p);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    assert_int_equal(su.n, 300);
    assert_string_equal(su.link, "r1-r2");
    int *seen = calloc(300, sizeof *seen);
    for (int i = 0; i < 300; i++) {
        assert_true(su.rank[i] >= 0 && su.rank[i] < 300);
        seen[su.rank[i]]++;
        assert_true(su.phase[i] >= 0 && su.phase[i] < 1);
    }
    for (int r = 0; r < 300; r++)
        assert_int_equal(seen[r], 1);
    free(seen);
    model_setup_free(&su);
}

static void test_refused_beyond_memory(void **st)
{
    (void)st;
    struct model_params p;
    struct model_setup su;
    char err[512];
    load("duration=3", &p);
    double need = model_estimate(300);
    assert_true(need > 300 * 500.0 && need < 300 * 5000.0); /* about 1.1 kB per flow */
    char lim[32];
    snprintf(lim, sizeof lim, "%.0f", need - 1);
    setenv("TCPCHAOS_MEM_LIMIT", lim, 1);
    int rc = model_setup(&su, &sc, &p, err, sizeof err);
    unsetenv("TCPCHAOS_MEM_LIMIT");
    assert_int_equal(rc, -1);
    if (strncmp(err, "flows: 300 flows need about ", 28) != 0) fail_msg("message: %s", err);
    snprintf(lim, sizeof lim, "%.0f", need);
    setenv("TCPCHAOS_MEM_LIMIT", lim, 1);
    rc = model_setup(&su, &sc, &p, err, sizeof err);
    unsetenv("TCPCHAOS_MEM_LIMIT");
    assert_int_equal(rc, 0);
    model_setup_free(&su);
}

static void test_copy_runs_alike(void **st)
{
    (void)st;
    struct model_params p;
    struct model_setup su;
    char err[512];
    static struct model a, b;
    load("duration=8", &p);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    assert_int_equal(model_init(&a, &su, &p), 0);
    model_setup_free(&su);
    uint64_t la = 0, lb = 0;
    a.hooks = (struct model_hooks){.ctx = &la, .loss = count};
    model_run(&a, a.su.end / 2);
    assert_true(la > 100); /* losses before the copy: the copy starts mid-run */
    assert_int_equal(model_copy(&b, &a), 0);
    assert_true(b.mem != a.mem && b.wn != a.wn && b.su.D != a.su.D);
    assert_string_equal(b.su.link, "r1-r2");
    assert_true(model_same_state(&a, &b));
    lb = la;
    b.hooks.ctx = &lb;
    model_run(&a, a.su.end);
    model_finish(&a);
    assert_false(model_same_state(&a, &b)); /* the copy did not move with a */
    model_run(&b, b.su.end);
    model_finish(&b);
    assert_true(model_same_state(&a, &b));
    assert_true(la == lb && la == a.losses && la > 1000);
    struct run_stats sa, sb;
    model_stats(&a, &sa);
    model_stats(&b, &sb);
    uint64_t acked = 0;
    for (int i = 0; i < 300; i++) {
        assert_true(sa.flows[i].acked == sb.flows[i].acked);
        assert_true(sa.flows[i].mean_cwnd == sb.flows[i].mean_cwnd);
        acked += sa.flows[i].acked;
    }
    /* one packet leaves the buffer per slot: what was delivered fits the run's slots plus what
     * the line and the buffer hold at the end (B + K); the bottleneck stays busy (> 90%) */
    double slots = (double)a.su.end, held = a.su.B + a.su.K;
    if (!((double)acked <= slots + held && (double)acked > 0.9 * slots))
        fail_msg("acked %llu of %.0f slots (+%.0f held)", (unsigned long long)acked, slots, held);
    model_free(&a);
    model_free(&b);
}

/* sum_i w_i / (d_i + level) >= 1, as fluid_at_least's definition (every flow sending) */
static int at_least_ref(const struct model *m, const double *w, double level)
{
    double g = 0;
    for (int i = 0; i < m->su.n; i++)
        g += w[i] / (m->d[i] + level);
    return g >= 1;
}

static void test_zone_test_near_one(void **st)
{
    (void)st;
    struct model_params p;
    struct model_setup su;
    char err[512];
    static struct model m;
    load("duration=3", &p);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    assert_int_equal(model_init(&m, &su, &p), 0);
    model_setup_free(&su);
    for (int i = 0; i < m.su.n; i++)
        m.f[i].mode = MF_CA;
    double *w = calloc((size_t)m.su.n, sizeof *w);
    const double levels[] = {0, m.su.B, m.su.B - 1};
    uint64_t x = 88172645463325252ULL;
    long near = 0, yes = 0;
    for (int trial = 0; trial < 4000; trial++) {
        double level = levels[trial % 3], g = 0;
        for (int i = 0; i < m.su.n; i++) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            w[i] = 1 + (double)(x >> 11) * 0x1p-53 * 40; /* windows in [1, 41) */
            g += w[i] / (m.d[i] + level);
        }
        /* scale to a sum of 1 and step by a few ulps either side of it, and out to where the
         * products decide (their margin is ~1e-13 here) */
        static const double far[] = {1e-14, 1e-13, 3e-13, 1e-12, 1e-6};
        for (int i = 0; i < m.su.n; i++)
            w[i] /= g;
        for (int k = -(trial % 7) - 10; k <= trial % 7 + 10; k++) {
            int a = k < 0 ? -k : k, ulps = trial % 7;
            double s = a <= ulps ? 1 + k * 0x1p-52 : 1 + (k < 0 ? -1 : 1) * far[(a - ulps - 1) % 5];
            for (int i = 0; i < m.su.n; i++)
                w[i] *= s;
            int want = at_least_ref(&m, w, level), got = fluid_at_least(&m, w, level);
            if (got != want)
                fail_msg("trial %d k %d level %g: %d, want %d", trial, k, level, got, want);
            near++;
            yes += want;
            for (int i = 0; i < m.su.n; i++)
                w[i] /= s;
        }
    }
    assert_true(yes > near / 10 && yes < near - near / 10); /* both answers were asked for */
    free(w);
    model_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_setup_300),
        cmocka_unit_test(test_refused_beyond_memory),
        cmocka_unit_test(test_copy_runs_alike),
        cmocka_unit_test(test_zone_test_near_one),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    scenario_free(&sc);
    return rc;
}

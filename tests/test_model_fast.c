/* test_model_fast.c: the event-driven fast path gives exactly the results of plain slot-by-slot
 * stepping over a 10,000 s run: the same loss stream (time, flow, seqno and every window, bit
 * for bit), the same window changes and samples, the same statistics. Both paper scenarios,
 * the paper's model and the default (best) configuration. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "model/model.h"

struct digest {
    uint64_t h, n;
};

static void mix(struct digest *d, const void *p, size_t len)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < len; i++) {
        d->h ^= c[i];
        d->h *= 1099511628211ULL;
    }
    d->n++;
}

static int nflows;

static void on_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    mix(ctx, &t, sizeof t);
    mix(ctx, &flow, sizeof flow);
    mix(ctx, &seqno, sizeof seqno);
    mix(ctx, w, (size_t)nflows * sizeof *w);
}

static void on_change(void *ctx, tc_time t, int flow, double w, int ssthresh)
{
    mix(ctx, &t, sizeof t);
    mix(ctx, &flow, sizeof flow);
    mix(ctx, &w, sizeof w);
    mix(ctx, &ssthresh, sizeof ssthresh);
}

static void on_sample(void *ctx, tc_time t, const double *w)
{
    mix(ctx, &t, sizeof t);
    mix(ctx, w, (size_t)nflows * sizeof *w);
}

static void run(const char *file, const char *preset, int fast, struct digest *d,
                struct run_stats *st)
{
    static struct scenario sc;
    /* one model per path: st->flows points into it, and same() compares both runs' */
    static struct model models[2];
    struct model *m = &models[fast != 0];
    char err[512], ps[64], fs[32];
    snprintf(ps, sizeof ps, "model.preset=%s", preset);
    snprintf(fs, sizeof fs, "model.fast=%s", fast ? "true" : "false");
    const char *sets[] = {ps, fs, "duration=10000"};
    if ((scenario_free(&sc), scenario_load)(&sc, file, sets, 3, err, sizeof err))
        fail_msg("%s", err);
    struct model_params p;
    struct model_setup su;
    assert_int_equal(model_params_parse(&p, &sc, err, sizeof err), 0);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    model_free(m); /* the previous run's (a no-op the first time: m is zero) */
    assert_int_equal(model_init(m, &su, &p), 0);
    model_setup_free(&su);
    nflows = su.n;
    memset(d, 0, sizeof *d);
    d->h = 1469598103934665603ULL;
    m->hooks = (struct model_hooks){d, on_loss, on_change, on_sample};
    m->sample_dt = TC_S;
    model_run(m, su.end);
    model_finish(m);
    model_stats(m, st);
    if (fast) /* the fast path must really skip most slots */
        assert_true(m->slots_stepped < (uint64_t)su.end / 2);
    else
        assert_true(m->slots_stepped >= (uint64_t)su.end);
}

static void same(const char *file, const char *preset)
{
    struct digest a, b;
    struct run_stats sa, sb;
    run(file, preset, 1, &a, &sa);
    run(file, preset, 0, &b, &sb);
    assert_true(a.n > 10000);
    assert_true(sa.losses > 1000);
    if (a.h != b.h || a.n != b.n || sa.losses != sb.losses)
        fail_msg("%s %s: fast %llu records (%llu losses), plain %llu (%llu)", file, preset,
                 (unsigned long long)a.n, (unsigned long long)sa.losses, (unsigned long long)b.n,
                 (unsigned long long)sb.losses);
    for (int i = 0; i < sa.nflows; i++) {
        const struct flow_stats *x = &sa.flows[i], *y = &sb.flows[i];
        assert_true(x->sent == y->sent && x->drops == y->drops && x->timeouts == y->timeouts);
        assert_true(x->fast_retransmits == y->fast_retransmits);
        assert_true(x->mean_cwnd == y->mean_cwnd && x->throughput_bps == y->throughput_bps);
    }
    assert_true(sa.events == sb.events);
}

static void test_paper3_best(void **st)
{
    (void)st;
    same("scenarios/paper-3tcp.cfg", "best");
}
static void test_paper3_paper(void **st)
{
    (void)st;
    same("scenarios/paper-3tcp.cfg", "paper");
}
static void test_paper2_best(void **st)
{
    (void)st;
    same("scenarios/paper-2tcp.cfg", "best");
}
static void test_paper2_paper(void **st)
{
    (void)st;
    same("scenarios/paper-2tcp.cfg", "paper");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper3_best),
        cmocka_unit_test(test_paper3_paper),
        cmocka_unit_test(test_paper2_best),
        cmocka_unit_test(test_paper2_paper),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

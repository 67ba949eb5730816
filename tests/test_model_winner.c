/* test_model_winner.c: who loses at a buffer overflow, on constructed slot situations, under
 * each winner rule; and the phase order derived from the ACK clock of the paper scenarios.
 * The slot: three flows in congestion avoidance whose windows cross, in this slot,
 *   flow 0: 4.24 -> 4.26  (4 1/4: one packet)
 *   flow 1: 3.66 -> 3.67  (3 2/3: one packet)
 *   flow 2: 4.99 -> 5.01  (5: two packets)
 * with the buffer full (sum w - K >= B). One space frees per slot. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "model/model.h"
#include "model/fluid.h"
#include "model/model_impl.h"

static int drops[3];
static double seen_w[3];

static void on_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    (void)ctx;
    (void)t;
    (void)seqno;
    drops[flow]++;
    memcpy(seen_w, w, sizeof seen_w);
}

static const double W0[3] = {4.24, 3.66, 4.99}, W1[3] = {4.26, 3.67, 5.01};

/* rank[i]: 0 wins. Returns the windows after the slot in w. */
static void slot(const int *rank, double K, int overflow, const double *w0, const double *w1,
                 double *w)
{
    static struct model m;
    struct model_setup su;
    struct model_params p;
    assert_int_equal(model_setup_alloc(&su, 3, 0), 0);
    model_params_preset(&p, 1);
    p.overflow = overflow;
    su.n = 3;
    su.tau_ns = 4416000;
    su.tau = 0.004416;
    su.B = 10;
    su.K = K;
    su.end = 1000000;
    su.end_ns = su.end * su.tau_ns;
    for (int i = 0; i < 3; i++) {
        su.D[i] = 0.5 + 0.05 * i;
        su.rank[i] = rank[i];
    }
    model_free(&m); /* the previous slot's (a no-op the first time: m is zero) */
    assert_int_equal(model_init(&m, &su, &p), 0);
    model_setup_free(&su);
    for (int i = 0; i < 3; i++) {
        m.f[i].mode = m.seg[i] = MF_CA;
        m.wn[i] = w0[i];
    }
    m.node = m.n = 100;
    model_node(&m);
    m.hooks.loss = on_loss;
    memset(drops, 0, sizeof drops);
    memcpy(w, w0, 3 * sizeof *w);
    /* as one_slot(): the slot is only looked at inside the zone b >= B - overflow */
    if (fluid_at_least(&m, w, su.B - p.overflow)) model_slot_losses(&m, 100, w, w1);
}

static void expect(const int *want_drops, const double *want_w, const double *w)
{
    for (int i = 0; i < 3; i++) {
        if (drops[i] != want_drops[i])
            fail_msg("flow %d: %d drops, want %d", i, drops[i], want_drops[i]);
        if (fabs(w[i] - want_w[i]) > 1e-12)
            fail_msg("flow %d: window %g, want %g", i, w[i], want_w[i]);
    }
}

static void test_largest_delay_wins(void **st)
{
    (void)st;
    /* flow 2 (largest delay) first: its first packet takes the space, its second and the
     * others' packets are lost; every loser halves to [w/2] in the slot (the paper's model) */
    const int rank[3] = {2, 1, 0}, d[3] = {1, 1, 1};
    const double want[3] = {2, 1, 2};
    double w[3];
    slot(rank, 0, 0, W0, W1, w);
    expect(d, want, w);
    for (int i = 0; i < 3; i++) /* losses.csv shows the windows before anyone reacts */
        assert_true(seen_w[i] == W0[i]);
}

static void test_explicit_order(void **st)
{
    (void)st;
    const int rank[3] = {0, 1, 2}, d[3] = {0, 1, 2};
    const double want[3] = {4.24, 1, 2};
    double w[3];
    slot(rank, 0, 0, W0, W1, w);
    expect(d, want, w);
}

static void test_winner_loses_only_on_double(void **st)
{
    (void)st;
    /* only the winner sends, but two packets: the second is lost */
    const double w0[3] = {4.20, 3.60, 4.99}, w1[3] = {4.21, 3.61, 5.01};
    const int rank[3] = {2, 1, 0}, d[3] = {0, 0, 1};
    const double want[3] = {4.20, 3.60, 2};
    double w[3];
    slot(rank, 0, 0, w0, w1, w);
    expect(d, want, w);
}

static void test_no_loss_cases(void **st)
{
    (void)st;
    const int rank[3] = {2, 1, 0}, none[3] = {0, 0, 0};
    double w[3];
    /* a single packet fills the space that frees */
    const double w0[3] = {4.24, 3.60, 4.90}, w1[3] = {4.26, 3.61, 4.91};
    slot(rank, 0, 0, w0, w1, w);
    expect(none, w0, w);
    /* below the loss surface (sum w - K = 7.89 < B): nothing is lost */
    slot(rank, 5, 0, W0, W1, w);
    expect(none, W0, w);
}

static void test_overflow_free_space(void **st)
{
    (void)st;
    /* overflow = 2: b = sum w - K = 8.5 < B = 10 leaves 1 free space, plus the one that frees:
     * two of the four packets get in (flow 2's pair), flows 0 and 1 lose */
    const int rank[3] = {2, 1, 0}, d[3] = {1, 1, 0};
    const double want[3] = {2, 1, 4.99};
    double w[3];
    slot(rank, 12.89 - 8.5, 2, W0, W1, w);
    expect(d, want, w);
}

static void phase_order(const char *file, const char *const *names, int n)
{
    static struct scenario sc;
    char err[512];
    const char *set = "model.winner=phase";
    if ((scenario_free(&sc), scenario_load)(&sc, file, &set, 1, err, sizeof err))
        fail_msg("%s", err);
    struct model_params p;
    struct model_setup su;
    assert_int_equal(model_params_parse(&p, &sc, err, sizeof err), 0);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    for (int r = 0; r < n; r++)
        for (int i = 0; i < n; i++)
            if (su.rank[i] == r && strcmp(sc.flows[i].name, names[r]))
                fail_msg("%s: rank %d is %s, want %s", file, r, sc.flows[i].name, names[r]);
    model_setup_free(&su);
}

static void test_phase_paper_scenarios(void **st)
{
    (void)st;
    /* loop = T0 + Ti + tau + 552 B at 10 Mb/s + 40 B ACKs at 10 and 1 Mb/s; phase = loop mod tau:
     * tcp1 0.404, tcp2 0.727, tcp3 0.049 of a slot: tcp3 arrives first after a space frees */
    const char *three[] = {"tcp3", "tcp1", "tcp2"}, *two[] = {"tcp1", "tcp2"};
    phase_order("scenarios/paper-3tcp.cfg", three, 3);
    phase_order("scenarios/paper-2tcp.cfg", two, 2);
    static struct scenario sc;
    char err[512];
    assert_int_equal((scenario_free(&sc), scenario_load)(&sc, "scenarios/paper-3tcp.cfg", NULL, 0,
                                                         err, sizeof err),
                     0);
    struct model_params p;
    struct model_setup su;
    model_params_preset(&p, 0);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    assert_int_equal(su.tau_ns, 4416000);
    assert_int_equal(su.loop_ns[0], 505209600); /* 400 + 100 + 4.416 + 0.4416 + 0.032 + 0.32 ms */
    assert_true(fabs(su.phase[0] - 0.404347826) < 1e-8);
    assert_true(fabs(su.phase[1] - 0.726811594) < 1e-8);
    assert_true(fabs(su.phase[2] - 0.049275362) < 1e-8);
    model_setup_free(&su);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_largest_delay_wins),
        cmocka_unit_test(test_explicit_order),
        cmocka_unit_test(test_winner_loses_only_on_double),
        cmocka_unit_test(test_no_loss_cases),
        cmocka_unit_test(test_overflow_free_space),
        cmocka_unit_test(test_phase_paper_scenarios),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

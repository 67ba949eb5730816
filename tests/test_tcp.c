/* test_tcp.c: the Reno sender (tcp/reno.c, tcp/reno_cc.c, tcp/rtt.c) against ns-2.35's rules.
 *
 *  - a loss-free flow settles at the bottleneck rate (scenarios/single-noloss.cfg);
 *  - slow start doubles cwnd_ every round trip (scenarios/test-slowstart.cfg);
 *  - congestion avoidance adds ~1 packet per round trip (scenarios/test-ca.cfg);
 *  - every cwnd_ assignment, observed through hooks.cwnd, follows opencwnd()/slowdown():
 *    +1 per new ACK below ssthresh_, +1/cwnd_ above; fast retransmit halves to
 *    int(int(w)/2) (precisionReduce_ false) or w/2 (true); a timeout sets cwnd_ = 1,
 *    ssthresh_ = max(2, int(w/2)), backs the timer off and goes back to highest_ack_ + 1;
 *  - the RTT estimator and RTO (rtt_update/rtt_timeout/rtt_backoff) in isolation, against
 *    hand-computed ns-2 fixed-point values. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "engine/sim.h"
#include "tcp/sink.h"
#include "tcp/tcp.h"

static struct scenario sc;

static void load(const char *rel, const char *const *ov, int nov)
{
    char path[2048], err[1024];
    const char *src = getenv("TCPCHAOS_SRC");
    snprintf(path, sizeof path, "%s/%s", src ? src : ".", rel);
    if (scenario_load(&sc, path, ov, nov, err, sizeof err) != 0)
        fail_msg("cannot load %s: %s", path, err);
}

/* ---- cwnd trace ---- */
struct cw {
    tc_time t;
    int flow;
    double cwnd;
    int ssthresh;
};
static struct cw *trace;
static int ntrace, captrace;

static void on_cwnd_record(void *ctx, const struct sim *s, int f)
{
    (void)ctx;
    if (ntrace == captrace) {
        captrace = captrace ? 2 * captrace : 4096;
        trace = realloc(trace, sizeof *trace * (size_t)captrace);
        assert_non_null(trace);
    }
    trace[ntrace++] = (struct cw){s->now, f, tcp_of(s, f)->cwnd, tcp_of(s, f)->ssthresh};
}

/* cwnd_ of flow 0 at time t (last assignment at or before t) */
static double cwnd_at(tc_time t)
{
    double w = -1;
    for (int i = 0; i < ntrace && trace[i].t <= t; i++)
        if (trace[i].flow == 0) w = trace[i].cwnd;
    return w;
}

/* ---- 1. throughput of a loss-free flow ---- */
static void test_noloss_throughput(void **state)
{
    (void)state;
    load("scenarios/single-noloss.cfg", NULL, 0);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    sim_run(&s, 10 * TC_S);
    int32_t n1 = sink_of(&s, 0)->next;
    uint64_t b1 = sink_of(&s, 0)->bytes;
    sim_run(&s, 60 * TC_S);
    int32_t n2 = sink_of(&s, 0)->next;
    uint64_t b2 = sink_of(&s, 0)->bytes;
    double payload_bps = 8.0 * 512 * (double)(n2 - n1) / 50.0;
    double want = 1e6 * 512.0 / 552.0;
    print_message("single-noloss: %.1f b/s of payload in [10,60] s (bottleneck %.1f)\n",
                  payload_bps, want);
    assert_true(fabs(payload_bps / want - 1) < 0.01);
    /* the wire carries 552-byte packets at 1 Mb/s */
    double wire_bps = 8.0 * (double)(b2 - b1) / 50.0;
    assert_true(fabs(wire_bps / 1e6 - 1) < 0.01);
    assert_int_equal(s.flow_drops[0], 0);
    assert_int_equal(tcp_of(&s, 0)->nrexmitpack, 0);
    for (int d = 0; d < s.ndirs; d++)
        assert_int_equal(s.dirs[d].drops, 0);
    sim_free(&s);
}

/* ---- 2. slow start doubles per RTT ---- */
static void test_slowstart_doubling(void **state)
{
    (void)state;
    load("scenarios/test-slowstart.cfg", NULL, 0);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    ntrace = 0;
    s.hooks.cwnd = on_cwnd_record;
    sim_run(&s, sc.duration);
    assert_int_equal(s.flow_drops[0], 0);
    /* RTT = 100 ms of propagation + ~0.1 ms of serialisation. The SYN is acked at ~0.1 s
     * (cwnd_ 2); sample each round in its middle, when its ACK burst is over. */
    double prev = 0;
    for (int k = 0; k < 10; k++) {
        tc_time t = 150 * TC_MS + k * 100 * TC_MS;
        double w = cwnd_at(t);
        print_message("slow start: cwnd_(%.2f s) = %g\n", tc_to_s(t), w);
        assert_true(w == ldexp(1.0, k + 1)); /* 2, 4, 8, ..., 1024 */
        if (k) assert_true(w == 2 * prev);
        prev = w;
    }
    /* and each step is one ACK's +1 */
    assert_true(trace[0].cwnd == 2); /* the SYN's ACK: 1 -> 2 (initial_window() is 2 too) */
    for (int i = 1; i < ntrace; i++)
        assert_true(trace[i].cwnd == trace[i - 1].cwnd + 1);
    sim_free(&s);
}

/* ---- 3. congestion avoidance: ~1 packet per RTT ---- */
static void test_ca_per_rtt(void **state)
{
    (void)state;
    load("scenarios/test-ca.cfg", NULL, 0);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    ntrace = 0;
    s.hooks.cwnd = on_cwnd_record;
    sim_run(&s, sc.duration);
    /* the last decrease: the start of the loss-free congestion-avoidance epoch */
    int last = -1;
    for (int i = 1; i < ntrace; i++)
        if (trace[i].cwnd < trace[i - 1].cwnd) last = i;
    assert_true(last > 0);
    int ssth = tcp_of(&s, 0)->ssthresh;
    print_message("CA epoch from t=%.3f s, ssthresh_ %d\n", tc_to_s(trace[last].t), ssth);
    assert_true(ssth >= 5 && ssth <= 20);
    /* first time cwnd_ >= k, for integer k */
    tc_time cross[64];
    for (int k = 0; k < 64; k++)
        cross[k] = -1;
    for (int i = last; i < ntrace; i++)
        for (int k = 1; k < 64; k++)
            if (cross[k] < 0 && trace[i].cwnd >= k) cross[k] = trace[i].t;
    /* From ssthresh_+1 to the receiver window (40) the flight is cwnd_ packets and nothing is
     * lost; one RTT is max(propagation + serialisation, cwnd_ packets at 1 Mb/s). */
    const double P = 552 * 8 / 1e6, rtt0 = 0.110 + 552 * 8 / 1e7 + P + 40 * 8 / 1e7 + 40 * 8 / 1e6;
    int checked = 0;
    for (int k = ssth + 2; k < 40; k++) {
        assert_true(cross[k] > 0 && cross[k + 1] > 0);
        double dt = tc_to_s(cross[k + 1] - cross[k]);
        double rtt = fmax(rtt0, (k + 0.5) * P);
        if (fabs(dt / rtt - 1) > 0.1)
            fail_msg("cwnd_ %d -> %d took %.4f s, one RTT is %.4f s", k, k + 1, dt, rtt);
        checked++;
    }
    assert_true(checked >= 20);
    assert_int_equal(s.flow_drops[0], 17); /* all in the first window */
    sim_free(&s);
    (void)cross;
}

/* ---- 4. every cwnd_ assignment follows ns-2's rules ---- */
struct rules {
    double prev[SC_MAX_FLOWS];
    uint64_t fastrx[SC_MAX_FLOWS], rexmit[SC_MAX_FLOWS];
    /* a reduction waiting for its retransmission to be sent (ssthresh_ is final by then) */
    int at_syn[SC_MAX_FLOWS];
    /* consecutive timeouts with no new ACK between them: the RTO doubles */
    tc_time to_time[SC_MAX_FLOWS], to_interval[SC_MAX_FLOWS];
    int32_t to_ack[SC_MAX_FLOWS];
    int to_chain[SC_MAX_FLOWS];
    int n_backoff_chk, n_fr_frac;
    int pending[SC_MAX_FLOWS]; /* 0 none, 1 fast retransmit, 2 timeout */
    int want_ssthresh[SC_MAX_FLOWS], backoff_before[SC_MAX_FLOWS];
    int n_ss, n_ca, n_fr, n_to, n_syn, n_frsent, n_tosent;
    char err[512];
};

static int halfwin_int(const struct tcp *t, double w)
{
    int win = (int)w + t->dupwnd;
    if (win > (int)t->p.window_) win = (int)t->p.window_;
    return win / 2;
}

static double halfwin_prec(const struct tcp *t, double w)
{
    double win = w + t->dupwnd;
    if (win > t->p.window_) win = t->p.window_;
    return win / 2;
}

#define RULE(cond, ...)                                                                            \
    do {                                                                                           \
        if (!(cond) && !r->err[0]) snprintf(r->err, sizeof r->err, __VA_ARGS__);                   \
    } while (0)

/* A fast retransmit or a timeout happened since the last look (the counters moved): check the
 * window it left, against w, cwnd_ before it. Called from hooks.cwnd, and from the queue hook
 * for the reductions that left cwnd_ unchanged (hooks.cwnd fires on changes only, as ns-2's
 * TracedDouble writes a line only on a change), e.g. a timeout at cwnd_ 1. */
static int reduction(struct rules *r, const struct sim *s, int f)
{
    const struct tcp *t = tcp_of(s, f);
    double w = r->prev[f], now = tc_to_s(s->now);
    if (t->nfastrx != r->fastrx[f]) { /* RenoTcpAgent::dupack_action -> slowdown */
        r->fastrx[f] = t->nfastrx;
        r->n_fr++;
        if (t->p.precisionReduce_) {
            RULE(t->cwnd == halfwin_prec(t, w),
                 "t=%.9f flow %d: fast retransmit from %.17g: "
                 "cwnd_ %.17g, want windowd()/2 = %.17g",
                 now, f + 1, w, t->cwnd, halfwin_prec(t, w));
            r->want_ssthresh[f] = (int)halfwin_prec(t, w);
            r->n_fr_frac += halfwin_prec(t, w) != (double)halfwin_int(t, w);
        } else {
            RULE(t->cwnd == (double)halfwin_int(t, w),
                 "t=%.9f flow %d: fast retransmit from "
                 "%.17g: cwnd_ %.17g, want int(int(w)/2) = %d",
                 now, f + 1, w, t->cwnd, halfwin_int(t, w));
            r->want_ssthresh[f] = halfwin_int(t, w);
        }
        if (r->want_ssthresh[f] < 2) r->want_ssthresh[f] = 2;
        r->pending[f] = 1;
        return 1;
    }
    if (t->nrexmit != r->rexmit[f]) { /* TcpAgent::timeout -> slowdown */
        r->rexmit[f] = t->nrexmit;
        r->n_to++;
        RULE(t->cwnd == 1.0, "t=%.9f flow %d: timeout: cwnd_ %.17g, want 1", now, f + 1, t->cwnd);
        RULE(t->dupwnd == 0, "t=%.9f flow %d: timeout with dupwnd_ %d", now, f + 1, t->dupwnd);
        int h = t->p.precisionReduce_ ? (int)halfwin_prec(t, w) : halfwin_int(t, w);
        r->want_ssthresh[f] = h < 2 ? 2 : h;
        /* seen from hooks.cwnd the timer is not backed off yet; from the queue hook it is */
        r->backoff_before[f] = t->t_backoff;
        r->pending[f] = 2;
        if (r->to_time[f] > 0 && t->highest_ack == r->to_ack[f]) {
            tc_time iv = s->now - r->to_time[f];
            if (r->to_chain[f] && iv < tc_from_s(t->p.maxrto_)) {
                r->n_backoff_chk++;
                RULE(llabs(iv - 2 * r->to_interval[f]) <= 2,
                     "t=%.9f flow %d: back-to-back "
                     "timeouts %.9f s apart after %.9f s: the RTO did not double",
                     now, f + 1, tc_to_s(iv), tc_to_s(r->to_interval[f]));
            }
            r->to_interval[f] = iv;
            r->to_chain[f] = 1;
        } else {
            r->to_chain[f] = 0;
        }
        r->to_time[f] = s->now;
        r->to_ack[f] = t->highest_ack;
        return 2;
    }
    return 0;
}

static void on_cwnd_rules(void *ctx, const struct sim *s, int f)
{
    struct rules *r = ctx;
    const struct tcp *t = tcp_of(s, f);
    double w = r->prev[f], now = tc_to_s(s->now);
    if (reduction(r, s, f)) {
        /* checked */
    } else if (t->last_ack == 0 && t->p.delay_growth_ && ++r->at_syn[f] == 2) {
        /* the SYN's ACK: opencwnd() (the first assignment, checked below), then
         * cwnd_ = initial_window(), which is seen only when it changes cwnd_ */
        r->n_syn++;
        RULE(t->cwnd == t->wnd_init, "t=%.9f flow %d: SYN acked: cwnd_ %.17g, want %g", now, f + 1,
             t->cwnd, t->wnd_init);
    } else if (w < t->ssthresh) {
        r->n_ss++;
        RULE(t->cwnd == w + 1, "t=%.9f flow %d: slow start from %.17g (ssthresh_ %d): %.17g", now,
             f + 1, w, t->ssthresh, t->cwnd);
    } else {
        r->n_ca++;
        RULE(t->cwnd == w + t->p.increase_num_ / w,
             "t=%.9f flow %d: congestion avoidance from "
             "%.17g: %.17g, want + 1/cwnd_",
             now, f + 1, w, t->cwnd);
    }
    RULE(t->cwnd != w, "t=%.9f flow %d: hooks.cwnd for an unchanged cwnd_ %.17g", now, f + 1, w);
    r->prev[f] = t->cwnd;
}

static void on_queue_rules(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    (void)d;
    struct rules *r = ctx;
    if (what != '+' || p->type != PKT_DATA) return;
    int f = p->flow;
    const struct tcp *t = tcp_of(s, f);
    if (p->src != t->node) return;
    if (reduction(r, s, f) == 2) /* a timeout that left cwnd_ at 1: already backed off */
        r->backoff_before[f] = t->t_backoff < 64 ? t->t_backoff / 2 : -1;
    if (!r->pending[f]) return;
    double now = tc_to_s(s->now);
    /* the first packet the sender emits after the reduction is the retransmission */
    RULE(p->seqno == t->last_ack + 1,
         "t=%.9f flow %d: first packet after a %s is %d, want "
         "highest_ack_+1 = %d",
         now, f + 1, r->pending[f] == 1 ? "fast retransmit" : "timeout", p->seqno, t->last_ack + 1);
    RULE(t->ssthresh == r->want_ssthresh[f], "t=%.9f flow %d: after a %s ssthresh_ %d, want %d",
         now, f + 1, r->pending[f] == 1 ? "fast retransmit" : "timeout", t->ssthresh,
         r->want_ssthresh[f]);
    /* the retransmission timer: armed for now + RTO (its heap entry may be earlier: the timer
     * is lazy, the entry re-arms itself when it fires early; never later) */
    tc_time rto = tc_from_s(rtt_timeout(t));
    RULE(t->rtx_armed && t->rtx_time == s->now + rto,
         "t=%.9f flow %d: timer %s at %.9f, want "
         "now + %.9f",
         now, f + 1, t->rtx_armed ? "armed" : "not armed", tc_to_s(t->rtx_time), tc_to_s(rto));
    RULE(sched_pending(&s->sched, t->ev_rtx) && s->sched.ev[t->ev_rtx].time <= t->rtx_time,
         "t=%.9f flow %d: the timer's heap entry is missing or late", now, f + 1);
    if (r->pending[f] == 2) {
        int b = r->backoff_before[f];
        if (b >= 0)
            RULE(t->t_backoff == (b < 64 ? 2 * b : b),
                 "t=%.9f flow %d: timeout: t_backoff_ %d "
                 "-> %d",
                 now, f + 1, b, t->t_backoff);
        RULE(t->t_seqno == p->seqno, "t=%.9f flow %d: timeout: t_seqno_ %d", now, f + 1,
             t->t_seqno);
        r->n_tosent++;
    } else {
        RULE(t->dupwnd == 0, "t=%.9f flow %d: dupwnd_ %d while sending the fast retransmission",
             now, f + 1, t->dupwnd);
        r->n_frsent++;
    }
    r->pending[f] = 0;
}

static void run_rules(const char *file, const char *const *ov, int nov, tc_time until,
                      struct rules *r)
{
    load(file, ov, nov);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    memset(r, 0, sizeof *r);
    for (int f = 0; f < s.nflows; f++)
        r->prev[f] = tcp_of(&s, f)->cwnd;
    s.hooks.ctx = r;
    s.hooks.cwnd = on_cwnd_rules;
    s.hooks.queue = on_queue_rules;
    sim_run(&s, until);
    print_message("%s%s%s: %d slow-start, %d CA, %d SYN-acked, %d fast retransmits (%d sent), "
                  "%d timeouts (%d sent), %d fractional halvings, %d backoff doublings checked\n",
                  file, nov ? " --set " : "", nov ? ov[0] : "", r->n_ss, r->n_ca, r->n_syn, r->n_fr,
                  r->n_frsent, r->n_to, r->n_tosent, r->n_fr_frac, r->n_backoff_chk);
    if (r->err[0]) fail_msg("%s: %s", file, r->err);
    assert_true(r->n_syn <= s.nflows);
    sim_free(&s);
}

static void test_rules_single_loss_int(void **state)
{
    (void)state;
    struct rules r;
    run_rules("scenarios/single-loss.cfg", NULL, 0, 30 * TC_S, &r);
    assert_true(r.n_fr >= 5);
    assert_true(r.n_to >= 1);
    assert_true(r.n_ca > 1000);
    assert_int_equal(r.n_frsent, r.n_fr);
    assert_int_equal(r.n_tosent, r.n_to);
}

static void test_rules_single_loss_precise(void **state)
{
    (void)state;
    struct rules r;
    const char *ov[] = {"tcp.precisionReduce_=true"};
    run_rules("scenarios/single-loss.cfg", ov, 1, 30 * TC_S, &r);
    assert_true(r.n_fr >= 5);
    assert_true(r.n_fr_frac >= 1); /* some halving where w/2 != int(int(w)/2) */
    assert_true(r.n_ca > 1000);
}

static void test_rules_ca_scenario(void **state)
{
    (void)state;
    struct rules r;
    run_rules("scenarios/test-ca.cfg", NULL, 0, 8 * TC_S, &r);
    assert_int_equal(r.n_syn, 1); /* windowInit_ 60: the SYN's ACK changes cwnd_ 2 -> 60 */
    assert_int_equal(r.n_fr, 1);  /* from 60, capped by window_ 40: cwnd_ 20 */
    assert_int_equal(r.n_to, 1);
}

static void test_rules_paper3(void **state)
{
    (void)state;
    struct rules r;
    run_rules("scenarios/paper-3tcp.cfg", NULL, 0, 200 * TC_S, &r);
    assert_true(r.n_fr >= 5);
    assert_true(r.n_to >= 3);
}

/* No ACK ever arrives (scenarios/test-noack.cfg): timeouts at 3, 9, 21, 45, 93 s (RTO 3 s
 * from rtxcur_init_, doubling), then every maxrto_ = 60 s. */
static tc_time to_times[64];
static int nto;
static uint64_t nrexmit_seen;
/* cwnd_ stays 1 here, so the timeouts are seen in the queue hook, at their retransmission */
static void on_queue_timeouts(void *ctx, const struct sim *s, char what, int d,
                              const struct packet *p)
{
    on_queue_rules(ctx, s, what, d, p);
    if (tcp_of(s, 0)->nrexmit != nrexmit_seen && nto < 64) {
        nrexmit_seen = tcp_of(s, 0)->nrexmit;
        to_times[nto++] = s->now;
    }
}

static void test_timeout_backoff_noack(void **state)
{
    (void)state;
    load("scenarios/test-noack.cfg", NULL, 0);
    static struct sim s;
    static struct rules r;
    assert_int_equal(sim_init(&s, &sc), 0);
    memset(&r, 0, sizeof r);
    r.prev[0] = tcp_of(&s, 0)->cwnd;
    nto = 0;
    nrexmit_seen = 0;
    s.hooks.ctx = &r;
    s.hooks.cwnd = on_cwnd_rules;
    s.hooks.queue = on_queue_timeouts;
    sim_run(&s, sc.duration);
    if (r.err[0]) fail_msg("%s", r.err);
    const tc_time want[] = {3 * TC_S,  9 * TC_S,   21 * TC_S,  45 * TC_S,
                            93 * TC_S, 153 * TC_S, 213 * TC_S, 273 * TC_S};
    for (int i = 0; i < nto; i++)
        print_message("timeout %d at %.9f s, t_backoff_ now %d\n", i + 1, tc_to_s(to_times[i]),
                      i == nto - 1 ? tcp_of(&s, 0)->t_backoff : 0);
    assert_int_equal(nto, 8);
    for (int i = 0; i < 8; i++)
        assert_int_equal(to_times[i], want[i]);
    assert_int_equal(tcp_of(&s, 0)->t_backoff, 64);
    assert_int_equal(tcp_of(&s, 0)->nrexmit, 8);
    assert_int_equal(tcp_of(&s, 0)->nackpack, 0);
    assert_int_equal(tcp_of(&s, 0)->highest_ack, -1);
    assert_true(tcp_of(&s, 0)->cwnd == 1.0);
    assert_int_equal(tcp_of(&s, 0)->ssthresh, 2);
    assert_int_equal(tcp_of(&s, 0)->ndatapack, 9); /* the SYN and 8 retransmissions of it */
    assert_int_equal(sink_of(&s, 0)->received, 9);
    assert_int_equal(s.dirs[1].drops, 9); /* every ACK, at r->s */
    assert_true(r.n_backoff_chk >= 3);
    sim_free(&s);
}

/* boot_time_ unset: docs/scenarios.md says it is "drawn from ns-2's default RNG stream
 * (MRG32k3a, seed 12345) in agent-creation order, as ns-2 does" (TcpAgent::reset():
 * boot_time_ = Random::uniform(tcp_tick_)). So each flow's tick-clock offset is in
 * [0, tcpTick_) and, being successive draws, the three flows' offsets differ. */
static void test_boot_time_default_drawn(void **state)
{
    (void)state;
    static struct sim s;
    const char *ov[] = {"tcp.boot_time_=0.004"};
    load("scenarios/paper-3tcp.cfg", ov, 1); /* an explicit value is used as given */
    assert_int_equal(sim_init(&s, &sc), 0);
    for (int f = 0; f < s.nflows; f++)
        assert_true(tcp_of(&s, f)->boot_time == 0.004);
    sim_free(&s);
    load("scenarios/paper-3tcp.cfg", NULL, 0);
    for (int f = 0; f < sc.nflows; f++)
        assert_true(sc.flows[f].tcp.boot_time_ < 0); /* unset in the file */
    assert_int_equal(sim_init(&s, &sc), 0);
    for (int f = 0; f < s.nflows; f++) {
        double b = tcp_of(&s, f)->boot_time;
        print_message("flow %d: boot_time_ %.17g\n", f + 1, b);
        assert_true(b >= 0 && b < sc.flows[f].tcp.tcpTick_);
    }
    int distinct = tcp_of(&s, 0)->boot_time != tcp_of(&s, 1)->boot_time &&
                   tcp_of(&s, 1)->boot_time != tcp_of(&s, 2)->boot_time &&
                   tcp_of(&s, 0)->boot_time != tcp_of(&s, 2)->boot_time;
    double b0 = tcp_of(&s, 0)->boot_time;
    sim_free(&s);
    if (!distinct)
        fail_msg("boot_time_ unset is not drawn: the flows share the tick-clock offset %g", b0);
}

/* timerfix_ (ns-2 TcpAgent::newack): true re-arms the retransmission timer after the RTT
 * update, false before it (with the old RTO and the old backoff). The parameter is accepted
 * by the scenario parser, so either it is honoured or the scenario must be refused. Checked at
 * every new ACK that carries an RTT sample while data is outstanding: the state before the ACK
 * is taken when it is delivered to the sender (hooks.queue 'r'), the timer right after
 * newack() (hooks.cwnd, from opencwnd(), before send_much()). */
struct tfx {
    int have;
    double rtxcur;
    int backoff;
    int checked, differ;
    char err[256];
};
static struct tfx tfx;
static void on_queue_timerfix(void *ctx, const struct sim *s, char what, int d,
                              const struct packet *p)
{
    (void)ctx;
    const struct tcp *t = tcp_of(s, p->flow);
    if (what == 'r' && p->type == PKT_ACK && s->dirs[d].to == t->node) {
        tfx.have = 1;
        tfx.rtxcur = t->t_rtxcur;
        tfx.backoff = t->t_backoff;
    }
}
static void on_cwnd_timerfix(void *ctx, const struct sim *s, int f)
{
    (void)ctx;
    const struct tcp *t = tcp_of(s, f);
    if (!tfx.have || t->last_ack <= 0 || t->t_rtxcur == tfx.rtxcur || !t->rtx_armed) {
        tfx.have = 0;
        return;
    }
    tfx.have = 0;
    struct tcp old = *t;
    old.t_rtxcur = tfx.rtxcur;
    old.t_backoff = tfx.backoff;
    tc_time want_after = s->now + tc_from_s(rtt_timeout(t));
    tc_time want_before = s->now + tc_from_s(rtt_timeout(&old));
    tc_time want = t->p.timerfix_ ? want_after : want_before;
    tfx.checked++;
    tfx.differ += want_after != want_before;
    if (t->rtx_time != want && !tfx.err[0])
        snprintf(tfx.err, sizeof tfx.err,
                 "timerfix_ %d, t=%.9f: timer at %.9f; with the RTO "
                 "before the sample it is %.9f, after it %.9f",
                 t->p.timerfix_, tc_to_s(s->now), tc_to_s(t->rtx_time), tc_to_s(want_before),
                 tc_to_s(want_after));
}

static void run_timerfix(const char *setting)
{
    char path[2048], err[1024];
    const char *src = getenv("TCPCHAOS_SRC");
    snprintf(path, sizeof path, "%s/scenarios/single-loss.cfg", src ? src : ".");
    const char *ov[] = {setting};
    if (scenario_load(&sc, path, ov, 1, err, sizeof err) != 0) {
        /* refusing it is fine, if the message names it */
        print_message("--set %s refused: %s\n", setting, err);
        assert_non_null(strstr(err, "timerfix_"));
        return;
    }
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    memset(&tfx, 0, sizeof tfx);
    s.hooks.queue = on_queue_timerfix;
    s.hooks.cwnd = on_cwnd_timerfix;
    sim_run(&s, 30 * TC_S);
    sim_free(&s);
    print_message("%s: %d RTT-sample ACKs checked, %d where the two orders differ\n", setting,
                  tfx.checked, tfx.differ);
    if (tfx.err[0]) fail_msg("%s", tfx.err);
    assert_true(tfx.checked > 100);
    assert_true(tfx.differ > 10);
}

static void test_timerfix_true(void **state)
{
    (void)state;
    run_timerfix("tcp.timerfix_=true");
}

static void test_timerfix_false(void **state)
{
    (void)state;
    run_timerfix("tcp.timerfix_=false");
}

/* FTP stop (flow `stop`): ns-2.35's Application/FTP stop is `[$self agent] advance 0;
 * [$self agent] close`, and TcpAgent "advance 0" with data already sent does
 * advanceby(maxseq_ - curseq_): curseq_ = maxseq_, then send_much(). So after the stop no
 * sequence number >= maxseq_ is sent by send_much, and a flow stopped mid-transfer ends with
 * curseq_ == maxseq_ (at the stop instant). */
static void test_ftp_stop(void **state)
{
    (void)state;
    const char *ov[] = {"flows.tcp1.stop=2.5"};
    load("scenarios/single-loss.cfg", ov, 1);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    sim_run(&s, 2500 * TC_MS - 1);
    int32_t maxseq = tcp_of(&s, 0)->maxseq;
    sim_run(&s, 2500 * TC_MS);
    int32_t maxseq2 = tcp_of(&s, 0)->maxseq, curseq = tcp_of(&s, 0)->curseq;
    sim_run(&s, 30 * TC_S);
    int32_t maxseq_end = tcp_of(&s, 0)->maxseq, curseq_end = tcp_of(&s, 0)->curseq;
    sim_free(&s);
    /* nothing else happens at exactly 2.5 s in this run: the stop is the last event */
    assert_int_equal(maxseq2, maxseq);
    print_message("stopped at 2.5 s: maxseq_ %d, curseq_ %d\n", maxseq2, curseq);
    assert_true(maxseq_end <= curseq_end);
    assert_int_equal(curseq, maxseq2);
}

/* The observable consequence, measured with ns on scenarios/test-noack.cfg with the flow
 * stopped at 1 s (before the SYN's first timeout at 3 s): ns-2 sends 1 packet in 300 s
 * (ndatapack_ 1: after `advance 0` curseq_ = maxseq_ = 0, so send_much() never resends seqno
 * 0), where a curseq_ of maxseq_ + 1 resends the SYN at every timeout. */
static void test_ftp_stop_noack(void **state)
{
    (void)state;
    const char *ov[] = {"flows.tcp1.stop=1"};
    load("scenarios/test-noack.cfg", ov, 1);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    sim_run(&s, sc.duration);
    uint64_t sent = tcp_of(&s, 0)->ndatapack;
    sim_free(&s);
    assert_int_equal(sent, 1);
}

/* With syn_ false, seqno 0 is data, but ns-2.35's TcpAgent::output adds the header only in
 * `else if (useHeaders_ == true)` of `if (seqno == 0) {...}`: the first packet goes out as
 * packetSize_ bytes, every later one as packetSize_ + 40 (measured with ns on paper-3tcp:
 * "+ 0 0 1 tcp 512 ... 0" then "tcp 552" for seqno 1). */
static int first_sizes[2];
static void on_queue_sizes(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    (void)ctx;
    (void)s;
    if (what == '+' && d == 0 && p->type == PKT_DATA && p->flow == 0 && p->seqno < 2 &&
        !first_sizes[p->seqno])
        first_sizes[p->seqno] = p->size;
}

static void test_nosyn_first_packet_size(void **state)
{
    (void)state;
    const char *ov[] = {"tcp.syn_=false"};
    load("scenarios/paper-3tcp.cfg", ov, 1);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    first_sizes[0] = first_sizes[1] = 0;
    s.hooks.queue = on_queue_sizes;
    sim_run(&s, TC_S);
    sim_free(&s);
    print_message("syn_ false: seqno 0 is %d bytes, seqno 1 %d bytes\n", first_sizes[0],
                  first_sizes[1]);
    assert_int_equal(first_sizes[1], 552);
    assert_int_equal(first_sizes[0], 512);
}

/* ... and with the default syn_ true the SYN is 40 bytes */
static void test_syn_size(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg", NULL, 0);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    first_sizes[0] = first_sizes[1] = 0;
    s.hooks.queue = on_queue_sizes;
    sim_run(&s, TC_S);
    sim_free(&s);
    assert_int_equal(first_sizes[0], 40);
    assert_int_equal(first_sizes[1], 552);
}

/* ns-2.35 binds srtt_init_ and rttvar_init_ as *integers* (measured: `$tcp set srtt_init_ 2.7`
 * reads back 2, while rtxcur_init_, tcpTick_, minrto_ read back 2.7). So srtt_init_ 0.5 is 0 in
 * ns-2 and the estimator starts empty (the first sample then sets srtt = rtt, rttvar = rtt/2);
 * ns -> "srtt_ 0.500 / rttvar_ 0.250" at the first ACK of paper-3tcp with srtt_init_ 0.5.
 * Either the value is refused as a non-integer, or it is truncated as ns-2 does. */
static void test_estimator_init_integers(void **state)
{
    (void)state;
    char path[2048], err[1024];
    const char *src = getenv("TCPCHAOS_SRC");
    snprintf(path, sizeof path, "%s/scenarios/paper-3tcp.cfg", src ? src : ".");
    const char *ov[] = {"tcp.srtt_init_=0.5", "tcp.rttvar_init_=2.5"};
    if (scenario_load(&sc, path, ov, 2, err, sizeof err) != 0) {
        print_message("refused: %s\n", err);
        assert_non_null(strstr(err, "_init_"));
        return;
    }
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    int srtt = tcp_of(&s, 0)->t_srtt, rttvar = tcp_of(&s, 0)->t_rttvar;
    sim_free(&s);
    print_message("srtt_init_ 0.5, rttvar_init_ 2.5: t_srtt_ %d, t_rttvar_ %d\n", srtt, rttvar);
    assert_int_equal(rttvar, 200 << 2); /* int(2)/0.01 << 2 */
    assert_int_equal(srtt, 0);          /* int(0)/0.01 << 3 */
}

/* ---- 5. RTT estimator and RTO, in isolation ---- */
static void mk_tcp(struct tcp *t, double boot)
{
    struct tcp_params p;
    tcp_params_ns2_defaults(&p);
    tcp_init(t, 0, 0, 1, &p, boot, &tcp_reno);
}

static void test_rtt_init(void **state)
{
    (void)state;
    struct tcp t;
    mk_tcp(&t, 0.005);
    assert_int_equal(t.t_srtt, 0);           /* int(srtt_init_/tcpTick_) << 3 */
    assert_int_equal(t.t_rttvar, 1200 << 2); /* int(12/0.01) << 2 */
    assert_true(t.t_rtxcur == 3.0);
    assert_int_equal(t.t_backoff, 1);
    assert_true(rtt_timeout(&t) == 3.0);
}

static void test_rtt_samples(void **state)
{
    (void)state;
    struct tcp t;
    mk_tcp(&t, 0.005); /* the tick clock is half a tick off: tickoff is ~0.005 s */
    struct {
        double tao;
        int rtt, srtt, rttvar, rtx;
    } want[] = {
        {0.5, 50, 400, 100, 150},  /* first sample: srtt = rtt, rttvar = rtt/2 */
        {0.3, 30, 380, 95, 142},   /* d=-20: srtt 400-20; |d|-25 = -5 */
        {0.8, 80, 413, 105, 156},  /* d=33 */
        {0.001, 1, 363, 129, 174}, /* int(0.6) = 0, floored to 1 tick */
    };
    double now = 10.0;
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        now += 1.0;
        rtt_update(&t, now, want[i].tao);
        assert_int_equal(t.t_rtt, want[i].rtt);
        assert_int_equal(t.t_srtt, want[i].srtt);
        assert_int_equal(t.t_rttvar, want[i].rttvar);
        assert_true(t.t_rtxcur == want[i].rtx * 0.01);
        assert_true(rtt_timeout(&t) == want[i].rtx * 0.01);
    }
    /* the tick offset of the send time counts: 95.2 ms sent 9.9 ms into a tick is 10 ticks */
    mk_tcp(&t, 0.0);
    rtt_update(&t, 1.1051, 0.0952);
    assert_int_equal(t.t_rtt, 10);
    mk_tcp(&t, 0.0);
    rtt_update(&t, 1.0972, 0.0952); /* sent 2 ms into a tick: int(9.72) */
    assert_int_equal(t.t_rtt, 9);
    /* ns-2 keeps delta in a short: a 40000-tick sample against srtt 1 tick wraps */
    mk_tcp(&t, 0.005);
    t.t_srtt = 8;
    t.t_rttvar = 2;
    rtt_update(&t, 500.0, 400.0);
    assert_int_equal(t.t_rtt, 40000);
    assert_int_equal(t.t_srtt, 1);       /* 8 + (short)39999 <= 0 */
    assert_int_equal(t.t_rttvar, 25539); /* 2 + 25537 */
    assert_true(t.t_rtxcur == 25539 * 0.01);
}

static void test_rto_backoff(void **state)
{
    (void)state;
    struct tcp t;
    mk_tcp(&t, 0.005);
    rtt_update(&t, 11.0, 0.5); /* srtt 400, rttvar 100, rtxcur 1.5 s */
    double want[] = {3, 6, 12, 24, 48, 60, 60, 60};
    int wantb[] = {2, 4, 8, 16, 32, 64, 64, 64};
    for (int i = 0; i < 8; i++) {
        rtt_backoff(&t);
        assert_int_equal(t.t_backoff, wantb[i]);
        if (rtt_timeout(&t) != want[i])
            fail_msg("backoff %d: RTO %.17g, want %g", i + 1, rtt_timeout(&t), want[i]);
        if (i == 2) { /* t_backoff_ 8: not folded yet */
            assert_int_equal(t.t_srtt, 400);
            assert_int_equal(t.t_rttvar, 100);
        }
        if (i == 3) { /* t_backoff_ 16 > 8: srtt folded into rttvar */
            assert_int_equal(t.t_srtt, 0);
            assert_int_equal(t.t_rttvar, 150);
        }
    }
    assert_int_equal(t.t_rttvar, 150); /* later folds add srtt 0 */
    assert_true(t.t_rtxcur == 1.5);    /* backoff never touches rtxcur */
    /* after the fold, the next sample restarts the estimator */
    rtt_update(&t, 100.0, 0.3);
    assert_int_equal(t.t_srtt, 240);
    assert_int_equal(t.t_rttvar, 60);
    assert_true(t.t_rtxcur == 90 * 0.01);
    assert_true(rtt_timeout(&t) == 90 * 0.01 * 64); /* still backed off: 57.6 s < 60 */
    t.t_backoff = 1;                                /* what newack() does */
    assert_true(rtt_timeout(&t) == 0.9);
}

static void test_rto_clamps(void **state)
{
    (void)state;
    struct tcp t;
    mk_tcp(&t, 0.005);
    rtt_update(&t, 11.0, 0.001); /* 1 tick: srtt 8, rttvar 2, rtxcur 0.03 s */
    assert_true(t.t_rtxcur == 3 * 0.01);
    /* rfc2988_: minrto_ applies before the backoff */
    assert_true(rtt_timeout(&t) == 0.2);
    t.t_backoff = 2;
    assert_true(rtt_timeout(&t) == 0.4);
    t.t_backoff = 8;
    assert_true(rtt_timeout(&t) == 1.6);
    /* without rfc2988_: backoff first, then the minrto_ floor */
    t.p.rfc2988_ = 0;
    t.t_backoff = 2;
    assert_true(rtt_timeout(&t) == 0.2);
    t.t_backoff = 8;
    assert_true(rtt_timeout(&t) == 0.03 * 8);
    /* maxrto_ */
    t.t_backoff = 4096;
    assert_true(rtt_timeout(&t) == 60);
    /* the 2 * tcpTick_ floor */
    t.p.rfc2988_ = 1;
    t.p.minrto_ = 0;
    t.t_backoff = 1;
    t.t_rtxcur = 0.005;
    assert_true(rtt_timeout(&t) == 0.02);
    /* rfc2988_ + backoff capped: t_backoff_ stops doubling at 64 once RTO >= maxrto_ */
    mk_tcp(&t, 0.005);
    t.t_rtxcur = 0.5;
    for (int i = 0; i < 12; i++)
        rtt_backoff(&t);
    assert_int_equal(t.t_backoff, 128); /* 0.5 * 64 = 32 < 60: one more doubling */
    assert_true(rtt_timeout(&t) == 60);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_noloss_throughput),
        cmocka_unit_test(test_slowstart_doubling),
        cmocka_unit_test(test_ca_per_rtt),
        cmocka_unit_test(test_rules_single_loss_int),
        cmocka_unit_test(test_rules_single_loss_precise),
        cmocka_unit_test(test_rules_ca_scenario),
        cmocka_unit_test(test_rules_paper3),
        cmocka_unit_test(test_timeout_backoff_noack),
        cmocka_unit_test(test_boot_time_default_drawn),
        cmocka_unit_test(test_timerfix_true),
        cmocka_unit_test(test_timerfix_false),
        cmocka_unit_test(test_ftp_stop),
        cmocka_unit_test(test_ftp_stop_noack),
        cmocka_unit_test(test_nosyn_first_packet_size),
        cmocka_unit_test(test_syn_size),
        cmocka_unit_test(test_estimator_init_integers),
        cmocka_unit_test(test_rtt_init),
        cmocka_unit_test(test_rtt_samples),
        cmocka_unit_test(test_rto_backoff),
        cmocka_unit_test(test_rto_clamps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

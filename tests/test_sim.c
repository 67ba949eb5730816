/* test_sim.c: whole simulations (engine/sim.c) on the paper's 3-flow network, 200 s.
 *
 *  - conservation: for every flow, data packets sent = received by the sink + dropped + in
 *    flight (walking every direction's ring from head to tail), and the same for ACKs; every
 *    queue's arrivals = departures + drops + held; no packet leaks from the pool;
 *  - the statistics in struct run_stats (summary.json) add up;
 *  - determinism: two runs give identical loss streams, and so does a run cut into many
 *    sim_run chunks;
 *  - sim_clone mid-run: original and clone continue with identical loss streams, equal to an
 *    uninterrupted run, and the clone survives the original being freed. */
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
#include "engine/summary.h"
#include "tcp/sink.h"
#include "tcp/tcp.h"

#define TEST_MAX_FLOWS 64 /* the test scenarios have fewer */

static struct scenario sc;

static void load(const char *rel)
{
    char path[2048], err[1024];
    const char *src = getenv("TCPCHAOS_SRC");
    snprintf(path, sizeof path, "%s/%s", src ? src : ".", rel);
    if ((scenario_free(&sc), scenario_load)(&sc, path, NULL, 0, err, sizeof err) != 0)
        fail_msg("cannot load %s: %s", path, err);
}

/* ---- a drop recorder ---- */
struct drop {
    tc_time t;
    int64_t uid;
    int32_t seqno;
    int16_t flow;
    int8_t type;
    int8_t d;
};
struct drops {
    struct drop *v;
    int n, cap;
    uint64_t by_flow[TEST_MAX_FLOWS][2]; /* [flow][type] */
};

static void on_drop(void *ctx, const struct sim *s, int d, const struct packet *p)
{
    struct drops *r = ctx;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 1024;
        r->v = realloc(r->v, sizeof *r->v * (size_t)r->cap);
        assert_non_null(r->v);
    }
    struct drop x;
    memset(&x, 0, sizeof x); /* padding too: records are compared with memcmp */
    x.t = s->now;
    x.uid = p->uid;
    x.seqno = p->seqno;
    x.flow = p->flow;
    x.type = p->type;
    x.d = (int8_t)d;
    r->v[r->n++] = x;
    r->by_flow[p->flow][p->type]++;
}

static void drops_reset(struct drops *r)
{
    free(r->v);
    memset(r, 0, sizeof *r);
}

static void same_drops(const struct drops *a, const struct drops *b, const char *what)
{
    int n = a->n < b->n ? a->n : b->n;
    for (int i = 0; i < n; i++)
        if (memcmp(&a->v[i], &b->v[i], sizeof a->v[i]) != 0)
            fail_msg("%s: loss %d differs: t=%.9f flow %d seq %d vs t=%.9f flow %d seq %d", what, i,
                     tc_to_s(a->v[i].t), a->v[i].flow, a->v[i].seqno, tc_to_s(b->v[i].t),
                     b->v[i].flow, b->v[i].seqno);
    if (a->n != b->n) fail_msg("%s: %d losses vs %d", what, a->n, b->n);
}

/* ---- conservation ---- */
static void check_conservation(const struct sim *s, const struct drops *r)
{
    uint64_t fly[TEST_MAX_FLOWS][2];
    memset(fly, 0, sizeof fly);
    int32_t held = 0;
    for (int d = 0; d < s->ndirs; d++) {
        const struct linkdir *l = &s->dirs[d];
        for (uint32_t i = l->head; i != l->tail; i++) {
            const struct packet *p = &s->pool.pk[lentry_pkt(&l->ring[i & l->mask])];
            assert_true(p->type == PKT_DATA || p->type == PKT_ACK);
            assert_true(p->flow >= 0 && p->flow < s->nflows);
            fly[p->flow][p->type]++;
            held++;
        }
        /* per queue: everything that arrived left, was dropped, or is still held */
        uint64_t in_ring = l->tail - l->head;
        if (l->arrivals != l->departures + l->drops + in_ring)
            fail_msg("t=%.3f dir %d: arrivals %llu != departures %llu + drops %llu + held %llu",
                     tc_to_s(s->now), d, (unsigned long long)l->arrivals,
                     (unsigned long long)l->departures, (unsigned long long)l->drops,
                     (unsigned long long)in_ring);
        assert_true(link_waiting(l) >= 0 && (uint32_t)link_waiting(l) <= in_ring);
        assert_true(link_waiting(l) <= l->limit - 1);
    }
    uint64_t link_data_drops = 0, link_drops = 0, flow_drops = 0;
    for (int d = 0; d < s->ndirs; d++) {
        link_data_drops += s->dirs[d].data_drops;
        link_drops += s->dirs[d].drops;
    }
    for (int f = 0; f < s->nflows; f++) {
        const struct tcp *t = tcp_of(s, f);
        const struct sink *k = sink_of(s, f);
        flow_drops += s->flow_drops[f];
        assert_int_equal(s->flow_drops[f], r->by_flow[f][PKT_DATA]);
        uint64_t rhs = k->received + r->by_flow[f][PKT_DATA] + fly[f][PKT_DATA];
        if (t->ndatapack != rhs)
            fail_msg("t=%.3f flow %d: data sent %llu != received %llu + dropped %llu + in flight "
                     "%llu",
                     tc_to_s(s->now), f + 1, (unsigned long long)t->ndatapack,
                     (unsigned long long)k->received, (unsigned long long)r->by_flow[f][PKT_DATA],
                     (unsigned long long)fly[f][PKT_DATA]);
        /* one ACK per data packet received */
        uint64_t arhs = t->nackpack + r->by_flow[f][PKT_ACK] + fly[f][PKT_ACK];
        if (k->received != arhs)
            fail_msg("t=%.3f flow %d: ACKs sent %llu != received %llu + dropped %llu + in flight "
                     "%llu",
                     tc_to_s(s->now), f + 1, (unsigned long long)k->received,
                     (unsigned long long)t->nackpack, (unsigned long long)r->by_flow[f][PKT_ACK],
                     (unsigned long long)fly[f][PKT_ACK]);
        /* sequence sanity */
        assert_true(t->highest_ack < t->t_seqno);
        assert_true(t->maxseq < t->t_seqno || t->t_seqno <= t->maxseq + 1);
        assert_true(k->next - 1 >= t->highest_ack);
        assert_true((uint64_t)(t->maxseq + 1) + t->nrexmitpack == t->ndatapack);
    }
    assert_int_equal(link_data_drops, flow_drops);
    assert_int_equal(link_drops, (uint64_t)r->n);
    assert_int_equal(s->pool.used, held);
}

static void test_conservation(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg");
    static struct sim s;
    static struct drops r;
    drops_reset(&r);
    assert_int_equal(sim_init(&s, &sc), 0);
    s.hooks.ctx = &r;
    s.hooks.drop = on_drop;
    for (int k = 1; k <= 40; k++) {
        sim_run(&s, k * 5 * TC_S);
        check_conservation(&s, &r);
    }
    print_message("paper-3tcp 200 s: %d drops, pool %d packets in flight\n", r.n, s.pool.used);
    assert_true(r.n > 50);
    sim_free(&s);
    drops_reset(&r);
}

/* ---- the run statistics add up ---- */
struct area {
    double area[TEST_MAX_FLOWS], last[TEST_MAX_FLOWS];
    tc_time since[TEST_MAX_FLOWS];
};
static void on_cwnd_area(void *ctx, const struct sim *s, int f)
{
    struct area *a = ctx;
    if (tcp_of(s, f)->started) {
        a->area[f] += a->last[f] * tc_to_s(s->now - a->since[f]);
    }
    a->since[f] = s->now;
    a->last[f] = tcp_of(s, f)->cwnd;
}

static void test_summary_stats(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg");
    static struct sim s;
    static struct area a;
    memset(&a, 0, sizeof a);
    assert_int_equal(sim_init(&s, &sc), 0);
    for (int f = 0; f < s.nflows; f++) {
        a.last[f] = tcp_of(&s, f)->cwnd;
        a.since[f] = sc.flows[f].start;
    }
    s.hooks.ctx = &a;
    s.hooks.cwnd = on_cwnd_area;
    tc_time end = 200 * TC_S;
    sim_run(&s, end);
    struct run_stats st;
    assert_int_equal(summary_from_sim(&st, &s, 1.0), 0);
    assert_true(st.sim_seconds == 200.0);
    double tot = 0;
    uint64_t fdrops = 0, qdata = 0, qdrops = 0;
    for (int f = 0; f < s.nflows; f++) {
        const struct flow_stats *fs = &st.flows[f];
        const struct tcp *t = tcp_of(&s, f);
        assert_int_equal(fs->sent, t->ndatapack);
        assert_int_equal(fs->retransmits, t->nrexmitpack);
        assert_int_equal(fs->drops, s.flow_drops[f]);
        assert_int_equal(fs->timeouts, t->nrexmit);
        assert_int_equal(fs->fast_retransmits, t->nfastrx);
        assert_true(fs->acked <= fs->sent - fs->retransmits);
        assert_true(fs->drops <= fs->sent);
        /* mean_cwnd: the time average of cwnd_ over the flow's active time */
        double area = a.area[f] + a.last[f] * tc_to_s(end - a.since[f]);
        double active = tc_to_s(end - sc.flows[f].start);
        double mean = area / active;
        if (fabs(fs->mean_cwnd / mean - 1) > 1e-9)
            fail_msg("flow %d: mean_cwnd %.17g, the trace integrates to %.17g", f + 1,
                     fs->mean_cwnd, mean);
        /* throughput: in-order payload at the sink over the active time */
        double thr = 8.0 * 512 * (double)(sink_of(&s, f)->next - 1) / active;
        if (fabs(fs->throughput_bps / thr - 1) > 1e-9)
            fail_msg("flow %d: throughput %.17g, want %.17g", f + 1, fs->throughput_bps, thr);
        tot += fs->throughput_bps;
        fdrops += fs->drops;
    }
    /* the flows share a 1 Mb/s line of 552-byte packets carrying 512 bytes of payload */
    print_message("total throughput %.1f b/s (line %.1f)\n", tot, 1e6 * 512 / 552);
    assert_true(tot <= 1e6 * 512 / 552 * 1.001);
    assert_true(tot >= 1e6 * 512 / 552 * 0.8);
    for (int q = 0; q < st.nqueues; q++) {
        qdata += st.queues[q].data_drops;
        qdrops += st.queues[q].drops;
        assert_true(st.queues[q].data_drops <= st.queues[q].drops);
        assert_true(st.queues[q].max_occupancy <= st.queues[q].limit - 1);
    }
    assert_int_equal(qdata, fdrops);
    assert_int_equal(qdrops, fdrops);              /* the ACK path never overflows here */
    assert_true(st.queues[0].max_occupancy == 99); /* r0-r1 fills (limit 100) */
    assert_string_equal(st.queues[0].link, "r0-r1");
    summary_release(&st);
    sim_free(&s);
}

/* ---- determinism ---- */
static void run_recording(struct drops *r, tc_time chunk, uint64_t *events)
{
    static struct sim s;
    drops_reset(r);
    assert_int_equal(sim_init(&s, &sc), 0);
    s.hooks.ctx = r;
    s.hooks.drop = on_drop;
    if (chunk <= 0) {
        assert_int_equal(sim_run(&s, TC_NEVER), 1);
    } else {
        uint64_t rng = 12345;
        while (!sim_run(&s, s.now + chunk * (tc_time)(1 + (rng % 7)))) {
            rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
            rng >>= 11;
        }
    }
    assert_int_equal(s.now, sc.duration);
    *events = s.events;
    sim_free(&s);
}

static void test_two_runs_identical(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg");
    sc.duration = 200 * TC_S;
    static struct drops a, b, c;
    uint64_t ea, eb, ec;
    run_recording(&a, 0, &ea);
    run_recording(&b, 0, &eb);
    same_drops(&a, &b, "two runs");
    assert_int_equal(ea, eb);
    /* cut into ~1 ms..7 ms pieces: the stopping points must not matter */
    run_recording(&c, TC_MS, &ec);
    same_drops(&a, &c, "one run vs a chunked run");
    assert_int_equal(ea, ec);
    assert_true(a.n > 50);
    drops_reset(&a);
    drops_reset(&b);
    drops_reset(&c);
}

/* ---- the queue table (net/queue.h): the general path is the fast path ----
 * A discipline that decides exactly as DropTail, but is not &droptail_ops, goes through the
 * table's admit and dequeued calls instead of the link's inlined DropTail decision: the loss
 * streams must be identical, and dequeued must hear every packet that began serialisation. */
static uint64_t nadmit, ndequeued;
static int test_admit(struct sim *s, struct linkdir *l, void *q, const struct packet *p,
                      int waiting)
{
    (void)s, (void)q, (void)p;
    nadmit++;
    return droptail_admits(waiting, l->limit);
}
static void test_dequeued(struct sim *s, struct linkdir *l, void *q, const struct packet *p,
                          const struct lentry *e)
{
    (void)s, (void)l, (void)q, (void)p, (void)e;
    ndequeued++;
}
static const struct queue_ops test_queue = {
    .name = "Queue/Test", .fifo = 1, .admit = test_admit, .dequeued = test_dequeued};

static void test_queue_table(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg");
    sc.duration = 200 * TC_S;
    static struct drops a, b;
    uint64_t ea;
    run_recording(&a, 0, &ea);
    static struct sim s;
    drops_reset(&b);
    assert_int_equal(sim_init(&s, &sc), 0);
    for (int d = 0; d < s.ndirs; d++)
        s.dirs[d].q = &test_queue;
    s.hooks.ctx = &b;
    s.hooks.drop = on_drop;
    nadmit = ndequeued = 0;
    assert_int_equal(sim_run(&s, TC_NEVER), 1);
    same_drops(&a, &b, "DropTail inlined vs through the queue table");
    assert_int_equal(s.events, ea);
    uint64_t arrivals = 0, drops = 0, held = 0;
    for (int d = 0; d < s.ndirs; d++) {
        const struct linkdir *l = &s.dirs[d];
        arrivals += l->arrivals;
        drops += l->drops;
        for (uint32_t i = l->head; i != l->tail; i++) /* accepted, not yet dequeued */
            held += !lentry_ready(&l->ring[i & l->mask]);
    }
    assert_int_equal(nadmit, arrivals);
    assert_int_equal(ndequeued, arrivals - drops - held);
    assert_true(a.n > 50);
    assert_ptr_equal(queue_find("DropTail"), &droptail_ops);
    assert_ptr_equal(queue_find("Queue/DropTail"), &droptail_ops);
    assert_ptr_equal(queue_find("RED"), &red_ops);
    assert_ptr_equal(queue_find("Queue/RED"), &red_ops);
    assert_null(queue_find("CoDel"));
    sim_free(&s);
    drops_reset(&a);
    drops_reset(&b);
}

/* types[f]: flow f's sender class (every class clones, and serialises, through its table);
 * red: Queue/RED on the bottleneck (its state and the RNG it draws from clone too); sink: every
 * flow's receiver class (DelAck's timers and held packets, SACK state, clone and serialise) */
static void clone_check_qs(const enum tcp_type *types, int red, enum sink_type sink)
{
    load("scenarios/paper-3tcp.cfg");
    sc.duration = 200 * TC_S;
    for (int f = 0; f < sc.nflows; f++)
        sc.flows[f].tcp.type = types[f];
    if (red) queue_conf_defaults(&sc.links[0].queue[0], &red_ops);
    for (int f = 0; f < sc.nflows; f++)
        sc.flows[f].sink.type = sink, sc.flows[f].sink.interval_ = 0.1,
        sc.flows[f].sink.maxSackBlocks_ = 3;
    static struct sim s0, s1, s2;
    static struct drops ref, r1, r2;
    uint64_t ev;
    /* reference: uninterrupted */
    run_recording(&ref, 0, &ev);
    int from = 0;
    while (from < ref.n && ref.v[from].t <= 100 * TC_S + 123456789)
        from++;
    assert_true(from > 10 && from < ref.n - 10);

    drops_reset(&r1);
    drops_reset(&r2);
    assert_int_equal(sim_init(&s1, &sc), 0);
    s1.hooks.ctx = &r1;
    s1.hooks.drop = on_drop;
    sim_run(&s1, 100 * TC_S + 123456789); /* mid-run, between events */
    assert_int_equal(r1.n, from);
    drops_reset(&r1);
    assert_int_equal(sim_clone(&s2, &s1), 0);
    assert_ptr_not_equal(s2.dirs, s1.dirs);
    assert_ptr_not_equal(s2.pool.pk, s1.pool.pk);
    s2.hooks.ctx = &r2; /* hooks are copied as they are */
    /* a second clone, to be run after its source is freed */
    assert_int_equal(sim_clone(&s0, &s1), 0);
    struct drops r0 = {0};
    s0.hooks.ctx = &r0;
    struct state_buf b1, b2;
    state_buf_init(&b1);
    state_buf_init(&b2);
    assert_int_equal(state_serialize(&s1, &b1), 0);
    assert_int_equal(state_serialize(&s2, &b2), 0);
    assert_true(state_equal(&b1, &b2) && b1.n > 100);
    if (red) { /* the RNG's state is part of the state: one draw more changes it */
        struct sim s3;
        assert_int_equal(sim_clone(&s3, &s1), 0);
        (void)rng_u01(&s3.rng);
        assert_int_equal(state_serialize(&s3, &b2), 0);
        assert_false(state_equal(&b1, &b2));
        sim_free(&s3);
    }
    state_buf_free(&b1);
    state_buf_free(&b2);

    sim_run(&s1, TC_NEVER);
    assert_int_equal(s2.now, 100 * TC_S + 123456789); /* running s1 did not move s2 */
    sim_free(&s1);                                    /* s0 and s2 must not share anything */
    sim_run(&s2, TC_NEVER);
    sim_run(&s0, TC_NEVER);
    same_drops(&r1, &r2, "original vs clone after the clone point");
    same_drops(&r1, &r0, "original vs clone of a freed original");
    struct drops tail = {.v = ref.v + from, .n = ref.n - from};
    same_drops(&tail, &r1, "uninterrupted run vs original after cloning");
    assert_int_equal(s0.events, ev);
    assert_int_equal(s2.events, ev);
    sim_free(&s2);
    sim_free(&s0);
    drops_reset(&r0);
    drops_reset(&r1);
    drops_reset(&r2);
    drops_reset(&ref);
}

static void clone_check_q(const enum tcp_type *types, int red)
{
    clone_check_qs(types, red > 0, red > 1 ? SINK_DELACK : SINK_TCPSINK);
}

static void clone_check(const enum tcp_type *types)
{
    clone_check_q(types, 0);
}

static void test_clone_red(void **state)
{
    (void)state;
    static const enum tcp_type reno[] = {TCP_RENO, TCP_RENO, TCP_RENO};
    static const enum tcp_type mixed[] = {TCP_TAHOE, TCP_NEWRENO, TCP_RENO};
    clone_check_q(reno, 1);
    clone_check_q(mixed, 1);
    clone_check_q(mixed, 2);
}

static void test_clone_continues_identically(void **state)
{
    (void)state;
    static const enum tcp_type reno[] = {TCP_RENO, TCP_RENO, TCP_RENO};
    clone_check(reno);
}

static void test_clone_other_senders(void **state)
{
    (void)state;
    static const enum tcp_type tahoe[] = {TCP_TAHOE, TCP_TAHOE, TCP_TAHOE};
    static const enum tcp_type newreno[] = {TCP_NEWRENO, TCP_NEWRENO, TCP_NEWRENO};
    static const enum tcp_type mixed[] = {TCP_TAHOE, TCP_NEWRENO, TCP_RENO};
    clone_check(tahoe);
    clone_check(newreno);
    clone_check(mixed);
}

/* Sack1 senders: the scoreboard, the receivers' SACK state and the ACKs' SACK blocks in
 * flight clone and serialise; with plain sinks too (no SACK blocks at all) */
static void test_clone_sack(void **state)
{
    (void)state;
    static const enum tcp_type sack[] = {TCP_SACK1, TCP_SACK1, TCP_SACK1};
    static const enum tcp_type mixed[] = {TCP_SACK1, TCP_NEWRENO, TCP_RENO};
    clone_check_qs(sack, 0, SINK_SACK1);
    clone_check_qs(sack, 0, SINK_TCPSINK);
    clone_check_qs(mixed, 1, SINK_SACK1_DELACK);
}

/* Static shortest-path routing with link costs: a diamond a-b-d / a-c-d. */
static void test_routes(void **state)
{
    (void)state;
    static struct scenario d;
    static struct sc_link dl[4];
    memset(&d, 0, sizeof d);
    d.links = dl;
    d.nnodes = 4; /* a b c d */
    int ends[4][2] = {{0, 1}, {0, 2}, {1, 3}, {2, 3}};
    for (int l = 0; l < 4; l++) {
        d.links[l].a = ends[l][0];
        d.links[l].b = ends[l][1];
        d.links[l].cost = 1;
    }
    d.nlinks = 4;
    struct route rt;
    int path[8];
    assert_int_equal(route_compute(&rt, &d), 0);
    int n = route_path(&rt, &d, 0, 3, path, 8);
    assert_int_equal(n, 2); /* a tie: either way is 2 hops */
    assert_true((path[0] == 0 && path[1] == 4) || (path[0] == 2 && path[1] == 6));
    n = route_path(&rt, &d, 3, 0, path, 8); /* the reverse uses the reverse directions */
    assert_int_equal(n, 2);
    assert_true(path[0] % 2 == 1 && path[1] % 2 == 1);
    assert_int_equal(route_next(&rt, 1, 1), -1);
    route_free(&rt);
    d.links[0].cost = 5; /* a-b expensive: a->d goes via c */
    assert_int_equal(route_compute(&rt, &d), 0);
    n = route_path(&rt, &d, 0, 3, path, 8);
    assert_int_equal(n, 2);
    assert_int_equal(path[0], 2);           /* a->c */
    assert_int_equal(path[1], 6);           /* c->d */
    n = route_path(&rt, &d, 1, 0, path, 8); /* b->a: direct costs 5, b-d-c-a costs 3 */
    assert_int_equal(n, 3);
    route_free(&rt);
    d.nlinks = 1; /* c and d cut off */
    assert_int_equal(route_compute(&rt, &d), 0);
    assert_int_equal(route_next(&rt, 0, 3), -1);
    assert_int_equal(route_path(&rt, &d, 0, 3, path, 8), -1);
    route_free(&rt);
}

/* The scenario seed is ns-2's defaultRNG seed: it only moves boot_time_, which changes the
 * RTT samples and so the run; the same seed, the same run. */
static void test_seed(void **state)
{
    (void)state;
    load("scenarios/paper-3tcp.cfg");
    sc.duration = 100 * TC_S;
    static struct drops a, b, c;
    uint64_t ea, eb, ec;
    sc.seed = 1;
    run_recording(&a, 0, &ea);
    sc.seed = 7;
    run_recording(&b, 0, &eb);
    run_recording(&c, 0, &ec);
    same_drops(&b, &c, "seed 7 twice");
    int same = a.n == b.n && memcmp(a.v, b.v, sizeof *a.v * (size_t)a.n) == 0;
    assert_false(same);
    drops_reset(&a);
    drops_reset(&b);
    drops_reset(&c);
}

/* Time is exact: an event's time is now + now_sub / div ns (core/sim.h), whole ticks of 1/div ns
 * chosen so that every packet time is whole, so it must equal the true time. ns-2's double clock_
 * is the true time to ~1e-6 ns at these magnitudes (ulp(30 s) = 3.6e-6 ns), and s->now_clk holds
 * it. A 1.5 Mb/s line makes packet times non-integral (40 B = 213333.33 ns, 552 B =
 * 2944000 ns), so any rounding that is not carried drifts. */
static double drift_max;
static tc_time drift_at;
static void on_queue_drift(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    (void)ctx;
    (void)what;
    (void)d;
    (void)p;
    double exact = (double)s->now + (double)s->now_sub / (double)s->sched.div;
    double dd = fabs(exact - s->now_clk * 1e9);
    if (dd > drift_max) {
        drift_max = dd;
        drift_at = s->now;
    }
}

static void test_integer_clock_no_drift(void **state)
{
    (void)state;
    char path[2048], err[1024];
    const char *src = getenv("TCPCHAOS_SRC");
    snprintf(path, sizeof path, "%s/scenarios/single-loss.cfg", src ? src : ".");
    const char *ov[] = {"links.r-d.rate=1.5Mb"};
    if ((scenario_free(&sc), scenario_load)(&sc, path, ov, 1, err, sizeof err) != 0)
        fail_msg("%s", err);
    static struct sim s;
    assert_int_equal(sim_init(&s, &sc), 0);
    drift_max = 0;
    s.hooks.queue = on_queue_drift;
    sim_run(&s, sc.duration);
    sim_free(&s);
    print_message("single-loss at 1.5 Mb/s: max |integer time - ns-2 clock| = %.1f ns (t=%.3f)\n",
                  drift_max, tc_to_s(drift_at));
    if (drift_max > 0.01) /* exact, give or take the double clock's own rounding */
        fail_msg("the integer clock drifts from the true (ns-2) time by %.1f ns at t=%.3f s",
                 drift_max, tc_to_s(drift_at));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_summary_stats),
        cmocka_unit_test(test_two_runs_identical),
        cmocka_unit_test(test_queue_table),
        cmocka_unit_test(test_clone_continues_identically),
        cmocka_unit_test(test_clone_other_senders),
        cmocka_unit_test(test_clone_red),
        cmocka_unit_test(test_clone_sack),
        cmocka_unit_test(test_routes),
        cmocka_unit_test(test_seed),
        cmocka_unit_test(test_integer_clock_no_drift),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

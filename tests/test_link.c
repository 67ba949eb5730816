/* test_link.c: one link direction (net/link.c): ns-2 Queue/DropTail limit semantics, exact
 * serialisation and delivery times in integer ns, FIFO delivery, statistics.
 *
 * A minimal scenario (nodes a, b; one link; one flow whose FTP starts long after the test
 * window) is built in C; packets from sim_new_packet are offered with link_accept directly and
 * the simulation is run with sim_run. Everything is observed through s.hooks. */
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

static void mk_scenario(int64_t rate, tc_time delay, int limit)
{
    memset(&sc, 0, sizeof sc);
    snprintf(sc.file, sizeof sc.file, "test_link");
    snprintf(sc.name, sizeof sc.name, "test_link");
    sc.duration = 1000 * TC_S;
    sc.seed = 1;
    sc.nnodes = 2;
    snprintf(sc.nodes[0].name, SC_NAME_MAX, "a");
    snprintf(sc.nodes[1].name, SC_NAME_MAX, "b");
    sc.nlinks = 1;
    struct sc_link *l = &sc.links[0];
    l->a = 0;
    l->b = 1;
    l->rate_bps[0] = l->rate_bps[1] = rate;
    l->delay[0] = l->delay[1] = delay;
    l->limit[0] = limit;
    l->limit[1] = 1; /* ns-2 drops every arrival at limit 1: the sink's ACKs never reach the
                      * (idle) sender, which would otherwise react to dupacks */
    l->cost = 1;
    sc.nflows = 1;
    struct sc_flow *f = &sc.flows[0];
    snprintf(f->name, SC_NAME_MAX, "f");
    f->src = 0;
    f->dst = 1;
    f->start = 900 * TC_S; /* the agent stays idle during the tests */
    f->stop = -1;
    tcp_params_ns2_defaults(&f->tcp);
    f->sink_packetSize_ = 40;
}

#define MAXREC 4096
struct rec {
    char what;
    int d;
    int32_t seqno;
    int8_t type;
    tc_time t;
};
static struct rec qrec[MAXREC];
static int nq;
static int32_t dropped[MAXREC];
static int ndrop;

static int32_t acks[MAXREC];
static int nacks;

static void on_queue(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    (void)ctx;
    if (d != 0) { /* the ACKs the sink sends back travel on direction 1 */
        if (what == '+' && p->type == PKT_ACK && nacks < MAXREC) acks[nacks++] = p->seqno;
        return;
    }
    assert_true(nq < MAXREC);
    qrec[nq++] = (struct rec){what, d, p->seqno, p->type, s->now};
}

static void on_drop(void *ctx, const struct sim *s, int d, const struct packet *p)
{
    (void)ctx;
    (void)s;
    if (d == 0) dropped[ndrop++] = p->seqno;
}

static struct sim S;

static void start(int64_t rate, tc_time delay, int limit)
{
    mk_scenario(rate, delay, limit);
    assert_int_equal(sim_init(&S, &sc), 0);
    S.hooks.queue = on_queue;
    S.hooks.drop = on_drop;
    nq = ndrop = nacks = 0;
}

static int offer(int32_t seq, int size)
{
    int32_t i = sim_new_packet(&S);
    assert_true(i >= 0);
    struct packet *p = &S.pool.pk[i];
    p->type = PKT_DATA;
    p->flow = 0;
    p->src = 0;
    p->dst = 1;
    p->size = size;
    p->seqno = seq;
    p->ts = S.now;
    return link_accept(&S, 0, i);
}

/* the recorded events of one kind, in order */
static int events(char what, struct rec *out, int max)
{
    int n = 0;
    for (int i = 0; i < nq; i++)
        if (qrec[i].what == what) {
            assert_true(n < max);
            out[n++] = qrec[i];
        }
    return n;
}

/* cmocka teardown: a test that failed half way must not leak its simulation */
static int teardown_sim(void **state)
{
    (void)state;
    if (S.sc) sim_free(&S);
    return 0;
}

static void finish(void)
{
    sim_run(&S, S.now + 100 * TC_S);
    assert_int_equal(S.pool.used, 0); /* every packet became an ACK, dropped and freed */
    assert_int_equal(tcp_of(&S, 0)->nackpack, 0);
    assert_int_equal(tcp_of(&S, 0)->ndatapack, 0);
    sim_free(&S);
}

static void test_txtime(void **state)
{
    (void)state;
    assert_int_equal(tc_txtime(552, 1000000), 4416000);
    assert_int_equal(tc_txtime(40, 10000000), 32000);
    assert_int_equal(tc_txtime(1040, 1000000), 8320000);
    assert_int_equal(tc_txtime(552, 10000000), 441600);
    assert_int_equal(tc_txtime(1500, 1000000000), 12000);
    assert_int_equal(tc_txtime(1, 3), 2666666667); /* 8e9/3, rounded to nearest */
    int64_t r;
    assert_int_equal(tc_parse_rate("1Mb", &r), 0);
    assert_int_equal(r, 1000000);
    assert_int_equal(tc_parse_rate("10Mb", &r), 0);
    assert_int_equal(r, 10000000);
    assert_int_equal(tc_parse_rate("64kb", &r), 0);
    assert_int_equal(r, 64000);
    assert_int_not_equal(tc_parse_rate("1Mbx", &r), 0);
    assert_int_equal(tc_parse_rate("1.5Gb", &r), 0);
    assert_int_equal(r, 1500000000);
    assert_int_equal(tc_parse_rate("1Mbps", &r), 0);
    assert_int_equal(r, 1000000);
    assert_int_equal(tc_parse_rate("2e6", &r), 0);
    assert_int_equal(r, 2000000);
    assert_int_not_equal(tc_parse_rate("0", &r), 0);
    assert_int_not_equal(tc_parse_rate("-1Mb", &r), 0);

    tc_time t;
    assert_int_equal(tc_parse_time("200ms", &t), 0);
    assert_int_equal(t, 200 * TC_MS);
    assert_int_equal(tc_parse_time("0.2", &t), 0);
    assert_int_equal(t, 200 * TC_MS);
    assert_int_equal(tc_parse_time("50us", &t), 0);
    assert_int_equal(t, 50 * TC_US);
    assert_int_not_equal(tc_parse_time("5 parsecs", &t), 0);
    assert_int_equal(tc_parse_time("1e-3", &t), 0);
    assert_int_equal(t, TC_MS);
    assert_int_equal(tc_parse_time("5ns", &t), 0);
    assert_int_equal(t, 5);
    assert_int_equal(tc_parse_time("1.5s", &t), 0);
    assert_int_equal(t, 1500 * TC_MS);
    assert_int_not_equal(tc_parse_time("-1", &t), 0);
    assert_int_not_equal(tc_parse_time("nan", &t), 0);
    assert_int_not_equal(tc_parse_time("inf", &t), 0);
}

/* ns-2's bw_parse reads an upper-case B as bytes (measured with ns: simplex-link ... 1MB has
 * bandwidth_ 8000000, 1KB 8000): either the same, or refused -- never 1 Mb/s */
static void test_rate_bytes_suffix(void **state)
{
    (void)state;
    int64_t r = 0;
    if (tc_parse_rate("1MB", &r) == 0 && r != 8000000)
        fail_msg("\"1MB\" parsed as %lld b/s; ns-2 reads it as 8000000 (bytes)", (long long)r);
    r = 0;
    if (tc_parse_rate("1KB", &r) == 0 && r != 8000)
        fail_msg("\"1KB\" parsed as %lld b/s; ns-2 reads it as 8000 (bytes)", (long long)r);
}

/* limit 5, a burst of 12 at an idle link: 1 on the wire + 4 waiting accepted, 7 dropped. */
static void test_droptail_burst(void **state)
{
    (void)state;
    const tc_time tx = 4416000, delay = 10 * TC_MS;
    start(1000000, delay, 5);
    int acc = 0;
    for (int i = 0; i < 12; i++) {
        int ok = offer(i, 552);
        assert_int_equal(ok, i < 5);
        acc += ok;
    }
    assert_int_equal(acc, 5);
    assert_int_equal(ndrop, 7);
    for (int i = 0; i < 7; i++)
        assert_int_equal(dropped[i], 5 + i);
    const struct linkdir *l = &S.dirs[0];
    assert_int_equal(l->arrivals, 12);
    assert_int_equal(l->drops, 7);
    assert_int_equal(l->data_drops, 7);
    assert_int_equal(S.flow_drops[0], 7);
    assert_int_equal(link_waiting(l), 4);
    assert_int_equal(l->max_waiting, 4);
    struct rec r[64];
    assert_int_equal(events('d', r, 64), 7);
    assert_int_equal(events('+', r, 64), 12);
    sim_run(&S, 1 * TC_S);
    int n = events('r', r, 64);
    assert_int_equal(n, 5);
    for (int k = 0; k < 5; k++) {
        assert_int_equal(r[k].seqno, k);
        assert_int_equal(r[k].t, (k + 1) * tx + delay);
    }
    n = events('-', r, 64);
    assert_int_equal(n, 5);
    for (int k = 0; k < 5; k++) {
        assert_int_equal(r[k].seqno, k);
        assert_int_equal(r[k].t, k * tx); /* serialisation starts back to back */
    }
    assert_int_equal(S.dirs[0].departures, 5);
    finish();
}

/* The packet on the wire does not count; as the line drains, room opens one by one. */
static void test_droptail_draining(void **state)
{
    (void)state;
    const tc_time tx = 4416000;
    start(1000000, 10 * TC_MS, 5);
    for (int i = 0; i < 5; i++)
        assert_int_equal(offer(i, 552), 1);
    assert_int_equal(offer(5, 552), 0);
    /* just after packet 0 left the wire: 1 on the wire, 3 waiting */
    sim_run(&S, tx + 1);
    assert_int_equal(S.now, tx + 1);
    assert_int_equal(offer(6, 552), 1);
    assert_int_equal(offer(7, 552), 0);
    /* just after 3*tx: packets 0..3 have started; 4 and 6 wait */
    sim_run(&S, 3 * tx + 1);
    assert_int_equal(offer(8, 552), 1);
    assert_int_equal(offer(9, 552), 1);
    assert_int_equal(offer(10, 552), 0);
    assert_int_equal(ndrop, 3);
    assert_int_equal(dropped[0], 5);
    assert_int_equal(dropped[1], 7);
    assert_int_equal(dropped[2], 10);
    assert_int_equal(S.dirs[0].max_waiting, 4);
    sim_run(&S, 2 * TC_S);
    struct rec r[64];
    int n = events('r', r, 64);
    int32_t want[] = {0, 1, 2, 3, 4, 6, 8, 9};
    assert_int_equal(n, 8);
    for (int k = 0; k < n; k++) {
        assert_int_equal(r[k].seqno, want[k]);
        assert_int_equal(r[k].t, (k + 1) * tx + 10 * TC_MS);
    }
    finish();
}

/* limit 2: one on the wire, one waiting. limit 1: ns-2 drops everything (0 + 1 >= 1). */
static void test_droptail_small_limits(void **state)
{
    (void)state;
    start(1000000, TC_MS, 2);
    assert_int_equal(offer(0, 552), 1);
    assert_int_equal(offer(1, 552), 1);
    assert_int_equal(offer(2, 552), 0);
    finish();
    start(1000000, TC_MS, 1);
    assert_int_equal(offer(0, 552), 0);
    assert_int_equal(offer(1, 552), 0);
    assert_int_equal(ndrop, 2);
    finish();
}

/* delivery = start + tx + delay, exactly, for idle and busy lines and mixed sizes */
static void test_delivery_times(void **state)
{
    (void)state;
    const tc_time delay = TC_MS;
    start(10000000, delay, 50);
    assert_int_equal(offer(0, 40), 1); /* idle: starts now (0) */
    sim_run(&S, 5 * TC_MS);
    assert_int_equal(offer(1, 40), 1); /* idle again at 5 ms */
    sim_run(&S, 20 * TC_MS);
    tc_time t0 = S.now;
    assert_int_equal(offer(2, 552), 1);  /* 441600 ns at 10 Mb/s */
    assert_int_equal(offer(3, 40), 1);   /* 32000 */
    assert_int_equal(offer(4, 1040), 1); /* 832000 */
    assert_int_equal(offer(5, 552), 1);  /* the size cache must not keep 1040's time */
    sim_run(&S, TC_S);
    struct rec r[16];
    int n = events('r', r, 16);
    assert_int_equal(n, 6);
    tc_time want[6];
    want[0] = 32000 + delay;
    want[1] = 5 * TC_MS + 32000 + delay;
    tc_time end = t0 + 441600;
    want[2] = end + delay;
    end += 32000;
    want[3] = end + delay;
    end += 832000;
    want[4] = end + delay;
    end += 441600;
    want[5] = end + delay;
    for (int k = 0; k < 6; k++) {
        assert_int_equal(r[k].seqno, k);
        if (r[k].t != want[k])
            fail_msg("packet %d delivered at %lld ns, expected %lld", k, (long long)r[k].t,
                     (long long)want[k]);
    }
    finish();
}

/* FIFO through ring growth and wrap-around: 50 packets, drained, then a burst of 300. */
static void test_fifo_growth(void **state)
{
    (void)state;
    const tc_time tx = 441600, delay = 3 * TC_MS; /* 552 B at 10 Mb/s */
    start(10000000, delay, 1000);
    for (int i = 0; i < 50; i++)
        assert_int_equal(offer(i, 552), 1);
    sim_run(&S, TC_S);
    tc_time t0 = S.now;
    for (int i = 50; i < 350; i++)
        assert_int_equal(offer(i, 552), 1);
    assert_int_equal(link_waiting(&S.dirs[0]), 299);
    assert_int_equal(S.dirs[0].max_waiting, 299);
    sim_run(&S, 2 * TC_S);
    static struct rec r[1024];
    int n = events('r', r, 1024);
    assert_int_equal(n, 350);
    for (int k = 0; k < 350; k++) {
        assert_int_equal(r[k].seqno, k);
        tc_time want = k < 50 ? (k + 1) * tx + delay : t0 + (k - 49) * tx + delay;
        assert_int_equal(r[k].t, want);
    }
    assert_int_equal(ndrop, 0);
    finish();
}

/* Direction 1 is b->a with the link's reverse limit; both directions share the rate/delay. */
static void test_directions(void **state)
{
    (void)state;
    start(1000000, 7 * TC_MS, 13);
    assert_int_equal(S.ndirs, 2);
    assert_int_equal(S.dirs[0].from, 0);
    assert_int_equal(S.dirs[0].to, 1);
    assert_int_equal(S.dirs[0].limit, 13);
    assert_int_equal(S.dirs[1].from, 1);
    assert_int_equal(S.dirs[1].to, 0);
    assert_int_equal(S.dirs[1].limit, 1);
    assert_int_equal(S.dirs[1].delay, 7 * TC_MS);
    assert_int_equal(route_next(S.route, 0, 1), 0);
    assert_int_equal(route_next(S.route, 1, 0), 1);
    finish();
}

/* A zero-delay line (delay = 0 is accepted by the scenario parser): packet k is delivered at
 * the very instant packet k+1 begins serialisation. ns-2's LinkDelay::recv schedules k's
 * delivery and then the queue's resume (which dequeues k+1, the "-" trace line) at that
 * instant, so "r k" always precedes "- k+1". Both events must not tie in the heap. Measured
 * with ns (trace-all, 1 Mb/s, delay 0): "r 0.025696 ... 1" then "- 0.025696 ... 2". */
static void test_zero_delay_trace_order(void **state)
{
    (void)state;
    const tc_time tx = 4416000;
    start(1000000, 0, 50);
    for (int i = 0; i < 6; i++)
        assert_int_equal(offer(i, 552), 1);
    sim_run(&S, TC_S);
    /* the events after the arrivals and the first "-" */
    char got[64] = "", want[64] = "";
    for (int i = 0; i < nq; i++)
        if (qrec[i].t > 0) {
            char e[8];
            snprintf(e, sizeof e, "%c%d ", qrec[i].what, qrec[i].seqno);
            strcat(got, e);
            assert_int_equal(qrec[i].t % tx, 0);
        }
    for (int k = 0; k < 6; k++) {
        char e[16];
        snprintf(e, sizeof e, k < 5 ? "r%d -%d " : "r%d ", k, k + 1);
        strcat(want, e);
    }
    if (strcmp(got, want) != 0)
        fail_msg("zero-delay link, trace order\n got: %s\nwant: %s", got, want);
    finish();
}

/* The sink (ns-2 TCPSink + Acker): one cumulative ACK per data packet, carrying the highest
 * in-order seqno; out-of-order packets are remembered, duplicates counted, and the ring that
 * remembers them grows across a large gap. */
static void test_sink_acks(void **state)
{
    (void)state;
    start(10000000, TC_MS, 100000);
    int32_t order[] = {0, 2, 3, 1, 5, 1, 4, 7, 700, 6, 9, 8};
    int32_t want[] = {0, 0, 0, 3, 3, 3, 5, 5, 5, 7, 7, 9};
    int n = (int)(sizeof order / sizeof order[0]);
    for (int i = 0; i < n; i++) {
        assert_int_equal(offer(order[i], 552), 1);
        sim_run(&S, S.now + TC_MS * 10); /* deliver it before the next */
    }
    assert_int_equal(nacks, n);
    for (int i = 0; i < n; i++)
        if (acks[i] != want[i]) fail_msg("ACK %d: %d, want %d", i, acks[i], want[i]);
    const struct sink *k = sink_of(&S, 0);
    assert_int_equal(k->received, (uint64_t)n);
    assert_int_equal(k->dups, 1);
    assert_int_equal(k->next, 10);
    /* fill the gap up to 700 in reverse: nothing moves until 10 arrives */
    for (int32_t q = 699; q >= 10; q--)
        assert_int_equal(offer(q, 552), 1);
    sim_run(&S, S.now + TC_S);
    assert_int_equal(sink_of(&S, 0)->next, 701);
    assert_int_equal(acks[nacks - 1], 700);
    assert_int_equal(acks[nacks - 2], 9);
    assert_int_equal(sink_of(&S, 0)->dups, 1);
    /* an old duplicate after all that */
    assert_int_equal(offer(3, 552), 1);
    sim_run(&S, S.now + TC_S);
    assert_int_equal(acks[nacks - 1], 700);
    assert_int_equal(sink_of(&S, 0)->dups, 2);
    finish();
}

/* Event order of a queued packet's delivery (ns-2: LinkDelay::recv schedules a packet's delivery
 * when the queue hands it to the line, i.e. inside the resume event at its start time, so it
 * ranks after everything scheduled earlier at that instant). Line a-b-c, 1 Mb/s, zero delays:
 * P0 and A are offered to a->b at 0; P0 is delivered to b at T1 = tx and forwarded at once to
 * the idle b->c (scheduled by P0's delivery event at T1), then a->b's resume at T1 starts A.
 * Both deliveries fall at T2 = 2 tx: ns-2 runs P0's (b->c) first, then A's (a->b). Measured
 * with ns (scenarios/test-line3.cfg, 512 B: "r 0.008192 1 2 tcp ... 0" before
 * "r 0.008192 0 1 tcp ... 1"), and in scenarios/test-rnd6.cfg at t = 0.0016. */
static struct rec rall[64];
static int nrall;
static void on_queue_all(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    (void)ctx;
    if (what == 'r' && p->type == PKT_DATA && nrall < 64)
        rall[nrall++] = (struct rec){what, d, p->seqno, p->type, s->now};
}

static void test_queued_delivery_order(void **state)
{
    (void)state;
    mk_scenario(1000000, 0, 50);
    sc.nnodes = 3;
    snprintf(sc.nodes[2].name, SC_NAME_MAX, "c");
    sc.nlinks = 2;
    struct sc_link *l = &sc.links[1];
    l->a = 1;
    l->b = 2;
    l->rate_bps[0] = l->rate_bps[1] = 1000000;
    l->delay[0] = l->delay[1] = 0;
    l->limit[0] = 50;
    l->limit[1] = 1; /* the sink's ACKs are dropped at c */
    l->cost = 1;
    sc.flows[0].dst = 2;
    assert_int_equal(sim_init(&S, &sc), 0);
    S.hooks.queue = on_queue_all;
    nrall = 0;
    for (int i = 0; i < 2; i++) {
        int32_t k = sim_new_packet(&S);
        struct packet *p = &S.pool.pk[k];
        p->type = PKT_DATA;
        p->flow = 0;
        p->src = 0;
        p->dst = 2;
        p->size = 552;
        p->seqno = i;
        p->ts = 0;
        assert_int_equal(link_accept(&S, 0, k), 1);
    }
    sim_run(&S, TC_S);
    const tc_time tx = 4416000;
    char got[128] = "";
    for (int i = 0; i < nrall; i++) {
        char e[32];
        snprintf(e, sizeof e, "%s%d@%lld ", rall[i].d == 0 ? "ab" : "bc", rall[i].seqno,
                 (long long)(rall[i].t / tx));
        strcat(got, e);
    }
    const char *want = "ab0@1 bc0@2 ab1@2 bc1@3 ";
    if (strcmp(got, want) != 0)
        fail_msg("deliveries (link, seqno @ multiple of tx)\n got: %s\nwant: %s", got, want);
    sim_free(&S);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_txtime),
        cmocka_unit_test(test_rate_bytes_suffix),
        cmocka_unit_test_teardown(test_droptail_burst, teardown_sim),
        cmocka_unit_test_teardown(test_droptail_draining, teardown_sim),
        cmocka_unit_test_teardown(test_droptail_small_limits, teardown_sim),
        cmocka_unit_test_teardown(test_delivery_times, teardown_sim),
        cmocka_unit_test_teardown(test_fifo_growth, teardown_sim),
        cmocka_unit_test_teardown(test_directions, teardown_sim),
        cmocka_unit_test_teardown(test_zero_delay_trace_order, teardown_sim),
        cmocka_unit_test_teardown(test_sink_acks, teardown_sim),
        cmocka_unit_test_teardown(test_queued_delivery_order, teardown_sim),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

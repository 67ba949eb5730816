/* delack.c: ns-2.35's Agent/TCPSink/DelAck (tcp/tcp-sink.cc, DelAckSink): the TCPSink's Acker
 * (tcp/sink.c), but an in-order arrival with no delay timer pending is held for interval_ and
 * acknowledged when the timer fires, unless another arrival comes first: that one is then
 * acknowledged at once (one ACK for the two), the timer cancelled and the held packet freed.
 * With RFC2581_immediate_ack_ an arrival that fills a gap (below maxseen) is acknowledged at
 * once, and with SYN_immediate_ack_ seqno 0. The ACK carries the Acker's state when it is sent,
 * as ns-2's TcpSink::ack builds it. */
#include <string.h>

#include "core/sim.h"
#include "core/state.h"
#include "net/scenario.h"
#include "tcp/sink.h"

struct delack {
    struct sink k; /* first: sink_of() reads every receiver as a struct sink */
    int32_t save;  /* the held packet (ns-2 save_), or -1 */
    int ev;        /* the delay timer (ns-2 delay_timer_) */
    double interval;
    tc_time interval_ns;
    int rfc2581, syn;
};

int delack_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                      const void *arg)
{
    (void)boot, (void)arg;
    struct delack *d = a;
    if (sink_init(&d->k, f, fl->dst, fl->src, fl->sink_packetSize_) != 0) return -1;
    d->k.mws = fl->sink_MWS_;
    d->save = -1;
    d->interval = fl->sink.interval_;
    d->interval_ns = tc_from_s(fl->sink.interval_);
    d->rfc2581 = fl->sink.RFC2581_immediate_ack_;
    d->syn = fl->sink.SYN_immediate_ack_;
    d->ev = sched_event(&s->sched, EV_TIMER, agent_of(f, AGENT_RECEIVER));
    return d->ev < 0 ? -1 : 0;
}

/* delay_timer_.resched(interval_): at now + interval_, ns-2's clock plus the double */
static void arm(struct sim *s, struct delack *d)
{
    tc_time t = tc_time_add(s->now, d->interval_ns);
    double clk =
        s->int_clock ? sim_ticks_clk(s, t * s->sched.div + s->now_sub) : s->now_clk + d->interval;
    sched_set_sub(&s->sched, d->ev, t, s->now_sub, clk, s->now, s->sched.seq++);
}

static void d_recv(struct sim *s, void *a, int32_t pkt)
{
    struct delack *d = a;
    int32_t seq = s->pool.pk[pkt].seqno;
    if (sink_update(s, &d->k, &s->pool.pk[pkt]) != 0) {
        pool_put(&s->pool, pkt);
        return;
    }
    int pending = sched_pending(&s->sched, d->ev);
    if (!pending && seq == d->k.next - 1 && !(d->rfc2581 && seq < d->k.maxseen) &&
        !(d->syn && seq == 0)) {
        d->save = pkt; /* delay this ACK */
        arm(s, d);
        return;
    }
    if (pending) sched_cancel(&s->sched, d->ev);
    sink_ack(s, &d->k, pkt);
    if (d->save >= 0) {
        pool_put(&s->pool, d->save);
        d->save = -1;
    }
}

static void d_timer(struct sim *s, void *a, int ev)
{
    (void)ev;
    struct delack *d = a;
    if (d->save < 0) return;
    int32_t pkt = d->save;
    d->save = -1;
    sink_ack(s, &d->k, pkt); /* ACK the last packet seen */
}

static int d_clone(void *dst, const void *src)
{
    memcpy(dst, src, sizeof(struct delack));
    return sink_clone(&((struct delack *)dst)->k, &((const struct delack *)src)->k);
}

static void d_free(void *a)
{
    sink_free(&((struct delack *)a)->k);
}

/* The Acker's window, and the timer with its key (the engine leaves agents' timers to them). */
static void d_walk(const struct sim *s, const void *a, struct state_walk *w)
{
    const struct delack *d = a;
    sink_walk(s, &d->k, w);
    int pending = sched_pending(&s->sched, d->ev);
    state_put_i(w, pending);
    if (pending) {
        const struct event *e = &s->sched.ev[d->ev];
        state_key_tc(w, e->time * w->div + e->sub, e->clk);
        state_put_rel(w, e->stamp);
        state_key_seq(w, e->seq);
    }
}

const struct agent_ops tcp_delack_agent = {
    .name = "Agent/TCPSink/DelAck",
    .size = sizeof(struct delack),
    .recv = d_recv,
    .timer = d_timer,
    .clone = d_clone,
    .free = d_free,
    .walk = d_walk,
    .stats = sink_stats,
};

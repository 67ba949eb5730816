/* tcp_base.c: the machinery every sender variant shares, after ns-2.35's TcpAgent: sending
 * (send_much/output), limited transmit, new-ACK bookkeeping, the retransmission timer with
 * Karn's rule and exponential backoff, the base timeout; and the agent table glue (core/agent.h)
 * and canonical state of a sender. The window arithmetic is t->cc's (reno_cc.c), the ACK
 * processing and timeout of a variant its own (reno.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/sim.h"
#include "core/state.h"
#include "net/node.h"
#include "tcp/tcp.h"

void tcp_init(struct tcp *t, int flow, int node, int peer, const struct tcp_params *p,
              double boot_time, const struct tcp_variant *v)
{
    memset(t, 0, sizeof *t);
    t->flow = flow;
    t->node = node;
    t->peer = peer;
    t->p = *p;
    t->v = v;
    t->cc = v->cc;
    t->wnd_init = p->windowInit_;
    t->rtt_seq = -1;
    t->maxseq = -1;
    t->last_ack = -1;
    t->highest_ack = -1;
    t->first_decrease = 1;
    t->boot_time = boot_time;
    rtt_init(t);
}

int tcp_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                   const void *variant)
{
    struct tcp *t = a;
    tcp_init(t, f, fl->src, fl->dst, &fl->tcp, boot, variant);
    t->produce = fl->produce;
    t->ev_rtx = sched_event(&s->sched, EV_TIMER, agent_of(f, AGENT_SENDER));
    if (t->ev_rtx < 0) return -1;
    t->cc->init(s, t); /* the initial window */
    return 0;
}

void tcp_set_cwnd(struct sim *s, struct tcp *t, double v)
{
    if (t->started) t->cwnd_area += t->cwnd * (double)(s->now - t->cwnd_since); /* packet-ns */
    t->cwnd_since = s->now;
    double old = t->cwnd;
    t->cwnd = v;
    /* ns-2's TracedDouble writes a trace line only when the value changes */
    if (s->hooks.cwnd && v != old) s->hooks.cwnd(s->hooks.ctx, s, t->flow);
}

int tcp_window(const struct tcp *t)
{
    int win = (int)t->cwnd + t->dupwnd; /* Reno: inflated by dupwnd_ in fast recovery */
    if (win > (int)t->p.window_) win = (int)t->p.window_;
    return win;
}

double tcp_windowd(const struct tcp *t)
{
    double win = t->cwnd + t->dupwnd;
    return win > t->p.window_ ? t->p.window_ : win;
}

static void set_rtx_timer(struct sim *s, struct tcp *t)
{
    double rto = rtt_timeout(t);
    if (rto != t->rto_cached) { /* the RTO changes rarely; its ns value is worth keeping */
        t->rto_cached = rto;
        t->rto_ns = tc_from_s(rto);
    }
    t->rtx_armed = 1;
    t->rtx_time = tc_time_add(s->now, t->rto_ns); /* rto_ns <= maxrto_: bounded at parse */
    t->rtx_sub = s->now_sub;                      /* the RTO is whole ns: the fraction is now's */
    t->rtx_clk =
        s->int_clock ? sim_ticks_clk(s, t->rtx_time * s->sched.div + t->rtx_sub) : s->now_clk + rto;
    t->rtx_stamp = s->now;
    t->rtx_seq = s->sched.seq++;
    const struct event *e = &s->sched.ev[t->ev_rtx];
    /* (an entry being dispatched right now is about to be removed: it cannot carry us) */
    if (!sched_armed(&s->sched, t->ev_rtx) || e->time > t->rtx_time ||
        (e->time == t->rtx_time && e->sub > t->rtx_sub))
        sched_set_sub(&s->sched, t->ev_rtx, t->rtx_time, t->rtx_sub, t->rtx_clk, t->rtx_stamp,
                      t->rtx_seq);
}

static void cancel_rtx_timer(struct sim *s, struct tcp *t)
{
    (void)s;
    t->rtx_armed = 0; /* a stale heap entry, if any, fires and is ignored */
}

void tcp_rtx_fired(struct sim *s, struct tcp *t)
{
    if (!t->rtx_armed) return;
    const struct event *e = &s->sched.ev[t->ev_rtx];
    if (e->time != t->rtx_time || e->sub != t->rtx_sub || e->clk != t->rtx_clk ||
        e->stamp != t->rtx_stamp || e->seq != t->rtx_seq) {
        sched_set_sub(&s->sched, t->ev_rtx, t->rtx_time, t->rtx_sub, t->rtx_clk, t->rtx_stamp,
                      t->rtx_seq);
        return;
    }
    t->rtx_armed = 0;
    tcp_timeout(s, t);
}

void tcp_output(struct sim *s, struct tcp *t, int32_t seqno)
{
    int32_t pk = sim_new_packet(s);
    if (pk < 0) return; /* out of memory: sim_new_packet stopped the run */
    struct packet *p = &s->pool.pk[pk];
    p->type = PKT_DATA;
    p->flow = (int16_t)t->flow;
    p->seqno = seqno;
    p->src = (int16_t)t->node;
    p->dst = (int16_t)t->peer;
    p->ts = s->now;
    /* ns-2: with SetCWRonRetransmit_ (default true) even a retransmission carries it */
    if (t->cong_action) {
        p->flags |= PKT_F_CONG_ACTION;
        t->cong_action = 0;
    }
    if (seqno == 0 && t->p.syn_)
        p->size = t->p.tcpip_base_hdr_size_; /* the SYN carries no data */
    else if (seqno == 0)
        p->size = t->p.packetSize_; /* ns-2 output() adds headers only to seqno > 0: matched */
    else
        p->size = t->p.packetSize_ + (t->p.useHeaders_ ? t->p.tcpip_base_hdr_size_ : 0);
    int force_set_rtx_timer = t->highest_ack == t->maxseq; /* nothing outstanding */
    t->ndatapack++;
    node_recv(s, t->node, pk);
    if (seqno > t->maxseq) {
        t->maxseq = seqno;
        if (!t->rtt_active) {
            t->rtt_active = 1;
            if (seqno > t->rtt_seq) {
                t->rtt_seq = seqno;
                t->rtt_ts = s->now_clk;
            }
        }
    } else {
        t->nrexmitpack++;
    }
    if (!t->rtx_armed || force_set_rtx_timer) set_rtx_timer(s, t);
}

void tcp_send_much(struct sim *s, struct tcp *t, int maxburst)
{
    int win = tcp_window(t);
    int npackets = 0;
    while (t->t_seqno <= t->highest_ack + win && t->t_seqno < t->curseq) {
        tcp_output(s, t, t->t_seqno);
        npackets++;
        t->t_seqno++;
        win = tcp_window(t);
        if (maxburst && npackets == maxburst) break;
    }
}

/* Limited transmit: a new packet on each of the first numdupacks_-1 dupacks. */
void tcp_send_one(struct sim *s, struct tcp *t)
{
    if (t->t_seqno <= t->highest_ack + t->p.window_ && t->t_seqno < t->curseq &&
        t->t_seqno <= t->highest_ack + t->cwnd + t->dupacks) {
        tcp_output(s, t, t->t_seqno);
        t->t_seqno++;
    }
}

/* After a timeout or fast retransmit: re-arm the timer (backed off or not), and for a
 * timeout go back to the first unacknowledged packet. Karn: no RTT sample spans it. */
void tcp_reset_rtx_timer(struct sim *s, struct tcp *t, int mild, int backoff)
{
    if (backoff) rtt_backoff(t);
    set_rtx_timer(s, t);
    if (!mild) t->t_seqno = t->highest_ack + 1;
    t->rtt_active = 0;
}

void tcp_newtimer(struct sim *s, struct tcp *t, int32_t ackno)
{
    /* ns-2.35 also re-arms when a timeout pulled t_seqno_ back (ackno < maxseq_) or cwnd_ < 1;
     * ns-2.1b5 (tcp.cc:537-544) re-arms only if t_seqno_ > ackno, else cancels (newtimerMaxseq_ 0)
     */
    if (t->t_seqno > ackno || (t->p.newtimerMaxseq_ && (ackno < t->maxseq || t->cwnd < 1)))
        set_rtx_timer(s, t);
    else
        cancel_rtx_timer(s, t);
}

void tcp_newack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (!t->p.timerfix_)
        tcp_newtimer(s, t, ack->seqno); /* ns-2's old order: the timer before the RTT sample */
    t->dupacks = 0;
    t->last_ack = ack->seqno;
    t->highest_ack = t->last_ack;
    if (t->t_seqno < t->last_ack + 1) t->t_seqno = t->last_ack + 1;
    if (t->rtt_active && ack->seqno >= t->rtt_seq) {
        t->t_backoff = 1;
        t->rtt_active = 0;
        rtt_update(t, s->now_clk, s->now_clk - t->rtt_ts);
    }
    if (t->p.timerfix_) tcp_newtimer(s, t, ack->seqno); /* after the RTT update */
}

void tcp_recv(struct sim *s, struct tcp *t, int32_t pkt)
{
    const struct packet ack = tcp_take_ack(s, t, pkt);
    t->v->ack(s, t, &ack);
}

void tcp_timeout(struct sim *s, struct tcp *t)
{
    t->v->timeout(s, t);
}

/* ns-2's send_much() is virtual: where the base calls it, a variant's own (Sack1) */
static void send_much_v(struct sim *s, struct tcp *t, int maxburst)
{
    if (t->v->send_much)
        t->v->send_much(s, t, maxburst);
    else
        tcp_send_much(s, t, maxburst);
}

void tcp_base_timeout(struct sim *s, struct tcp *t)
{
    if (t->cwnd < 1) tcp_set_cwnd(s, t, 1);
    int idle = t->highest_ack == t->maxseq;
    if (!(idle && !t->p.slow_start_restart_)) {
        t->recover = t->maxseq;
        if (t->highest_ack == -1 && t->p.windowInitOption_ == 2)
            t->p.windowInitOption_ = 1; /* the first packet was lost: no RFC 3390 window */
        else if (t->highest_ack == -1 && t->p.windowInitOption_ == 1 && t->wnd_init > 1 &&
                 t->p.bugfix_ss_)
            t->wnd_init = 1; /* the first packet was lost: no larger initial window */
        if (idle && t->p.restart_bugfix_) {
            t->cc->on_idle_timeout(s, t);
        } else {
            t->nrexmit++;
            t->last_cwnd_action = CWND_ACTION_TIMEOUT;
            t->cc->on_timeout(s, t);
        }
    }
    tcp_reset_rtx_timer(s, t, 0, !(idle && t->p.restart_bugfix_));
    t->last_cwnd_action = CWND_ACTION_TIMEOUT;
    send_much_v(s, t, t->p.maxburst_);
}

void tcp_start(struct sim *s, struct tcp *t)
{
    if (!t->started) {
        t->started = 1;
        t->active_since = s->now;
        t->cwnd_since = s->now;
    }
    if (t->curseq <= TCP_MAXSEQ) t->curseq = TCP_MAXSEQ;
    send_much_v(s, t, t->p.maxburst_);
}

void tcp_produce(struct sim *s, struct tcp *t, int32_t n)
{
    if (!t->started) {
        t->started = 1;
        t->active_since = s->now;
        t->cwnd_since = s->now;
    }
    /* ns-2 Application/FTP produce n is `advance n`: curseq_ = n, or maxseq_ if n is not past
     * what was sent already (same in ns-2.1b5 tcp.cc:414-420 and ns-2.35) */
    t->curseq = n > t->maxseq ? n : t->maxseq;
    send_much_v(s, t, t->p.maxburst_);
}

void tcp_stop(struct sim *s, struct tcp *t)
{
    /* ns-2's Application/FTP stop is `advance 0`: curseq_ = maxseq_, then send_much(). So the
     * highest packet sent is never sent again, even if lost: matched deliberately. */
    t->curseq = t->maxseq;
    send_much_v(s, t, t->p.maxburst_);
}

/* ---- the agent table entries every sender shares (core/agent.h) ---- */

void tcp_agent_timer(struct sim *s, void *a, int ev)
{
    struct tcp *t = a;
    if (ev == t->ev_rtx) tcp_rtx_fired(s, t);
}

void tcp_agent_start(struct sim *s, void *a)
{
    struct tcp *t = a;
    if (t->produce > 0)
        tcp_produce(s, t, t->produce); /* the flow's `produce N` */
    else
        tcp_start(s, t);
}

void tcp_agent_stop(struct sim *s, void *a)
{
    tcp_stop(s, a);
}

int tcp_agent_clone(void *dst, const void *src)
{
    memcpy(dst, src, sizeof(struct tcp)); /* no heap of its own */
    return 0;
}

void tcp_agent_free(void *a)
{
    (void)a;
}

int32_t tcp_agent_seq_base(const void *a)
{
    return ((const struct tcp *)a)->highest_ack;
}

double tcp_agent_cwnd(const void *a)
{
    return ((const struct tcp *)a)->cwnd;
}

int tcp_agent_ssthresh(const void *a)
{
    return ((const struct tcp *)a)->ssthresh;
}

void tcp_agent_set_cwnd(struct sim *s, void *a, double w)
{
    tcp_set_cwnd(s, a, w);
}

void tcp_agent_stats(const struct sim *s, const void *a, struct agent_stats *st)
{
    const struct tcp *t = a;
    st->sent = t->ndatapack;
    st->retransmits = t->nrexmitpack;
    st->acked = (uint64_t)(t->highest_ack + 1);
    st->timeouts = t->nrexmit;
    st->fast_retransmits = t->nfastrx;
    st->active_s = t->started ? tc_to_s(s->now) - tc_to_s(t->active_since) : 0;
    double area =
        (t->cwnd_area + (t->started ? t->cwnd * (double)(s->now - t->cwnd_since) : 0)) / 1e9;
    st->mean_cwnd = st->active_s > 0 ? area / st->active_s : 0;
    st->payload = t->p.packetSize_;
    st->syn = t->p.syn_;
}

/* The canonical state of a sender (core/state.h): sequence numbers relative to highest_ack; its
 * retransmission timer by its true key (the rtx_* fields; the heap entry is never later and,
 * firing early, only re-arms itself with that key, taking no seq: engine/state.c leaves agents'
 * timer entries out). */
void tcp_agent_walk(const struct sim *s, const void *a, struct state_walk *w)
{
    const struct tcp *t = a;
    int32_t base = t->highest_ack;
    tc_time tick = tc_from_s(t->p.tcpTick_);
    state_put_i(w, t->started);
    state_put_i(w, t->curseq >= TCP_MAXSEQ ? INT64_MIN : (int64_t)t->curseq - base);
    state_put_i(w, t->t_seqno - base);
    state_put_i(w, t->last_ack - base);
    state_put_i(w, t->maxseq - base);
    state_put_i(w, t->v->recover_zeroed && t->recover == 0 ? INT64_MIN : t->recover - base);
    state_put_i(w, t->dupacks);
    state_put_i(w, t->dupwnd);
    state_put_d(w, t->cwnd);
    state_put_i(w, t->ssthresh);
    state_put_d(w, t->wnd_init);
    state_put_i(w, t->p.windowInitOption_);
    state_put_i(w, t->first_decrease);
    state_put_i(w, t->last_cwnd_action);
    state_put_i(w, t->rtt_active);
    state_put_i(w, t->rtt_seq - base);
    if (t->rtt_active) /* age of the timed send on the ns-2 clock (ns): only differences of it
                          and the tick phase below are ever read */
        state_put_i(w, llround((s->now_clk - t->rtt_ts) * 1e9));
    state_put_i(w, t->t_srtt);
    state_put_i(w, t->t_rttvar);
    state_put_i(w, t->t_backoff);
    state_put_d(w, t->t_rtxcur);
    state_put_i(w, tick > 0 ? w->now % tick : 0); /* phase of the RTT sampling clock */
    state_put_i(w, t->rtx_armed);
    if (t->rtx_armed) {
        state_key_tc(w, t->rtx_time * w->div + t->rtx_sub, t->rtx_clk);
        state_put_rel(w, t->rtx_stamp);
        state_key_seq(w, t->rtx_seq);
    }
    if (t->v->walk) t->v->walk(t, w); /* the variant's own state */
}

static void agent_recv(struct sim *s, void *a, int32_t pkt)
{
    tcp_recv(s, a, pkt);
}

const struct agent_ops tcp_agent = TCP_AGENT_OPS("Agent/TCP (any variant)", agent_recv);

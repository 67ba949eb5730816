/* reno.c: Reno's loss-recovery machinery, after ns-2.35's TcpAgent and RenoTcpAgent: sending
 * (send_much/output), ACK processing with dupack counting, limited transmit (singledup_), fast
 * retransmit and fast recovery with window inflation (dupwnd_), the "bugFix_" rule against
 * repeated fast retransmits in one window, the retransmission timer with Karn's rule and
 * exponential backoff. The window arithmetic itself is delegated to t->cc (reno_cc.c). */
#include <math.h>
#include <string.h>

#include "core/sim.h"
#include "tcp/tcp.h"

void tcp_init(struct tcp *t, int flow, int node, int peer, const struct tcp_params *p,
              double boot_time)
{
    memset(t, 0, sizeof *t);
    t->flow = flow;
    t->node = node;
    t->peer = peer;
    t->p = *p;
    t->cc = &reno_cc;
    t->wnd_init = p->windowInit_;
    t->rtt_seq = -1;
    t->maxseq = -1;
    t->last_ack = -1;
    t->highest_ack = -1;
    t->first_decrease = 1;
    t->boot_time = boot_time;
    rtt_init(t);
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

static void output(struct sim *s, struct tcp *t, int32_t seqno)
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
    sim_send(s, t->node, pk);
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

static void send_much(struct sim *s, struct tcp *t, int maxburst)
{
    int win = tcp_window(t);
    int npackets = 0;
    while (t->t_seqno <= t->highest_ack + win && t->t_seqno < t->curseq) {
        output(s, t, t->t_seqno);
        npackets++;
        t->t_seqno++;
        win = tcp_window(t);
        if (maxburst && npackets == maxburst) break;
    }
}

/* Limited transmit: a new packet on each of the first numdupacks_-1 dupacks. */
static void send_one(struct sim *s, struct tcp *t)
{
    if (t->t_seqno <= t->highest_ack + t->p.window_ && t->t_seqno < t->curseq &&
        t->t_seqno <= t->highest_ack + t->cwnd + t->dupacks) {
        output(s, t, t->t_seqno);
        t->t_seqno++;
    }
}

/* After a timeout or fast retransmit: re-arm the timer (backed off or not), and for a
 * timeout go back to the first unacknowledged packet. Karn: no RTT sample spans it. */
static void reset_rtx_timer(struct sim *s, struct tcp *t, int mild, int backoff)
{
    if (backoff) rtt_backoff(t);
    set_rtx_timer(s, t);
    if (!mild) t->t_seqno = t->highest_ack + 1;
    t->rtt_active = 0;
}

static void newtimer(struct sim *s, struct tcp *t, int32_t ackno)
{
    if (t->t_seqno > ackno || ackno < t->maxseq || t->cwnd < 1)
        set_rtx_timer(s, t);
    else
        cancel_rtx_timer(s, t);
}

static void newack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (!t->p.timerfix_)
        newtimer(s, t, ack->seqno); /* ns-2's old order: the timer before the RTT sample */
    t->dupacks = 0;
    t->last_ack = ack->seqno;
    t->highest_ack = t->last_ack;
    if (t->t_seqno < t->last_ack + 1) t->t_seqno = t->last_ack + 1;
    if (t->rtt_active && ack->seqno >= t->rtt_seq) {
        t->t_backoff = 1;
        t->rtt_active = 0;
        rtt_update(t, s->now_clk, s->now_clk - t->rtt_ts);
    }
    if (t->p.timerfix_) newtimer(s, t, ack->seqno); /* after the RTT update */
}

static void dupack_action(struct sim *s, struct tcp *t)
{
    int recovered = t->highest_ack > t->recover;
    int allow = t->last_cwnd_action == CWND_ACTION_DUPACK;
    if (!(recovered || !t->p.bugFix_ || allow || (t->p.bugfix_ss_ && t->highest_ack == 0)))
        return; /* bugFix_: no second fast retransmit for losses in the same window */
    t->recover = t->maxseq;
    t->last_cwnd_action = CWND_ACTION_DUPACK;
    t->nfastrx++;
    t->cc->on_dupack_loss(s, t);
    reset_rtx_timer(s, t, 1, 0);
    output(s, t, t->last_ack + 1);
    t->dupwnd = t->p.numdupacks_;
}

void tcp_recv(struct sim *s, struct tcp *t, int32_t pkt)
{
    const struct packet ack = s->pool.pk[pkt];
    pool_put(&s->pool, pkt);
    t->nackpack++;
    if (ack.seqno > t->last_ack) {
        if (t->last_cwnd_action == CWND_ACTION_DUPACK) t->last_cwnd_action = CWND_ACTION_EXITED;
        t->dupwnd = 0;
        newack(s, t, &ack);
        t->cc->on_newack(s, t);
        if (t->last_ack == 0 && t->p.delay_growth_) t->cc->syn_acked(s, t);
    } else if (ack.seqno == t->last_ack) {
        if (++t->dupacks == t->p.numdupacks_) {
            dupack_action(s, t);
            if (!t->p.exitFastRetrans_) t->dupwnd = t->p.numdupacks_;
        } else if (t->dupacks > t->p.numdupacks_ &&
                   (!t->p.exitFastRetrans_ || t->last_cwnd_action == CWND_ACTION_DUPACK)) {
            t->dupwnd++; /* fast recovery: each dupack means a packet left the network */
        } else if (t->dupacks < t->p.numdupacks_ && t->p.singledup_) {
            send_one(s, t);
        }
    }
    int valid_ack = ack.seqno >= t->last_ack;
    if ((valid_ack || t->p.aggressive_maxburst_) &&
        (t->dupacks == 0 || t->dupacks > t->p.numdupacks_ - 1))
        send_much(s, t, t->p.maxburst_);
}

void tcp_timeout(struct sim *s, struct tcp *t)
{
    /* RenoTcpAgent::timeout */
    t->dupwnd = 0;
    t->dupacks = 0;
    if (t->p.bugFix_) t->recover = t->maxseq;
    /* TcpAgent::timeout */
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
    reset_rtx_timer(s, t, 0, !(idle && t->p.restart_bugfix_));
    t->last_cwnd_action = CWND_ACTION_TIMEOUT;
    send_much(s, t, t->p.maxburst_);
}

void tcp_start(struct sim *s, struct tcp *t)
{
    if (!t->started) {
        t->started = 1;
        t->active_since = s->now;
        t->cwnd_since = s->now;
    }
    if (t->curseq <= TCP_MAXSEQ) t->curseq = TCP_MAXSEQ;
    send_much(s, t, t->p.maxburst_);
}

void tcp_stop(struct sim *s, struct tcp *t)
{
    /* ns-2's Application/FTP stop is `advance 0`: curseq_ = maxseq_, then send_much(). So the
     * highest packet sent is never sent again, even if lost: matched deliberately. */
    t->curseq = t->maxseq;
    send_much(s, t, t->p.maxburst_);
}

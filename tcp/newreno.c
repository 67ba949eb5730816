/* newreno.c: ns-2.35's Agent/TCP/Newreno (RFC 2582 without SACK), after NewRenoTcpAgent::recv,
 * ::dupack_action and ::partialnewack: a new ACK below recover_ while in fast recovery is a
 * partial ACK -- the next hole is retransmitted at once, recovery goes on, the window is
 * deflated by the amount acknowledged (partial_window_deflation_) and the timer reset on the
 * first partial ACK only (newreno_changes1_); leaving recovery optionally sets cwnd_ to
 * min(ssthresh_, outstanding) (exit_recovery_fix_); during recovery at most 2 packets leave per
 * ACK. Window rules are Reno's (reno_cc), the timeout RenoTcpAgent's. ns-2's defaults:
 * newreno_changes_ 0 (the only value modelled), newreno_changes1_ 1,
 * partial_window_deflation_ 1, exit_recovery_fix_ 0. This file and one line in tcp/agents.c
 * make the variant. */
#include "core/sim.h"
#include "core/state.h"
#include "tcp/tcp.h"

/* NewRenoTcpAgent::dupack_action (allow_fast_retransmit is 0; ecn_, lessCareful_, bugFix_ack_
 * and bugFix_ts_ are not modelled: ns-2's defaults, all off) */
static void dupack_action(struct sim *s, struct tcp *t)
{
    int recovered = t->highest_ack > t->recover;
    if (!(recovered || !t->p.bugFix_ || (t->p.bugfix_ss_ && t->highest_ack == 0)))
        return; /* bugFix_: no second fast retransmit for losses in the same window */
    t->recover = t->maxseq;
    tcp_reset_rtx_timer(s, t, 1, 0); /* before the window cut, in ns-2's order */
    t->last_cwnd_action = CWND_ACTION_DUPACK;
    t->nfastrx++;
    t->cc->on_dupack_loss(s, t);
    tcp_output(s, t, t->last_ack + 1);
    t->dupwnd = t->p.numdupacks_;
}

/* NewRenoTcpAgent::partialnewack: the ACK advances last_ack_ but recovery goes on */
static void partialnewack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (t->p.partial_window_deflation_) {
        /* ns-2 computes in unsigned int: deflate > 0 here, and dupwnd_ <= deflate in the
         * second branch, so the differences are the same in signed arithmetic */
        int deflate = ack->seqno - t->last_ack;
        if (t->dupwnd > deflate) {
            t->dupwnd -= deflate - 1;
        } else {
            tcp_set_cwnd(s, t, t->cwnd - (double)(deflate - t->dupwnd));
            t->dupwnd = 1; /* > 0 flags "in fast recovery" */
        }
        if (t->cwnd < 1) tcp_set_cwnd(s, t, 1);
    }
    t->last_ack = ack->seqno;
    t->highest_ack = t->last_ack;
    if (t->t_seqno < t->last_ack + 1) t->t_seqno = t->last_ack + 1;
    if (t->rtt_active && ack->seqno >= t->rtt_seq) { /* Karn: no sample across a retransmit */
        t->rtt_active = 0;
        t->t_backoff = 1;
    }
}

static void newreno_ack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (ack->seqno > t->last_ack) {
        if (ack->seqno >= t->recover || t->last_cwnd_action != CWND_ACTION_DUPACK) {
            if (t->dupwnd > 0) { /* leaving fast recovery */
                t->dupwnd = 0;
                if (t->last_cwnd_action == CWND_ACTION_DUPACK)
                    t->last_cwnd_action = CWND_ACTION_EXITED;
                if (t->p.exit_recovery_fix_) {
                    int outstanding = t->maxseq - ack->seqno + 1;
                    tcp_set_cwnd(s, t, t->ssthresh < outstanding ? t->ssthresh : outstanding);
                }
            }
            t->firstpartial = 0;
            tcp_newack(s, t, ack);
            t->cc->on_newack(s, t);
            if (t->last_ack == 0 && t->p.delay_growth_) t->cc->syn_acked(s, t);
        } else { /* a partial ACK */
            if (!t->p.partial_window_deflation_) t->dupwnd = 0;
            if (!t->p.newreno_changes1_ || t->firstpartial == 0) {
                t->firstpartial = 1;
                tcp_newtimer(s, t, ack->seqno);
            }
            partialnewack(s, t, ack);
            tcp_output(s, t, t->last_ack + 1);
        }
    } else if (ack->seqno == t->last_ack) {
        if (++t->dupacks == t->p.numdupacks_) {
            dupack_action(s, t);
            if (!t->p.exitFastRetrans_) t->dupwnd = t->p.numdupacks_;
        } else if (t->dupacks > t->p.numdupacks_ &&
                   (!t->p.exitFastRetrans_ || t->last_cwnd_action == CWND_ACTION_DUPACK)) {
            t->dupwnd++; /* fast recovery */
        } else if (t->dupacks < t->p.numdupacks_ && t->p.singledup_) {
            tcp_send_one(s, t);
        }
    }
    if (ack->seqno >= t->last_ack || t->p.aggressive_maxburst_) {
        if (t->dupacks == 0)
            tcp_send_much(s, t, t->p.maxburst_);
        else if (t->dupacks > t->p.numdupacks_ - 1)
            tcp_send_much(s, t, 2); /* newreno_changes_ 0: at most 2 per ACK in recovery */
    }
}

static void newreno_timeout(struct sim *s, struct tcp *t)
{
    /* RenoTcpAgent::timeout, then TcpAgent::timeout */
    t->dupwnd = 0;
    t->dupacks = 0;
    if (t->p.bugFix_) t->recover = t->maxseq;
    tcp_base_timeout(s, t);
}

static void newreno_walk(const struct tcp *t, struct state_walk *w)
{
    state_put_i(w, t->firstpartial);
}

const struct tcp_variant tcp_newreno = {
    .name = "Agent/TCP/Newreno",
    .cc = &reno_cc,
    .ack = newreno_ack,
    .timeout = newreno_timeout,
    .walk = newreno_walk,
};

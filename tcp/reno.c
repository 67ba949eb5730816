/* reno.c: Reno's loss recovery, after ns-2.35's RenoTcpAgent::recv and ::timeout: dupack
 * counting, limited transmit (singledup_), fast retransmit and fast recovery with window
 * inflation (dupwnd_), the "bugFix_" rule against repeated fast retransmits in one window.
 * Its window rules are reno_cc (reno_cc.c); the rest of the sender is tcp_base.c. This file
 * and one line in tcp/agents.c make the variant. */
#include "core/sim.h"
#include "tcp/tcp.h"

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
    tcp_reset_rtx_timer(s, t, 1, 0);
    tcp_output(s, t, t->last_ack + 1);
    t->dupwnd = t->p.numdupacks_;
}

static void reno_ack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (ack->seqno > t->last_ack) {
        /* ns-2.35 (since 2005) leaves the dupack state here, so bugFix_ forbids another fast
         * retransmit until recover_ is passed; ns-2.1b5 (tcp-reno.cc:75-80) stays in it and
         * allow_fast_retransmit() lets a later triple dupack halve again (exitedState_ 0). */
        if (t->last_cwnd_action == CWND_ACTION_DUPACK && t->p.exitedState_)
            t->last_cwnd_action = CWND_ACTION_EXITED;
        t->dupwnd = 0;
        tcp_newack(s, t, ack);
        t->cc->on_newack(s, t);
        if (t->last_ack == 0 && t->p.delay_growth_) t->cc->syn_acked(s, t);
    } else if (ack->seqno == t->last_ack) {
        if (++t->dupacks == t->p.numdupacks_) {
            dupack_action(s, t);
            if (!t->p.exitFastRetrans_) t->dupwnd = t->p.numdupacks_;
        } else if (t->dupacks > t->p.numdupacks_ &&
                   (!t->p.exitFastRetrans_ || t->last_cwnd_action == CWND_ACTION_DUPACK)) {
            t->dupwnd++; /* fast recovery: each dupack means a packet left the network */
        } else if (t->dupacks < t->p.numdupacks_ && t->p.singledup_) {
            tcp_send_one(s, t);
        }
    }
    int valid_ack = ack->seqno >= t->last_ack;
    if ((valid_ack || t->p.aggressive_maxburst_) &&
        (t->dupacks == 0 || t->dupacks > t->p.numdupacks_ - 1))
        tcp_send_much(s, t, t->p.maxburst_);
}

static void reno_timeout(struct sim *s, struct tcp *t)
{
    /* RenoTcpAgent::timeout, then TcpAgent::timeout */
    t->dupwnd = 0;
    t->dupacks = 0;
    if (t->p.bugFix_) t->recover = t->maxseq;
    tcp_base_timeout(s, t);
}

/* The agent's recv calls reno_ack directly (no second indirection on the per-ACK path), with
 * the whole per-ACK path inlined into it (GCC/Clang `flatten`: 2% fewer instructions per run). */
__attribute__((flatten)) void tcp_reno_recv(struct sim *s, void *a, int32_t pkt)
{
    const struct packet ack = tcp_take_ack(s, a, pkt);
    reno_ack(s, a, &ack);
}

const struct tcp_variant tcp_reno = {
    .name = "Agent/TCP/Reno",
    .cc = &reno_cc,
    .ack = reno_ack,
    .timeout = reno_timeout,
};

const struct agent_ops tcp_reno_agent = TCP_AGENT_OPS("Agent/TCP/Reno", tcp_reno_recv);

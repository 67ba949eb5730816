/* tahoe.c: ns-2.35's Agent/TCP (TcpAgent, "Tahoe"): on the numdupacks_-th duplicate ACK a fast
 * retransmit that falls back to slow start -- ssthresh_ halved, cwnd_ to 1, and sending resumes
 * from the first unacknowledged packet (go-back-N) -- with no fast recovery; the "bugFix_" rule
 * against a second fast retransmit in one window; the base timeout (TcpAgent::timeout). As
 * TcpAgent::recv and ::dupack_action, matched deliberately (ecn_, noFastRetrans_ and Quick-Start
 * are not modelled and refused by the scenario parser). This file and one line in
 * tcp/agents.c make the variant. */
#include "core/sim.h"
#include "tcp/tcp.h"

/* window rules: Reno's, except that a fast retransmit closes the window to one packet */
static void tahoe_on_dupack_loss(struct sim *s, struct tcp *t)
{
    tcp_slowdown(s, t, CLOSE_SSTHRESH_HALF | CLOSE_CWND_ONE);
}

static const struct tcp_cc_ops tahoe_cc = {
    .name = "Tahoe",
    .init = tcp_cc_init,
    .syn_acked = tcp_cc_syn_acked,
    .on_newack = tcp_cc_on_newack,
    .on_dupack_loss = tahoe_on_dupack_loss,
    .on_timeout = tcp_cc_on_timeout,
    .on_idle_timeout = tcp_cc_on_idle_timeout,
};

static void dupack_action(struct sim *s, struct tcp *t)
{
    int recovered = t->highest_ack > t->recover;
    if (!(recovered || !t->p.bugFix_ || (t->p.bugfix_ss_ && t->highest_ack == 0)))
        return; /* bugFix_: no second fast retransmit for losses in the same window */
    t->recover = t->maxseq;
    t->last_cwnd_action = CWND_ACTION_DUPACK;
    t->nfastrx++;
    t->cc->on_dupack_loss(s, t);
    tcp_reset_rtx_timer(s, t, 0, 0); /* not mild: t_seqno_ back to the first unacked packet */
}

static void tahoe_ack(struct sim *s, struct tcp *t, const struct packet *ack)
{
    if (ack->seqno > t->last_ack) {
        tcp_newack(s, t, ack);
        t->cc->on_newack(s, t);
        if (t->last_ack == 0 && t->p.delay_growth_) t->cc->syn_acked(s, t);
    } else if (ack->seqno == t->last_ack) {
        if (++t->dupacks == t->p.numdupacks_)
            dupack_action(s, t);
        else if (t->dupacks < t->p.numdupacks_ && t->p.singledup_)
            tcp_send_one(s, t);
    }
    if (ack->seqno >= t->last_ack || t->p.aggressive_maxburst_) tcp_send_much(s, t, t->p.maxburst_);
}

const struct tcp_variant tcp_tahoe = {
    .name = "Agent/TCP",
    .cc = &tahoe_cc,
    .ack = tahoe_ack,
    .timeout = tcp_base_timeout,
};

/* sack1.c: ns-2.35's Agent/TCP/Sack1 (Sack1TcpAgent, tcp/tcp-sack1.cc), matched
 * deliberately: a duplicate ACK counts only if its SACK blocks changed the scoreboard
 * (tcp/scoreboard.c); on the numdupacks_-th the window is halved (Reno's slowdown) and
 * fast recovery begins with pipe_ = maxseq_ - highest_ack_ - numdupacks_ packets in flight.
 * In recovery every ACK takes one from pipe_, every packet sent adds one, and a packet may
 * leave while pipe_ < cwnd_: the scoreboard's next hole first, else new data. A partial ACK
 * moves highest_ack_ (not last_ack_) and re-arms the timer; an ACK at or past recover_ ends
 * recovery (newack without opening the window). A timeout clears the scoreboard. With
 * partial_ack_ (default false) a partial ACK sends two holes at once and re-arms the timer on
 * the first partial ACK only.
 *
 * With a plain Agent/TCPSink (no SACK blocks) no duplicate ACK ever changes the scoreboard:
 * ns-2's Sack1 then never fast-retransmits and recovers by timeouts only. So does this.
 *
 * Not modelled (ns-2's defaults, refused or unsettable by the scenario parser): ecn_,
 * Quick-Start, F-RTO, overhead_, oldCode_, LimTransmitFix_, DSACK; numdupacksFrac_ is -1 in
 * ns-2.35, so numdupacks(cwnd_) is numdupacks_. This file and one line in tcp/agents.c make
 * the variant; its agent table is its own (the scoreboard is state on the heap). */
#include <stdlib.h>
#include <string.h>

#include "core/sim.h"
#include "core/state.h"
#include "tcp/scoreboard.h"
#include "tcp/tcp.h"

struct sack1 {
    struct tcp t; /* first: tcp_of() reads every sender as a struct tcp */
    struct scoreboard sb;
    int fastrecov;    /* fastrecov_: in fast recovery */
    int timedout;     /* timeout_: sent from a timeout, no dupack counting until a new ACK */
    int pipe;         /* pipe_: packets believed in flight during recovery */
    int32_t next_pkt; /* next_pkt_: partial_ack_'s next retransmission */
};

static struct sack1 *of(struct tcp *t)
{
    return (struct sack1 *)t;
}

/* Sack1TcpAgent::send_much (force 0, overhead_ 0: no delayed-send timer) */
static void sack1_send_much(struct sim *s, struct tcp *t, int maxburst)
{
    struct sack1 *k = of(t);
    int win = tcp_window(t), npackets = 0, found = 1;
    int wnd = (int)t->p.window_;
    while (((!k->fastrecov && t->t_seqno <= t->last_ack + win) ||
            (k->fastrecov && k->pipe < (int)t->cwnd)) &&
           t->last_ack + 1 < t->curseq && found) {
        found = 0;
        int32_t x = sb_next_retran(&k->sb);
        if (x == -1) {
            if ((!k->fastrecov && t->t_seqno <= t->highest_ack + win) ||
                (k->fastrecov && t->t_seqno <= t->highest_ack + wnd)) {
                if (t->t_seqno < t->curseq) {
                    found = 1;
                    x = t->t_seqno++;
                }
            }
        } else if (t->recover > 0 && x <= t->highest_ack + wnd) {
            found = 1;
            sb_mark_retran(&k->sb, x);
            win = tcp_window(t);
        }
        if (found) {
            tcp_output(s, t, x);
            if (t->t_seqno <= x) t->t_seqno = x + 1;
            npackets++;
            k->pipe++;
        }
        if (maxburst && npackets == maxburst) break;
    }
}

/* Sack1TcpAgent::dupack_action (ecn_ and Quick-Start off, oldCode_ and LimTransmitFix_ 0) */
static void dupack_action(struct sim *s, struct sack1 *k)
{
    struct tcp *t = &k->t;
    int recovered = t->highest_ack > t->recover;
    if (!(recovered || !t->p.bugFix_ || (t->p.bugfix_ss_ && t->highest_ack == 0)))
        return; /* bugFix_: no second fast retransmit for losses in the same window */
    t->recover = t->maxseq;
    k->pipe = t->maxseq - t->highest_ack - t->p.numdupacks_;
    tcp_reset_rtx_timer(s, t, 1, 0);
    k->fastrecov = 1;
    sb_mark_retran(&k->sb, t->highest_ack + 1);
    t->last_cwnd_action = CWND_ACTION_DUPACK;
    t->nfastrx++;
    t->cc->on_dupack_loss(s, t);
    tcp_output(s, t, t->last_ack + 1);
}

/* Sack1TcpAgent::partial_ack_action: two packets per partial ACK (partial_ack_ true) */
static void partial_ack_action(struct sim *s, struct sack1 *k)
{
    struct tcp *t = &k->t;
    if (k->next_pkt < t->highest_ack + 1) k->next_pkt = t->highest_ack + 1;
    for (int i = 0; i < 2; i++) {
        int32_t next = sb_next_unacked(&k->sb, k->next_pkt);
        if (next > k->next_pkt) k->next_pkt = next;
        if (t->t_seqno < k->next_pkt) t->t_seqno = k->next_pkt;
        tcp_output(s, t, k->next_pkt);
        sb_mark_retran(&k->sb, k->next_pkt);
        k->next_pkt++;
    }
}

static void update(struct sim *s, struct sack1 *k, const struct pkt_sack *blk, int nsack)
{
    if (sb_update(&k->sb, k->t.highest_ack, blk, nsack) != 0) s->stopped = -1; /* OOM */
}

/* Sack1TcpAgent::recv */
static void sack1_ack(struct sim *s, struct sack1 *k, const struct packet *ack,
                      const struct pkt_sack *blk)
{
    struct tcp *t = &k->t;
    int32_t seqno = ack->seqno;
    int valid_ack = seqno >= t->last_ack;
    if (!k->fastrecov) {
        if (seqno > t->last_ack) {
            t->firstpartial = 0;
            tcp_newack(s, t, ack);
            t->cc->on_newack(s, t);
            k->timedout = 0;
            sb_clear(&k->sb);
            if (t->last_ack == 0 && t->p.delay_growth_) t->cc->syn_acked(s, t);
        } else if (seqno == t->last_ack && !k->timedout) {
            update(s, k, blk, ack->nsack);
            if (k->sb.changed) { /* the SACK blocks report new data: a real dupack */
                if (++t->dupacks == t->p.numdupacks_)
                    dupack_action(s, k);
                else if (t->dupacks < t->p.numdupacks_ && t->p.singledup_)
                    tcp_send_one(s, t);
            }
        }
        if ((valid_ack || t->p.aggressive_maxburst_) && t->dupacks == 0)
            sack1_send_much(s, t, t->p.maxburst_);
        return;
    }
    k->pipe--;                 /* in fast recovery: a packet left the network */
    if (seqno >= t->recover) { /* recovery is over */
        t->recover = 0;
        k->fastrecov = 0;
        tcp_newack(s, t, ack); /* ns-2: newack() only, the window does not open */
        k->timedout = 0;
        sb_clear(&k->sb);
    } else if (seqno > t->highest_ack) { /* a partial ACK: highest_ack_ moves, last_ack_ not */
        t->highest_ack = seqno;
        update(s, k, blk, ack->nsack);
        if (t->p.partial_ack_) {
            partial_ack_action(s, k);
            k->pipe++;
            if (t->firstpartial == 0) {
                tcp_newtimer(s, t, seqno);
                t->t_backoff = 1;
                t->firstpartial = 1;
            }
        } else {
            k->pipe--; /* never worse than slow start */
            tcp_newtimer(s, t, seqno);
            t->t_backoff = 1;
        }
    } else if (!k->timedout) {
        update(s, k, blk, ack->nsack);
        if (k->sb.changed && t->dupacks > 0) t->dupacks++;
    }
    if (valid_ack || t->p.aggressive_maxburst_) sack1_send_much(s, t, t->p.maxburst_);
}

/* Sack1TcpAgent::timeout, then TcpAgent::timeout (whose send_much is ours: t->v->send_much) */
static void sack1_timeout(struct sim *s, struct tcp *t)
{
    struct sack1 *k = of(t);
    t->dupacks = 0;
    k->fastrecov = 0;
    k->timedout = 1;
    if (t->highest_ack > t->last_ack) t->last_ack = t->highest_ack;
    t->recover = t->maxseq;
    sb_clear(&k->sb);
    tcp_base_timeout(s, t);
}

static void sack1_recv(struct sim *s, void *a, int32_t pkt)
{
    struct sack1 *k = a;
    struct pkt_sack blk;
    if (s->pool.pk[pkt].nsack) blk = s->pool.sack[pkt]; /* before the slot is reused */
    const struct packet ack = tcp_take_ack(s, &k->t, pkt);
    sack1_ack(s, k, &ack, &blk);
}

static void sack1_walk(const struct tcp *t, struct state_walk *w)
{
    const struct sack1 *k = (const struct sack1 *)t;
    int32_t base = t->highest_ack;
    state_put_i(w, t->firstpartial);
    state_put_i(w, k->fastrecov);
    state_put_i(w, k->timedout);
    state_put_i(w, k->fastrecov ? k->pipe : 0); /* read in recovery only; set on entering it */
    /* next_pkt_ is raised to highest_ack_ + 1 before use: any value at or below base is one */
    state_put_i(w, k->next_pkt <= base ? 0 : (int64_t)k->next_pkt - base);
    sb_walk(&k->sb, base, w);
}

int tcp_sack1_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                   const void *variant)
{
    struct sack1 *k = a;
    if (tcp_agent_init(s, &k->t, f, fl, boot, variant) != 0) return -1;
    k->pipe = -1; /* ns-2's constructor: pipe_(-1), next_pkt_(0) */
    return sb_init(&k->sb);
}

static int sack1_clone(void *dst, const void *src)
{
    memcpy(dst, src, sizeof(struct sack1));
    return sb_clone(&((struct sack1 *)dst)->sb, &((const struct sack1 *)src)->sb);
}

static void sack1_free(void *a)
{
    sb_free(&((struct sack1 *)a)->sb);
}

const struct tcp_variant tcp_sack1 = {
    .name = "Agent/TCP/Sack1",
    .cc = &reno_cc,
    .ack = NULL, /* its agent table's recv (sack1_recv) reads the ACK's SACK blocks */
    .timeout = sack1_timeout,
    .walk = sack1_walk,
    .send_much = sack1_send_much,
    .recover_zeroed = 1,
};

const struct agent_ops tcp_sack1_agent = {
    .name = "Agent/TCP/Sack1",
    .size = sizeof(struct sack1),
    .recv = sack1_recv,
    .timer = tcp_agent_timer,
    .start = tcp_agent_start,
    .stop = tcp_agent_stop,
    .clone = sack1_clone,
    .free = sack1_free,
    .walk = tcp_agent_walk,
    .seq_base = tcp_agent_seq_base,
    .cwnd = tcp_agent_cwnd,
    .ssthresh = tcp_agent_ssthresh,
    .set_cwnd = tcp_agent_set_cwnd,
    .stats = tcp_agent_stats,
};

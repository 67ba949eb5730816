/* tcp.h: ns-2.35's one-way TCP senders (packet-counted sequence numbers), in three pieces the
 * way Linux separates struct tcp_congestion_ops from loss recovery and ns-3 has TcpCongestionOps
 * and TcpRecoveryOps:
 *
 *   window rules    struct tcp_cc_ops: how cwnd_/ssthresh_ move on a new ACK, a fast
 *                   retransmit, a timeout (Reno's: tcp/reno_cc.c)
 *   loss recovery   the variant's ACK processing and timeout (ns-2's recv()/timeout()
 *                   overrides): dupack counting, fast retransmit/recovery (Reno's: tcp/reno.c)
 *   the base        ns-2's TcpAgent machinery every variant shares: sending (send_much/output),
 *                   new-ACK bookkeeping, the retransmission timer and RTT estimator
 * (tcp/tcp_base.c, tcp/rtt.c), and the agent table glue (core/agent.h)
 *
 * A new sender variant is one file (its recovery and its struct tcp_variant) and one line in
 * tcp/agents.c naming tcp_agent (the agent table every variant shares) and the variant. Variable
 * names follow ns-2 (t_seqno_ -> t_seqno,
 * ...) so the code can be read side by side with it. */
#ifndef TC_TCP_H
#define TC_TCP_H

#include <stdint.h>

#include "core/sim.h"
#include "core/time.h"
#include "net/scenario.h"

struct tcp;
struct state_walk;

/* Congestion-window rules: what a variant does to cwnd_/ssthresh_, and nothing else. */
struct tcp_cc_ops {
    const char *name;
    void (*init)(struct sim *s, struct tcp *t);            /* initial cwnd_ and ssthresh_ */
    void (*syn_acked)(struct sim *s, struct tcp *t);       /* delay_growth_: open to windowInit_ */
    void (*on_newack)(struct sim *s, struct tcp *t);       /* ns-2 opencwnd() */
    void (*on_dupack_loss)(struct sim *s, struct tcp *t);  /* fast retransmit: halve */
    void (*on_timeout)(struct sim *s, struct tcp *t);      /* RTO: ssthresh_ = w/2, cwnd_ = 1 */
    void (*on_idle_timeout)(struct sim *s, struct tcp *t); /* RTO with nothing outstanding */
};
extern const struct tcp_cc_ops reno_cc;
/* reno_cc.c: ns-2 TcpAgent::slowdown and the rules every variant shares, for other tables */
enum {
    CLOSE_SSTHRESH_HALF = 1,
    CLOSE_CWND_HALF = 2,
    CLOSE_CWND_RESTART = 4,
    CLOSE_CWND_ONE = 8,
    NO_OUTSTANDING_DATA = 16,
};
void tcp_slowdown(struct sim *s, struct tcp *t, int how);
void tcp_cc_init(struct sim *s, struct tcp *t);
void tcp_cc_syn_acked(struct sim *s, struct tcp *t);
void tcp_cc_on_newack(struct sim *s, struct tcp *t);
void tcp_cc_on_timeout(struct sim *s, struct tcp *t);
void tcp_cc_on_idle_timeout(struct sim *s, struct tcp *t);

/* A sender variant: its window rules and its loss recovery. */
struct tcp_variant {
    const char *name; /* ns-2 class, e.g. "Agent/TCP/Reno" */
    const struct tcp_cc_ops *cc;
    /* ns-2 recv() (tcp_recv calls it; NULL if the variant's agent table has its own recv) */
    void (*ack)(struct sim *s, struct tcp *t, const struct packet *ack);
    void (*timeout)(struct sim *s, struct tcp *t); /* ns-2 timeout() */
    /* its canonical state beyond the base's (core/state.h), or NULL */
    void (*walk)(const struct tcp *t, struct state_walk *w);
    /* ns-2's virtual send_much(), where the base calls it (start, stop, timeout); NULL: the
     * base's tcp_send_much */
    void (*send_much)(struct sim *s, struct tcp *t, int maxburst);
    /* 1: leaving recovery sets recover_ = 0, a value the variant tests for (Sack1's
     * "recover_ > 0"): in the canonical state recover_ 0 is then a token of its own, not a
     * seqno relative to the highest ACK (which would grow with it) */
    int recover_zeroed;
};

enum {
    CWND_ACTION_NONE = 0,
    CWND_ACTION_DUPACK = 1,
    CWND_ACTION_TIMEOUT = 2,
    CWND_ACTION_ECN = 3,
    CWND_ACTION_EXITED = 4
};

#define TCP_MAXSEQ 1073741824 /* ns-2's "infinite" FTP backlog */

struct tcp {
    int flow, node, peer;
    struct tcp_params p;
    const struct tcp_variant *v;
    const struct tcp_cc_ops *cc; /* v->cc */
    /* sequence state */
    int32_t t_seqno, curseq, highest_ack, last_ack, maxseq, recover;
    int dupacks, dupwnd;
    /* window state */
    double cwnd;  /* cwnd_ */
    int ssthresh; /* ssthresh_ (an int in ns-2) */
    double wnd_init;
    int first_decrease, last_cwnd_action;
    int cong_action; /* mark the next new packet (ns-2 cong_action_, a trace flag only) */
    /* RTT estimator (ticks, fixed point as ns-2) and retransmission timer */
    int rtt_active;
    int32_t rtt_seq;
    double rtt_ts; /* ns-2 clock at the timed send */
    int t_rtt, t_srtt, t_rttvar, t_backoff;
    double t_rtxcur;
    double boot_time;
    int ev_rtx; /* its retransmission timer's event (EV_TIMER) */
    /* The retransmission timer is re-armed on nearly every ACK. Its heap entry is moved only
     * when the expiry gets earlier; otherwise the true key is kept here and the entry, when it
     * fires early, re-arms itself with it: same event order, one heap move per RTO instead of
     * per ACK. */
    int rtx_armed;
    tc_time rtx_time, rtx_stamp;
    int32_t rtx_sub;
    double rtx_clk;
    double rto_cached;
    tc_time rto_ns;
    uint64_t rtx_seq;
    int started;
    int32_t produce;  /* FTP `produce N` at start (the flow's produce), 0: infinite `start` */
    int firstpartial; /* NewReno: a partial ACK was seen in this recovery (firstpartial_) */
    /* statistics */
    uint64_t ndatapack, nrexmitpack, nackpack, nrexmit, nfastrx;
    double cwnd_area; /* integral of cwnd_ dt (packet-ns), for the time-average */
    tc_time cwnd_since, active_since;
};

/* tcp_base.c: the base machinery (ns-2 TcpAgent) for the variants */
void tcp_init(struct tcp *t, int flow, int node, int peer, const struct tcp_params *p,
              double boot_time, const struct tcp_variant *v);
/* A sender agent: init for flow f (agent agent_of(f, AGENT_SENDER)) of variant v. */
int tcp_agent_init(struct sim *s, void *t, int f, const struct sc_flow *fl, double boot,
                   const void *variant);
void tcp_start(struct sim *s, struct tcp *t);              /* FTP start: infinite backlog */
void tcp_stop(struct sim *s, struct tcp *t);               /* FTP stop: no new data */
void tcp_produce(struct sim *s, struct tcp *t, int32_t n); /* FTP produce n: n packets */
void tcp_recv(struct sim *s, struct tcp *t, int32_t pkt);  /* an ACK arrived */
void tcp_rtx_fired(struct sim *s, struct tcp *t);          /* the timer's heap entry fired */
void tcp_timeout(struct sim *s, struct tcp *t);            /* the variant's timeout */
void tcp_set_cwnd(struct sim *s, struct tcp *t, double v); /* every cwnd_ assignment */
int tcp_window(const struct tcp *t); /* window(): int(cwnd_) + dupwnd_, <= wnd_ */
double tcp_windowd(const struct tcp *t);
/* pieces of TcpAgent a variant's recovery calls */
void tcp_output(struct sim *s, struct tcp *t, int32_t seqno);
void tcp_send_much(struct sim *s, struct tcp *t, int maxburst);
void tcp_send_one(struct sim *s, struct tcp *t); /* limited transmit */
void tcp_newack(struct sim *s, struct tcp *t, const struct packet *ack);
void tcp_newtimer(struct sim *s, struct tcp *t, int32_t ackno);
void tcp_reset_rtx_timer(struct sim *s, struct tcp *t, int mild, int backoff);
void tcp_base_timeout(struct sim *s, struct tcp *t); /* TcpAgent::timeout */

/* The agent table entries every sender shares (tcp_base.c). */
void tcp_agent_timer(struct sim *s, void *a, int ev);
void tcp_agent_start(struct sim *s, void *a);
void tcp_agent_stop(struct sim *s, void *a);
int tcp_agent_clone(void *dst, const void *src);
void tcp_agent_free(void *a);
void tcp_agent_walk(const struct sim *s, const void *a, struct state_walk *w);
int32_t tcp_agent_seq_base(const void *a);
double tcp_agent_cwnd(const void *a);
int tcp_agent_ssthresh(const void *a);
void tcp_agent_set_cwnd(struct sim *s, void *a, double w);
void tcp_agent_stats(const struct sim *s, const void *a, struct agent_stats *st);

/* A sender's struct agent_ops with recv function RECV (the rest as every sender's). */
#define TCP_AGENT_OPS(NAME, RECV)                                                                  \
    {                                                                                              \
        .name = NAME, .size = sizeof(struct tcp), .recv = RECV, .timer = tcp_agent_timer,          \
        .start = tcp_agent_start, .stop = tcp_agent_stop, .clone = tcp_agent_clone,                \
        .free = tcp_agent_free, .walk = tcp_agent_walk, .seq_base = tcp_agent_seq_base,            \
        .cwnd = tcp_agent_cwnd, .ssthresh = tcp_agent_ssthresh, .set_cwnd = tcp_agent_set_cwnd,    \
        .stats = tcp_agent_stats,                                                                  \
    }
/* The agent table of any variant: ACKs go to its struct tcp_variant's ack (tcp_recv). */
extern const struct agent_ops tcp_agent;

/* An arriving ACK, taken from the pool (every variant's first step: ns-2 recv() counts it) */
static inline struct packet tcp_take_ack(struct sim *s, struct tcp *t, int32_t pkt)
{
    const struct packet ack = s->pool.pk[pkt];
    pool_put(&s->pool, pkt);
    t->nackpack++;
    return ack;
}

/* The sender of flow f (every sender agent is a struct tcp). */
static inline struct tcp *tcp_of(const struct sim *s, int f)
{
    return (struct tcp *)s->agents[agent_of(f, AGENT_SENDER)].st;
}

/* the variants: reno.c, tahoe.c, newreno.c, sack1.c. Reno has an agent table of its own, whose recv
 * the engine calls directly on the per-packet path (engine/sim.c); the others use tcp_agent. */
extern const struct tcp_variant tcp_reno, tcp_tahoe, tcp_newreno;
extern const struct agent_ops tcp_reno_agent;
void tcp_reno_recv(struct sim *s, void *a, int32_t pkt); /* tcp_reno_agent.recv */
/* sack1.c: Agent/TCP/Sack1, with a scoreboard of its own (its agent table and init) */
extern const struct tcp_variant tcp_sack1;
extern const struct agent_ops tcp_sack1_agent;
int tcp_sack1_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                   const void *variant);

/* rtt.c: the RFC 2988 estimator in ns-2's fixed-point ticks */
void rtt_init(struct tcp *t);
void rtt_update(struct tcp *t, double now, double tao); /* ns-2 clock seconds */
double rtt_timeout(const struct tcp *t);
void rtt_backoff(struct tcp *t);

#endif

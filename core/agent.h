/* agent.h: an agent (ns-2's Agent: a TCP sender, a sink, ...) as the engine sees it: a block of
 * state behind a table of operations, the way ns-2 dispatches Agent::recv() and
 * Linux dispatches struct tcp_congestion_ops. The engine and the network deliver packets and
 * timer events through the table and know nothing of TCP; each agent type is one file in tcp/
 * and one line of tcp/agents.c.
 *
 * Agents are numbered 2*flow (the sender) and 2*flow + 1 (the receiver): a data packet is for
 * its flow's receiver, an ACK for its sender (agent_of). */
#ifndef TC_AGENT_H
#define TC_AGENT_H

#include <stddef.h>
#include <stdint.h>

struct sim;
struct state_walk;

/* What an agent reports for summary.json (engine/summary.c); fields that do not apply stay 0. */
struct agent_stats {
    uint64_t sent, retransmits, acked, timeouts, fast_retransmits; /* a sender's */
    double active_s, mean_cwnd; /* a sender's time since its start, and time-average window */
    int payload, syn;           /* a sender's packetSize_ and whether seqno 0 is a SYN */
    int64_t in_order;           /* a receiver's: data packets received in order */
};

struct agent_ops {
    const char *name;                                  /* ns-2 class, e.g. "Agent/TCP/Reno" */
    size_t size;                                       /* bytes of one agent's state */
    void (*recv)(struct sim *s, void *a, int32_t pkt); /* a packet for it arrived (it owns pkt) */
    void (*timer)(struct sim *s, void *a, int ev);     /* one of its scheduler events fired */
    void (*start)(struct sim *s, void *a);             /* the application starts (may be NULL) */
    void (*stop)(struct sim *s, void *a);              /* the application stops (may be NULL) */
    int (*clone)(void *dst, const void *src);          /* deep copy into dst (size bytes) */
    void (*free)(void *a);                             /* release what it owns, not a itself */
    /* The canonical dynamic state (core/state.h's walker), its own timers included; sequence
     * numbers relative to the flow's seq_base (the sender's highest ACK). */
    void (*walk)(const struct sim *s, const void *a, struct state_walk *w);
    int32_t (*seq_base)(const void *a); /* the sender's reference seqno; NULL for receivers */
    /* For the chaos experiments and the observers: the window (NULL when it has none). */
    double (*cwnd)(const void *a);
    int (*ssthresh)(const void *a);
    void (*set_cwnd)(struct sim *s, void *a, double w);
    void (*stats)(const struct sim *s, const void *a, struct agent_stats *st);
};

struct agent {
    const struct agent_ops *ops;
    void *st;
};

enum { AGENT_SENDER = 0, AGENT_RECEIVER = 1 };

static inline int agent_of(int flow, int role)
{
    return 2 * flow + role;
}

#endif

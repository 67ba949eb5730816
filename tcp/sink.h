/* sink.h: ns-2's Agent/TCPSink: one cumulative ACK per arriving data packet, immediately. The
 * receiver is an agent of its own (core/agent.h), apart from the sender. */
#ifndef TC_SINK_H
#define TC_SINK_H

#include <stdint.h>

#include "core/sim.h"

struct sink {
    int flow, node, peer; /* its node and the sender's node */
    int ack_size;
    int32_t next; /* next in-order seqno expected (ns-2 Acker next_) */
    int32_t maxseen;
    uint8_t *seen; /* out-of-order arrivals, indexed seqno & mask */
    uint32_t mask;
    int mws; /* ns-2 MWS: 0 = unbounded (2.35 grows its ring); N = ns-2.1b5's fixed ring */
    uint64_t received, dups;
    uint64_t bytes;      /* wire bytes of every distinct data packet received */
    struct sacker *sack; /* the SACK option (tcp/sacker.c), NULL for a plain sink */
};

int sink_init(struct sink *k, int flow, int node, int peer, int ack_size);
void sink_free(struct sink *k);
int sink_clone(struct sink *dst, const struct sink *src);
void sink_recv(struct sim *s, struct sink *k, int32_t pkt);
/* The Acker's part of a data packet's arrival (ns-2 Acker::update); -1 on OOM (run stopped). */
int sink_update(struct sim *s, struct sink *k, const struct packet *p);
/* Send packet pkt back as the ACK of everything in order so far (ns-2 TcpSink::ack). */
void sink_ack(struct sim *s, struct sink *k, int32_t pkt);
struct state_walk;
struct agent_stats;
void sink_walk(const struct sim *s, const struct sink *k, struct state_walk *w);
void sink_stats(const struct sim *s, const void *a, struct agent_stats *st);

/* The receiver as an agent (core/agent.h); sink_agent_init for flow f's receiver. */
struct sc_flow;
extern const struct agent_ops tcp_sink_agent;
extern const struct agent_ops tcp_delack_agent; /* tcp/delack.c */
int delack_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                      const void *arg);
int sink_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                    const void *arg);
/* sacker.c: the SACK option (ns-2 Sacker) of Agent/TCPSink/Sack1 and .../Sack1/DelAck */
struct sacker;
struct pkt_sack;
int sacker_attach(struct sink *k, int nblocks); /* -1 on OOM */
void sacker_free(struct sacker *a);
struct sacker *sacker_clone(const struct sacker *a); /* NULL on OOM */
int sacker_update(struct sacker *a, int32_t seq);    /* a data packet arrived; -1 on OOM */
int sacker_append(struct sacker *a, int32_t old, struct pkt_sack *out); /* blocks for its ACK */
/* the blocks of the ACK that packet pkt (still the data packet) becomes, into the pool's side
 * table; their number (0 on OOM, the run stopped) */
int sacker_ack(struct sim *s, struct sacker *a, int32_t pkt);
void sacker_walk(const struct sacker *a, int32_t base, struct state_walk *w);
int sack1_sink_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                          const void *arg);
int sack1_delack_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                            const void *arg);

/* The receiver of flow f (every receiver agent's state begins with a struct sink). */
static inline struct sink *sink_of(const struct sim *s, int f)
{
    return (struct sink *)s->agents[agent_of(f, AGENT_RECEIVER)].st;
}

#endif

/* state.h: a canonical, relative serialisation of a simulation's whole dynamic state, for
 * recognising when two simulations (or one at two instants) will have the same future.
 *
 * Taken between instants (after every event with time <= now has run), it holds every flow's
 * sender and sink, every link ring with its packets, and the pending events, made relative:
 * times as t - now (integer ns), sequence numbers relative to the flow's highest_ack, the
 * scheduler's seq counter and ns-2's double clock reduced to their *order* (dense ranks),
 * and the phase of each flow's RTT tick clock (now mod tcpTick_). Statistics, packet uids,
 * timestamps nobody reads, pool indices and the end-of-run event are left out.
 *
 * Two equal serialisations mean an identical future of the integer-time dynamics with the same
 * tie-break order (docs/experiments.md, "what equal states mean"). */
#ifndef TC_STATE_H
#define TC_STATE_H

#include <stddef.h>
#include <stdint.h>

#include "core/time.h"

struct state_buf {
    uint64_t *v; /* the serialisation, one field per word */
    size_t n, cap;
    /* scratch for the ranks, kept to avoid allocating per call */
    uint64_t *seqs;
    size_t nseq, seqcap;
    struct state_tc {
        int64_t t;
        double clk;
    } * tcs;
    size_t ntc, tccap;
    int oom;
};

/* A walk in progress. The walker (the engine, engine/state.c: state_serialize) calls walk twice
 * through state_run; the fields go out through the state_put_* and state_key_* calls, which
 * agents and queues use for their own state (core/agent.h, net/queue.h). */
struct state_walk {
    struct state_buf *b;
    int mode;
    tc_time now;     /* ns: every event with time <= now has run */
    int64_t div;     /* ticks per ns (struct sched) */
    int64_t horizon; /* (now + 1) * div: the first tick still ahead */
};

void state_buf_init(struct state_buf *b);
void state_buf_free(struct state_buf *b);
/* Serialise into b (replacing its contents) what walk(w, ctx) emits at time now. 0, or -1 on
 * ENOMEM. */
int state_run(struct state_buf *b, tc_time now, int64_t div,
              void (*walk)(struct state_walk *w, const void *ctx), const void *ctx);
void state_put_i(struct state_walk *w, int64_t v);
void state_put_d(struct state_walk *w, double d);
void state_put_rel(struct state_walk *w, tc_time t);    /* t - now */
void state_key_seq(struct state_walk *w, uint64_t seq); /* a scheduler seq: its rank */
/* An exact instant in ticks and its ns-2 clock: t - now (ticks) and the rank of (t, clk). */
void state_key_tc(struct state_walk *w, int64_t t, double clk);
uint64_t state_hash(const struct state_buf *b); /* FNV-1a 64 of the words */
int state_equal(const struct state_buf *a, const struct state_buf *b);
int state_copy(struct state_buf *dst, const struct state_buf *src); /* words only */

#endif

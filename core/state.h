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

struct sim;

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

void state_buf_init(struct state_buf *b);
void state_buf_free(struct state_buf *b);
/* Serialise s into b (replacing its contents). 0, or -1 on ENOMEM. */
int state_serialize(const struct sim *s, struct state_buf *b);
uint64_t state_hash(const struct state_buf *b); /* FNV-1a 64 of the words */
int state_equal(const struct state_buf *a, const struct state_buf *b);
int state_copy(struct state_buf *dst, const struct state_buf *src); /* words only */

#endif

/* sacker.c: the SACK option of ns-2.35's Agent/TCPSink/Sack1 and Agent/TCPSink/Sack1/DelAck
 * (tcp/tcp-sink.cc: Sacker, SackStack), matched deliberately. Each ACK carries up to
 * maxSackBlocks_ (at most 3, ns-2's NSA) blocks [left, right): first the block around the
 * packet that just arrived (if it arrived above the cumulative ACK), then the most recent
 * earlier blocks from a stack, newest first, leaving out those the first one covers; the ACK
 * grows by 8 bytes per block. ns-2 finds the blocks by scanning its Acker's seen_ ring, whose
 * slots below next_ are never cleared (only overwritten, or lost when the ring grows): a
 * duplicate far below next_ can therefore see a stale hole. To give the same blocks, the
 * sacker keeps its own copy of that ring exactly as ns-2 does (64 slots, doubled when a seqno
 * reaches next_ + 63), beside the sink's own (tcp/sink.c). */
#include <stdlib.h>
#include <string.h>

#include "core/sim.h"
#include "core/state.h"
#include "net/scenario.h"
#include "tcp/sink.h"

struct sacker {
    int nblocks;                                   /* base_nblocks_: maxSackBlocks_ */
    int cnt;                                       /* SackStack cnt_ */
    int32_t left[PKT_MAXSACK], right[PKT_MAXSACK]; /* the stack, -1 where empty */
    int32_t next, maxseen;                         /* ns-2 Acker next_, maxseen_ (from 0) */
    uint8_t *seen;                                 /* ns-2's seen_ ring (nonzero: arrived) */
    uint32_t mask;                                 /* its wndmask_ */
    int is_dup;                                    /* is_dup_ of the last arrival */
};

int sacker_attach(struct sink *k, int nblocks)
{
    struct sacker *a = calloc(1, sizeof *a);
    if (!a) return -1;
    a->nblocks = nblocks;
    for (int i = 0; i < PKT_MAXSACK; i++)
        a->left[i] = a->right[i] = -1;
    a->mask = 63; /* ns-2 MWS 64, wndmask_ MWM */
    a->seen = calloc(a->mask + 1, 1);
    if (!a->seen) {
        free(a);
        return -1;
    }
    k->sack = a;
    return 0;
}

void sacker_free(struct sacker *a)
{
    if (!a) return;
    free(a->seen);
    free(a);
}

struct sacker *sacker_clone(const struct sacker *a)
{
    struct sacker *d = malloc(sizeof *d);
    if (!d) return NULL;
    *d = *a;
    d->seen = malloc(a->mask + 1);
    if (!d->seen) {
        free(d);
        return NULL;
    }
    memcpy(d->seen, a->seen, a->mask + 1);
    return d;
}

/* Acker::resize_buffers: only next_ .. maxseen_ + 1 survive the copy */
static int grow(struct sacker *a)
{
    uint32_t cap = (a->mask + 1) * 2;
    uint8_t *n = calloc(cap, 1);
    if (!n) return -1;
    for (int32_t i = a->next; i <= a->maxseen + 1; i++)
        n[(uint32_t)i & (cap - 1)] = a->seen[(uint32_t)i & a->mask];
    free(a->seen);
    a->seen = n;
    a->mask = cap - 1;
    return 0;
}

/* Acker::update for data packet seq; -1 on OOM */
__attribute__((noinline)) int sacker_update(struct sacker *a, int32_t seq)
{
    a->is_dup = 0;
    while ((int64_t)seq + 1 - a->next >= (int64_t)a->mask)
        if (grow(a) != 0) return -1;
    int just_seen = 0;
    if (seq > a->maxseen) {
        for (int32_t i = a->maxseen + 1; i < seq; i++)
            a->seen[(uint32_t)i & a->mask] = 0;
        a->maxseen = seq;
        a->seen[(uint32_t)seq & a->mask] = 1;
        a->seen[(uint32_t)(seq + 1) & a->mask] = 0;
        just_seen = 1;
    }
    if (seq < a->next) a->is_dup = 1;
    if (seq >= a->next && seq <= a->maxseen) {
        if (a->seen[(uint32_t)seq & a->mask] && !just_seen) a->is_dup = 1;
        a->seen[(uint32_t)seq & a->mask] = 1;
        while (a->seen[(uint32_t)a->next & a->mask])
            a->next++;
    }
    return 0;
}

static void stack_reset(struct sacker *a)
{
    for (int i = 0; i < a->cnt; i++)
        a->left[i] = a->right[i] = -1;
    a->cnt = 0;
}

static void stack_push(struct sacker *a, int32_t l, int32_t r)
{
    if (a->cnt >= a->nblocks) a->cnt = a->nblocks - 1; /* full: the oldest falls off */
    for (int i = a->cnt - 1; i >= 0; i--) {
        a->left[i + 1] = a->left[i];
        a->right[i + 1] = a->right[i];
    }
    a->cnt++;
    a->left[0] = l;
    a->right[0] = r;
}

static void stack_pop(struct sacker *a, int n)
{
    int i;
    for (i = n; i < a->cnt - 1; i++) {
        a->left[i] = a->left[i + 1];
        a->right[i] = a->right[i + 1];
    }
    a->left[i] = a->right[i] = -1;
    a->cnt--;
}

/* Sacker::append_ack for an ACK answering data packet old (DSACK off: generateDSacks_'s
 * default); the blocks into *out, their number returned. */
int sacker_append(struct sacker *a, int32_t old, struct pkt_sack *out)
{
    int32_t seqno = a->next - 1; /* the cumulative ACK */
    int n = 0;
    if (old < 0) return 0;
    if (seqno >= a->maxseen && a->cnt != 0) {
        stack_reset(a); /* nothing out of order any more */
        return 0;
    }
    if (!((seqno < a->maxseen || a->is_dup) && a->nblocks > 0)) return 0;
    int32_t right = -1, left = -1;
    for (int32_t i = old; i <= a->maxseen; i++) /* rightward: the first hole from old */
        if (!a->seen[(uint32_t)i & a->mask]) {
            right = i;
            break;
        }
    if (right == -1) right = a->maxseen + 1;
    if (old <= seqno) {
        left = 0; /* at or below the cumulative ACK: no block of its own */
    } else {
        for (int32_t i = right - 1; i > seqno; i--) /* leftward: the hole below it */
            if (!a->seen[(uint32_t)i & a->mask]) {
                left = i + 1;
                break;
            }
        out->left[n] = left;
        out->right[n] = right;
        n++;
    }
    int k = 0;
    while (n < a->nblocks) { /* then the stack, newest first */
        int32_t l = a->left[k], r = a->right[k];
        if (l < 0 || r < 0 || r > a->maxseen + 1) break;
        if (left <= l && right >= r) { /* covered by the newest block: forget it */
            stack_pop(a, k);
            continue;
        }
        out->left[n] = l;
        out->right[n] = r;
        n++;
        k++;
    }
    if (old > seqno) stack_push(a, left, right);
    return n;
}

__attribute__((noinline)) int sacker_ack(struct sim *s, struct sacker *a, int32_t pkt)
{
    struct pkt_sack blk;
    int n = sacker_append(a, s->pool.pk[pkt].seqno, &blk);
    if (!n) return 0;
    struct pkt_sack *e = pool_sack(&s->pool, pkt);
    if (!e) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        return 0;
    }
    *e = blk;
    return n;
}

/* Its state relative to base: the Acker's edges, the stack, and the whole ring by position
 * (its stale slots below next_ can be read again). */
void sacker_walk(const struct sacker *a, int32_t base, struct state_walk *w)
{
    state_put_i(w, a->next - base);
    state_put_i(w, a->maxseen - base);
    state_put_i(w, a->is_dup);
    state_put_i(w, a->cnt);
    for (int i = 0; i < a->cnt; i++) {
        state_put_i(w, a->left[i] - base);
        state_put_i(w, a->right[i] - base);
    }
    state_put_i(w, a->mask);
    for (int64_t i = (int64_t)a->maxseen + 1 - a->mask; i <= (int64_t)a->maxseen + 1; i++)
        state_put_i(w, a->seen[(uint64_t)i & a->mask]);
}

/* ---- the agent table lines (tcp/agents.c) ---- */

int sack1_sink_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                          const void *arg)
{
    if (sink_agent_init(s, a, f, fl, boot, arg) != 0) return -1;
    return sacker_attach(a, fl->sink.maxSackBlocks_);
}

int sack1_delack_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                            const void *arg)
{
    if (delack_agent_init(s, a, f, fl, boot, arg) != 0) return -1;
    return sacker_attach(a, fl->sink.maxSackBlocks_); /* a struct delack begins with its sink */
}

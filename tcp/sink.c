/* sink.c: ns-2's Agent/TCPSink with its Acker: remember which sequence numbers arrived, advance
 * the in-order edge, and answer every data packet with one ACK carrying the highest in-order
 * seqno (next_ - 1), sent at once (tcp/delack.c delays them). */
#include "tcp/sink.h"

#include <stdlib.h>
#include <string.h>

#include "core/sim.h"
#include "core/state.h"
#include "net/node.h"
#include "net/scenario.h"

int sink_init(struct sink *k, int flow, int node, int peer, int ack_size)
{
    memset(k, 0, sizeof *k);
    k->flow = flow;
    k->node = node;
    k->peer = peer;
    k->ack_size = ack_size;
    k->maxseen = -1;
    k->mask = 255;
    k->seen = calloc(k->mask + 1, 1);
    return k->seen ? 0 : -1;
}

void sink_free(struct sink *k)
{
    free(k->seen);
    k->seen = NULL;
    sacker_free(k->sack);
    k->sack = NULL;
}

int sink_clone(struct sink *d, const struct sink *s)
{
    *d = *s;
    d->sack = NULL;
    d->seen = malloc(s->mask + 1);
    if (!d->seen) return -1;
    memcpy(d->seen, s->seen, s->mask + 1);
    if (s->sack && !(d->sack = sacker_clone(s->sack))) return -1;
    return 0;
}

/* Make room so that seqnos next .. seq fit in the ring. */
static int fit(struct sink *k, int32_t seq)
{
    uint32_t need = (uint32_t)(seq - k->next) + 2;
    if (need <= k->mask + 1) return 0;
    uint32_t cap = k->mask + 1;
    while (cap < need)
        cap *= 2;
    uint8_t *n = calloc(cap, 1);
    if (!n) return -1;
    for (int32_t i = k->next; i <= k->maxseen; i++)
        n[(uint32_t)i & (cap - 1)] = k->seen[(uint32_t)i & k->mask];
    free(k->seen);
    k->seen = n;
    k->mask = cap - 1;
    return 0;
}

int sink_update(struct sim *s, struct sink *k, const struct packet *p)
{
    int32_t seq = p->seqno;
    k->received++;
    if (__builtin_expect(k->sack != NULL, 0) && sacker_update(k->sack, seq) != 0) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        return -1;
    }
    if (k->mws && seq - k->next >= k->mws - 1) {
        /* ns-2.1b5 Acker::update (tcp-sink.cc:76): a seqno MWM = MWS - 1 or more past next_ is
         * not recorded at all ("the missing ACK will ultimately cause sender timeout"); the
         * packet is still ACKed */
        return 0;
    }
    if (seq < k->next || (seq <= k->maxseen && k->seen[(uint32_t)seq & k->mask])) {
        k->dups++;
        return 0;
    }
    if (fit(k, seq) != 0) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        return -1;
    }
    for (int32_t i = k->maxseen + 1; i < seq; i++)
        k->seen[(uint32_t)i & k->mask] = 0;
    if (seq > k->maxseen) k->maxseen = seq;
    k->seen[(uint32_t)seq & k->mask] = 1;
    while (k->next <= k->maxseen && k->seen[(uint32_t)k->next & k->mask]) {
        k->seen[(uint32_t)k->next & k->mask] = 0;
        k->next++;
    }
    k->bytes += (uint64_t)p->size; /* counted once per distinct packet */
    return 0;
}

void sink_ack(struct sim *s, struct sink *k, int32_t pkt)
{
    struct packet *p = &s->pool.pk[pkt];
    /* ns-2 Sacker::append_ack: the blocks (out of line: the plain sink's path stays short) */
    int nsack = __builtin_expect(k->sack != NULL, 0) ? sacker_ack(s, k->sack, pkt) : 0;
    /* reuse the data packet as its ACK (ns-2 allocates one now: its uid is the next) */
    p->type = PKT_ACK;
    p->flags = 0;
    p->seqno = k->next - 1;
    p->nsack = (int8_t)nsack;
    p->size = k->ack_size + 8 * nsack;
    p->src = (int16_t)k->node;
    p->dst = (int16_t)k->peer;
    p->ts = s->now;
    p->uid = s->uid++;
    node_recv(s, k->node, pkt);
}

/* The engine calls this directly for a plain TCPSink (engine/sim.c); its whole path inlined
 * into it, as tcp_reno_recv's (the SACK option's functions stay out of line) */
__attribute__((flatten)) void sink_recv(struct sim *s, struct sink *k, int32_t pkt)
{
    if (sink_update(s, k, &s->pool.pk[pkt]) != 0) {
        pool_put(&s->pool, pkt);
        return;
    }
    sink_ack(s, k, pkt);
}

/* ---- the agent table (core/agent.h) ---- */

int sink_agent_init(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                    const void *arg)
{
    (void)s, (void)boot, (void)arg;
    if (sink_init(a, f, fl->dst, fl->src, fl->sink_packetSize_)) return -1;
    ((struct sink *)a)->mws = fl->sink_MWS_;
    return 0;
}

static void a_recv(struct sim *s, void *a, int32_t pkt)
{
    sink_recv(s, a, pkt);
}

static int a_clone(void *dst, const void *src)
{
    return sink_clone(dst, src);
}

static void a_free(void *a)
{
    sink_free(a);
}

/* Its window of arrivals, relative to the sender's highest ACK. */
void sink_walk(const struct sim *s, const struct sink *k, struct state_walk *w)
{
    const struct agent *snd = &s->agents[agent_of(k->flow, AGENT_SENDER)];
    int32_t base = snd->ops->seq_base(snd->st);
    state_put_i(w, k->next - base);
    state_put_i(w, k->maxseen - base);
    for (int32_t i = k->next; i <= k->maxseen; i++)
        state_put_i(w, k->seen[(uint32_t)i & k->mask]);
    if (k->sack) sacker_walk(k->sack, base, w);
}

static void a_walk(const struct sim *s, const void *a, struct state_walk *w)
{
    sink_walk(s, a, w);
}

void sink_stats(const struct sim *s, const void *a, struct agent_stats *st)
{
    (void)s;
    st->in_order = ((const struct sink *)a)->next;
}

const struct agent_ops tcp_sink_agent = {
    .name = "Agent/TCPSink",
    .size = sizeof(struct sink),
    .recv = a_recv,
    .clone = a_clone,
    .free = a_free,
    .walk = a_walk,
    .stats = sink_stats,
};

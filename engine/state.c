/* state.c (engine): what a simulation's canonical state is made of (core/state.h): every
 * flow's agents (each through its table's walk, its own timers included), every link ring with
 * its packets and its queue discipline's state, and the pending events. */
#include "engine/sim.h"

static int32_t seq_base(const struct sim *s, int flow)
{
    const struct agent *a = &s->agents[agent_of(flow, AGENT_SENDER)];
    return a->ops->seq_base ? a->ops->seq_base(a->st) : 0;
}

static void walk_packet(struct state_walk *w, const struct sim *s, const struct packet *p)
{
    state_put_i(w, p->type);
    state_put_i(w, p->flow);
    state_put_i(w, p->size);
    state_put_i(w, p->src);
    state_put_i(w, p->dst);
    int32_t base = seq_base(s, p->flow);
    state_put_i(w, p->seqno - base);
    if (!p->nsack) return;
    /* an ACK's SACK blocks (core/pool.h), relative as its seqno, behind a marker no packet's
     * type can be (runs without SACK keep their states' encoding) */
    state_put_i(w, INT64_MIN + p->nsack);
    for (int i = 0; i < p->nsack; i++) {
        const struct pkt_sack *b = &s->pool.sack[p - s->pool.pk];
        state_put_i(w, b->left[i] - base);
        state_put_i(w, b->right[i] - base);
    }
}

static void walk_link(struct state_walk *w, const struct sim *s, const struct linkdir *l)
{
    state_put_i(w, (int64_t)(l->tail - l->head));
    for (uint32_t i = l->head; i != l->tail; i++) {
        const struct lentry *e = &l->ring[i & l->mask];
        /* not ready: still queued, dequeued later by the line-free event at its start */
        int64_t end = lentry_end(s, l, e);
        state_put_i(w, lentry_ready(e));
        state_put_i(w, lentry_queued(e));
        if (!lentry_ready(e)) state_key_tc(w, e->start, e->start_clk);
        /* an end still ahead is read: the last entry's by the next arrival, any entry's when
         * the line-free event for its successor is armed */
        if (end >= w->horizon) state_key_tc(w, end, lentry_end_clk(s, l, e));
        state_key_tc(w, end + l->delay * w->div, lentry_deliver_clk(s, l, e));
        state_put_i(w, e->start - w->now * w->div); /* the delivery's (and line-free) stamp */
        if (lentry_ready(e)) state_key_seq(w, e->seq);
        walk_packet(w, s, &s->pool.pk[lentry_pkt(e)]);
    }
    if (l->free_pending) state_put_i(w, (int64_t)(l->next_free - l->head));
    if (l->q->walk) l->q->walk(l->qst, w);
}

/* Agents' timer entries (EV_TIMER) are left out: an agent's walk holds its timers' true keys
 * (a TCP sender's retransmission entry may lag behind its true key and fire early only to
 * re-arm itself, tcp/tcp_base.c). The end of the run is not part of the dynamics either. */
static void walk_events(struct state_walk *w, const struct sim *s)
{
    for (int id = 0; id < s->sched.nev; id++) {
        const struct event *e = &s->sched.ev[id];
        if (id == s->ev_end || e->kind == EV_TIMER) continue;
        int pending = e->pos >= 0;
        state_put_i(w, pending);
        if (pending) {
            state_key_tc(w, e->time * w->div + e->sub, e->clk);
            state_put_rel(w, e->stamp);
            state_key_seq(w, e->seq);
        }
    }
}

static void walk(struct state_walk *w, const void *ctx)
{
    const struct sim *s = ctx;
    state_put_i(w, s->nflows);
    state_put_i(w, s->ndirs);
    for (int f = 0; f < s->nflows; f++)
        for (int role = 0; role < 2; role++) {
            const struct agent *a = &s->agents[agent_of(f, role)];
            a->ops->walk(s, a->st, w);
        }
    for (int d = 0; d < s->ndirs; d++)
        walk_link(w, s, &s->dirs[d]);
    walk_events(w, s);
    if (s->rng_live) /* RED's draws ahead depend on it */
        for (int i = 0; i < 6; i++)
            state_put_d(w, s->rng.s[i]);
}

int state_serialize(const struct sim *s, struct state_buf *b)
{
    return state_run(b, s->now, s->sched.div, walk, s);
}

/* sched.c: indexed binary heap (see the diagram in sched.h). */
#include "core/sched.h"

#include <stdlib.h>
#include <string.h>

int sched_init(struct sched *s)
{
    memset(s, 0, sizeof *s);
    s->cap = 16;
    s->div = 1;
    s->firing = -1;
    s->ev = malloc(sizeof *s->ev * s->cap);
    s->heap = malloc(sizeof *s->heap * s->cap);
    return (s->ev && s->heap) ? 0 : -1;
}

void sched_free(struct sched *s)
{
    free(s->ev);
    free(s->heap);
    memset(s, 0, sizeof *s);
}

int sched_clone(struct sched *d, const struct sched *src)
{
    *d = *src;
    d->ev = malloc(sizeof *d->ev * src->cap);
    d->heap = malloc(sizeof *d->heap * src->cap);
    if (!d->ev || !d->heap) {
        free(d->ev);
        free(d->heap);
        d->ev = NULL; /* the caller's cleanup (sim_free) frees them again otherwise */
        d->heap = NULL;
        return -1;
    }
    memcpy(d->ev, src->ev, sizeof *d->ev * src->nev);
    memcpy(d->heap, src->heap, sizeof *d->heap * src->n);
    return 0;
}

int sched_event(struct sched *s, int kind, int owner)
{
    if (s->nev == s->cap) {
        int cap = s->cap * 2;
        struct event *ev = realloc(s->ev, sizeof *ev * cap);
        if (!ev) return -1;
        s->ev = ev;
        struct hnode *h = realloc(s->heap, sizeof *h * cap);
        if (!h) return -1;
        s->heap = h;
        s->cap = cap;
    }
    struct event *e = &s->ev[s->nev];
    memset(e, 0, sizeof *e);
    e->pos = -1;
    e->kind = (int16_t)kind;
    e->owner = owner;
    return s->nev++;
}

struct sched;
static inline int tie(const struct sched *s, const struct hnode *a, const struct hnode *b);

#define less(a, b) ((a)->ticks != (b)->ticks ? (a)->ticks < (b)->ticks : tie(s, (a), (b)))

static inline int tie(const struct sched *s, const struct hnode *a, const struct hnode *b)
{
    /* equal exact times (the caller compared ticks): the rule of core/order.h */
    const struct event *x = &s->ev[a->id], *y = &s->ev[b->id];
    if (ev_tie_before(x->clk, x->stamp, x->seq, y->clk, y->stamp, y->seq)) return 1;
    if (ev_tie_before(y->clk, y->stamp, y->seq, x->clk, x->stamp, x->seq)) return 0;
    /* Equal keys: the lower id, i.e. the event created first (no two events share a seq, so
     * this only makes the order total). */
    return a->id < b->id;
}

/* The sifts move a hole: the node (ticks, id) goes to slot or, past the nodes it comes before,
 * further up (down), each node passed moving one level. Nodes are read and written field by
 * field and the moving one is held in registers: a 16-byte load of a node just stored as two
 * words (or spilled so) stalls on store forwarding, which was the costliest instruction of the
 * event loop (perf, 3,000 flows). */
static inline void place(struct sched *s, int slot, int64_t ticks, int64_t id)
{
    s->heap[slot].ticks = ticks;
    s->heap[slot].id = id;
    s->ev[id].pos = slot;
}

/* node (ticks, id) before heap node b? (sched.h's order: exact time, core/order.h, id) */
static inline int node_less(const struct sched *s, int64_t ticks, int64_t id, const struct hnode *b)
{
    if (ticks != b->ticks) return ticks < b->ticks;
    struct hnode a = {ticks, id};
    return tie(s, &a, b);
}

static void sift_up(struct sched *s, int slot, int64_t ticks, int64_t id)
{
    while (slot > 0) {
        int parent = (slot - 1) / 2;
        if (!node_less(s, ticks, id, &s->heap[parent])) break;
        place(s, slot, s->heap[parent].ticks, s->heap[parent].id);
        slot = parent;
    }
    place(s, slot, ticks, id);
}

static void sift_down(struct sched *s, int slot, int64_t ticks, int64_t id)
{
    for (;;) {
        int c = 2 * slot + 1;
        if (c >= s->n) break;
        if (c + 1 < s->n && less(&s->heap[c + 1], &s->heap[c])) c++;
        int64_t ct = s->heap[c].ticks, cid = s->heap[c].id;
        if (ct > ticks || (ct == ticks && !node_less(s, ct, cid, &(struct hnode){ticks, id})))
            break;
        place(s, slot, ct, cid);
        slot = c;
    }
    place(s, slot, ticks, id);
}

/* Node (ticks, id) into the hole at slot: up if it comes before the parent, else down. */
static void sift(struct sched *s, int slot, int64_t ticks, int64_t id)
{
    if (slot > 0 && node_less(s, ticks, id, &s->heap[(slot - 1) / 2]))
        sift_up(s, slot, ticks, id);
    else
        sift_down(s, slot, ticks, id);
}

void sched_set_sub(struct sched *s, int id, tc_time time, int32_t sub, double clk, tc_time stamp,
                   uint64_t seq)
{
    struct event *e = &s->ev[id];
    if (id == s->firing) s->firing = -1; /* re-armed while being dispatched: keep it */
    e->time = time;
    e->sub = sub;
    e->clk = clk;
    e->stamp = stamp;
    e->seq = seq;
    int64_t ticks = time * s->div + sub;
    if (e->pos < 0)
        sift_up(s, s->n++, ticks, id);
    else
        sift(s, e->pos, ticks, id);
}

static void remove_slot(struct sched *s, int slot)
{
    int64_t id = s->heap[slot].id;
    s->ev[id].pos = -1;
    if (--s->n == slot) return;
    sift(s, slot, s->heap[s->n].ticks, s->heap[s->n].id); /* the last node fills the hole */
}

void sched_cancel(struct sched *s, int id)
{
    if (id == s->firing) s->firing = -1;
    if (s->ev[id].pos >= 0) remove_slot(s, s->ev[id].pos);
}

int sched_pop(struct sched *s)
{
    if (s->n == 0) return -1;
    int id = (int)s->heap[0].id;
    remove_slot(s, 0);
    return id;
}

int sched_next(struct sched *s)
{
    if (s->n == 0) return -1;
    s->firing = (int)s->heap[0].id;
    return s->firing;
}

void sched_done(struct sched *s)
{
    if (s->firing >= 0 && s->ev[s->firing].pos >= 0) remove_slot(s, s->ev[s->firing].pos);
    s->firing = -1;
}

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

static inline void place(struct sched *s, int slot, const struct hnode *h)
{
    s->heap[slot] = *h;
    s->ev[h->id].pos = slot;
}

static void sift_up(struct sched *s, int slot)
{
    struct hnode h = s->heap[slot];
    while (slot > 0) {
        int parent = (slot - 1) / 2;
        if (!less(&h, &s->heap[parent])) break;
        place(s, slot, &s->heap[parent]);
        slot = parent;
    }
    place(s, slot, &h);
}

static void sift_down(struct sched *s, int slot)
{
    struct hnode h = s->heap[slot];
    for (;;) {
        int c = 2 * slot + 1;
        if (c >= s->n) break;
        if (c + 1 < s->n && less(&s->heap[c + 1], &s->heap[c])) c++;
        if (!less(&s->heap[c], &h)) break;
        place(s, slot, &s->heap[c]);
        slot = c;
    }
    place(s, slot, &h);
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
    struct hnode h = {time * s->div + sub, id};
    if (e->pos < 0) {
        place(s, s->n++, &h);
        sift_up(s, e->pos);
    } else {
        int slot = e->pos;
        int up = slot > 0 && less(&h, &s->heap[(slot - 1) / 2]);
        s->heap[slot] = h;
        if (up)
            sift_up(s, slot);
        else
            sift_down(s, slot);
    }
}

static void remove_slot(struct sched *s, int slot)
{
    int64_t id = s->heap[slot].id;
    s->ev[id].pos = -1;
    if (--s->n == slot) return;
    struct hnode moved = s->heap[s->n];
    place(s, slot, &moved);
    sift_up(s, slot);
    sift_down(s, s->ev[moved.id].pos);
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

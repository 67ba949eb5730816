/* sched.h: the event scheduler, a binary min-heap of persistent events.
 *
 *   heap[]:  [ 0 ][ 1 ][ 2 ][ 3 ][ 4 ] ...   {time, id}; children of slot i are 2i+1, 2i+2
 *              |
 *              v id
 *   ev[id]:  { time, stamp, seq | kind, owner | pos }   pos = slot in heap[], -1 if idle
 *
 * Events are allocated once (one per link direction, per timer, ...) and re-armed, so the heap
 * stays tiny (tens of entries) and nothing is allocated per packet. The key is
 * (time, stamp, seq): `stamp` is the simulated time at which the event was (logically)
 * scheduled and `seq` a global counter, so equal-time events run in the order they were
 * scheduled, as in ns-2. Ids are indices, so a scheduler can be copied with memcpy.
 *
 * Key = (time, sub, clk, stamp, seq): (time, sub) is the exact time (struct sched's div). `clk` is
 * the event time computed in double precision exactly as ns-2.35 computes it (clock_ + delay, one
 * addition per hop). It only matters when two integer times are equal: ns-2 then orders the events
 * by the ulp-level rounding of its doubles, and so do we, deliberately (docs/ns2-compatibility.md).
 * The rule itself is written once, in core/order.h.
 */
#ifndef TC_SCHED_H
#define TC_SCHED_H

#include <stdint.h>

#include "core/order.h"
#include "core/time.h"

struct event {
    tc_time time;  /* when it fires, ns */
    int32_t sub;   /* and the fraction of a ns, in 1/div ns (see struct sched) */
    double clk;    /* the same instant as ns-2's double clock would hold it (see below) */
    tc_time stamp; /* when it was scheduled */
    uint64_t seq;  /* scheduling order among equal stamps */
    int32_t pos;   /* heap slot, -1 when not scheduled */
    int16_t kind;  /* what to do: interpreted by the owner of the scheduler */
    int32_t owner; /* index of the object it belongs to */
};

/* A heap slot carries its event's exact time in ticks (time * div + sub), so sifting rarely
 * leaves the heap array: the rest of the key is looked up only to break a tie. */
struct hnode {
    int64_t ticks;
    int64_t id;
};

struct sched {
    struct event *ev;
    struct hnode *heap;
    int64_t div; /* sub-ns ticks per ns (1 unless packet times are not whole ns) */
    int nev, cap, n;
    uint64_t seq; /* next scheduling sequence number */
    int firing;   /* event being dispatched by sched_next/sched_done, else -1 */
};

int sched_init(struct sched *s);
void sched_free(struct sched *s);
int sched_clone(struct sched *dst, const struct sched *src);
int sched_event(struct sched *s, int kind, int owner); /* new idle event id, -1 on OOM */
/* Arm (or move) event id to fire at time with the given scheduling stamp and seq. */
void sched_set_sub(struct sched *s, int id, tc_time time, int32_t sub, double clk, tc_time stamp,
                   uint64_t seq);
static inline void sched_set(struct sched *s, int id, tc_time time, double clk, tc_time stamp,
                             uint64_t seq)
{
    sched_set_sub(s, id, time, 0, clk, stamp, seq);
}
/* Arm id at `time` (ns-2 clock clk), scheduled now: stamp = now, seq = next counter. */
static inline void sched_at(struct sched *s, int id, tc_time time, double clk, tc_time now)
{
    sched_set(s, id, time, clk, now, s->seq++);
}
void sched_cancel(struct sched *s, int id);
int sched_pop(struct sched *s); /* id of the earliest event, removed; -1 if empty */
/* Dispatch protocol of the event loop: sched_next returns the earliest event without removing
 * it; if the handler re-arms it (the common case: a link's next packet, a timer) sched_set
 * moves it in place with one sift; sched_done removes it if it was not re-armed. */
int sched_next(struct sched *s);
void sched_done(struct sched *s);
static inline int sched_pending(const struct sched *s, int id)
{
    return s->ev[id].pos >= 0;
}
/* Pending and not the event being dispatched (which sched_done will remove unless re-armed). */
static inline int sched_armed(const struct sched *s, int id)
{
    return s->ev[id].pos >= 0 && id != s->firing;
}
static inline int sched_empty(const struct sched *s)
{
    return s->n == 0;
}
static inline const struct event *sched_top(const struct sched *s)
{
    return s->n ? &s->ev[s->heap[0].id] : 0;
}
/* a < b in event order (core/order.h); (time, sub) is the exact time */
static inline int sched_before(const struct event *a, const struct event *b)
{
    if (a->time != b->time) return a->time < b->time;
    if (a->sub != b->sub) return a->sub < b->sub;
    return ev_tie_before(a->clk, a->stamp, a->seq, b->clk, b->stamp, b->seq);
}
/* The key of event e with its exact time in ticks. */
static inline struct ev_key sched_key(const struct sched *s, const struct event *e)
{
    struct ev_key k = {e->time * s->div + e->sub, e->clk, e->stamp, e->seq};
    return k;
}

#endif

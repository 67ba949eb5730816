/* queue.h: a link direction's queue discipline behind a table of operations, as ns-2's
 * Queue::enque()/deque(): DropTail (net/droptail.c) is the first entry of net/queues.c; a new
 * discipline is one file there plus one table line.
 *
 * The link (net/link.h) keeps a direction as one ring of accepted packets whose departures are
 * fixed when they are accepted, with no per-packet events: that holds for any first-in,
 * first-out discipline, whatever it drops (DropTail, RED). The table therefore decides
 * admission and hears departures; a discipline that reorders packets (`fifo` 0) would need a
 * general dequeue path, which the link does not have yet and refuses (link_init). */
#ifndef TC_QUEUE_H
#define TC_QUEUE_H

#include <stddef.h>

struct sim;
struct linkdir;
struct packet;
struct state_walk;

struct queue_ops {
    const char *name; /* ns-2 class, e.g. "Queue/DropTail" */
    size_t size;      /* bytes of its own state (0: none) */
    int fifo;         /* departs in arrival order (see above) */
    /* The enqueue decision: packet p arrives while `waiting` packets wait (the one on the line
     * not counted). 1: accept, 0: drop. May update the discipline's state. */
    int (*admit)(struct sim *s, struct linkdir *l, void *q, const struct packet *p, int waiting);
    /* Packet p left the queue (began serialisation); may be NULL. */
    void (*dequeued)(struct sim *s, struct linkdir *l, void *q, const struct packet *p);
    int (*clone)(void *dst, const void *src); /* deep copy into dst (size bytes); may be NULL */
    void (*free)(void *q);                    /* may be NULL */
    void (*walk)(const void *q, struct state_walk *w); /* its canonical state; may be NULL */
};

/* net/queues.c: the disciplines by ns-2 name ("DropTail" or "Queue/DropTail"); NULL if none. */
const struct queue_ops *queue_find(const char *name);
extern const struct queue_ops droptail_ops;

/* ns-2.35 DropTail::enque: drop when (packets waiting + 1) >= limit_ (the packet on the line is
 * held by LinkDelay and not counted). Inline: the link's fast path calls it directly. */
static inline int droptail_admits(int waiting, int limit)
{
    return waiting + 1 < limit;
}

#endif

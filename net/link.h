/* link.h: one direction of a link: a queue (net/queue.h: DropTail, ...) in front of a
 * rate+delay line.
 *
 * A FIFO queue fixes every packet's departure the moment it is accepted, so a direction is
 * a single ring of accepted packets, each with its times computed at acceptance:
 *
 *   head                    wait                                tail
 *    v                       v                                   v
 *   [ propagating ... |in service| waiting in the queue ........ ]  free ...
 *     end <= now        start <= now < end    start > now
 *
 * (all three exact: in ticks of 1/div ns, with div chosen so that 8*size/rate is whole)
 *   start = max(arrival, end of the previous packet)   serialisation begins (ns-2 "-")
 *   end   = start + 8*size/rate                         the line is free again
 *   deliver = end + delay                               arrival at the next node (ns-2 "r")
 *
 * Only the head's delivery is in the event heap (one event per direction, re-armed). A
 * "line free" instant matters only while packets wait: it is the moment ns-2 dequeues the next
 * one and schedules its delivery, and that moment fixes the delivery's place among equal-time
 * events (its seq). A direction has at most one pending; the event loop runs it in its key
 * order among the heap's events (engine/sim.c), without a heap entry. An idle line needs nothing,
 * and the queue length an arrival sees is tail - wait. So equal-time events run in ns-2's
 * order (docs/ns2-compatibility.md). */
#ifndef TC_LINK_H
#define TC_LINK_H

#include <stdint.h>

#include "core/order.h"
#include "core/time.h"
#include "net/queue.h"

/* One accepted packet; 32 bytes, two per cache line (the ring is line-aligned): at 3,000 flows
 * the rings do not fit in the caches and the entry at a line's head is a miss. It carries the
 * packet's destination and size, so a router forwards it without reading the packet itself
 * (engine/sim.c arrive()). Its end, the end's ns-2 clock and its delivery's clock are not
 * stored: they follow from start, start_clk and the size (lentry_end, ...), to the same bits
 * as link_forward computes them at acceptance. */
struct lentry {
    int64_t start;    /* exact time in ticks (ns * sched.div) serialisation begins */
    double start_clk; /* the same instant in ns-2's double clock */
    uint64_t seq;     /* scheduling order of its delivery (assigned when it is dequeued) */
    /* pkt << 36 | size << 18 | (uint16_t)dst << 2 | ready << 1 | queued. queued: it waited,
     * and the previous packet's line-free event dequeues it; ready: dequeued, its delivery is
     * scheduled, with key (end+delay, .., start, seq). pkt < 2^28 (POOL_MAX_PACKETS), size <
     * 2^18 (the parser's bounds: at most 65535 + 65535 header bytes, or an ACK's 65535 + SACK
     * blocks), dst < 2^15 (struct packet's int16_t). */
    uint64_t w;
};
#define LENTRY_PKT_SHIFT 36
#define LENTRY_SIZE_SHIFT 18
static inline uint64_t lentry_word(int32_t pkt, int32_t size, int dst, int ready, int queued)
{
    return (uint64_t)pkt << LENTRY_PKT_SHIFT | (uint64_t)size << LENTRY_SIZE_SHIFT |
           (uint64_t)(uint16_t)dst << 2 | (uint64_t)ready << 1 | (uint64_t)queued;
}
static inline int lentry_queued(const struct lentry *e)
{
    return (int)(e->w & 1);
}
static inline int lentry_ready(const struct lentry *e)
{
    return (int)(e->w >> 1 & 1);
}
static inline int lentry_dst(const struct lentry *e)
{
    return (int16_t)(e->w >> 2);
}
static inline int32_t lentry_size(const struct lentry *e)
{
    return (int32_t)(e->w >> LENTRY_SIZE_SHIFT &
                     ((1u << (LENTRY_PKT_SHIFT - LENTRY_SIZE_SHIFT)) - 1));
}
static inline int32_t lentry_pkt(const struct lentry *e)
{
    return (int32_t)(e->w >> LENTRY_PKT_SHIFT);
}

/* A serialisation time: of `size` bytes, exact in ticks and as ns-2's double txt. */
struct link_tx {
    int64_t ticks;  /* size's serialisation time in ticks */
    int64_t dticks; /* and the delay added: from start to delivery */
    double clk;     /* ns-2's txt = 8. * size / bandwidth_ */
    double dclk;    /* and (txt + delay_), as LinkDelay::recv adds it to clock_ */
    int32_t size;
};

struct linkdir {
    int from, to; /* node indices */
    int64_t rate_bps;
    tc_time delay;
    int limit;                 /* ns-2 Queue limit_ */
    const struct queue_ops *q; /* its discipline (net/queue.h) */
    void *qst;                 /* and the discipline's state (NULL if it has none) */
    struct link_tx tx[2]; /* the last two sizes' serialisation times, last used first (tx_of) */
    int64_t tail_end;     /* while not empty: the last entry's end (ticks), and in ns-2's clock, */
    double tail_end_clk;  /* which the next arrival compares with (link_forward) */
    double delay_clk;     /* ns-2's delay_ */
    struct lentry *ring;
    uint32_t mask;             /* capacity - 1 (power of two) */
    uint32_t head, wait, tail; /* free-running indices, see the diagram */
    uint32_t next_free; /* while free_pending: the queued entry the next line-free dequeues */
    int free_pending;
    int pend_pos;           /* while free_pending: its slot in the simulation's pend heap */
    struct ev_key free_key; /* its key: scheduled with the previous packet's delivery, after it */
    int ev;                 /* delivery event */
    /* statistics */
    uint64_t arrivals, drops, data_drops, departures;
    int max_waiting;
};

struct sim;

/* -1 on OOM or a discipline the ring cannot hold (queue_ops.fifo 0). */
int link_init(struct linkdir *l, int from, int to, int64_t rate, tc_time delay, int limit,
              const struct queue_conf *qc);
void link_free(struct linkdir *l);
int link_clone(struct linkdir *dst, const struct linkdir *src);
/* Offer packet pkt to direction d at the current time: 1 accepted, 0 dropped (pkt freed). */
int link_accept(struct sim *s, int d, int32_t pkt);
/* The same for a packet whose dst and size the caller knows (a router: link_deliver's). */
int link_forward(struct sim *s, int d, int32_t pkt, int dst, int32_t size);
/* The delivery event of direction d fired: its head packet leaves the line; returns it, for
 * the caller to hand to node l->to (engine/sim.c; net/node.h), with its dst and size. */
int32_t link_deliver(struct sim *s, int d, int *dst, int32_t *size);
/* Run direction d's pending line-free instant (the simulation's now is its time). */
void link_free_line(struct sim *s, int d);
/* Is a packet on the line at the current time, in ns-2's event order (its line-free event has
 * not run yet)? For disciplines that see idle periods (ns-2's deque() finding no packet). */
int link_busy(const struct sim *s, const struct linkdir *l);
/* Entry e of direction l: its end of serialisation in ticks, that instant in ns-2's clock, and
 * its delivery's clock (ns-2 LinkDelay::recv: clock_ + txt, clock_ + (txt + delay_)). */
int64_t lentry_end(const struct sim *s, const struct linkdir *l, const struct lentry *e);
double lentry_end_clk(const struct sim *s, const struct linkdir *l, const struct lentry *e);
double lentry_deliver_clk(const struct sim *s, const struct linkdir *l, const struct lentry *e);
static inline int link_waiting(const struct linkdir *l)
{
    return (int)(l->tail - l->wait);
}

#endif

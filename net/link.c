/* link.c: a FIFO queue + line, as one ring of accepted packets (diagram in link.h); the queue's
 * enqueue decision is its discipline's (net/queue.h).
 *
 * Matches ns-2.35's SimpleLink = Queue/DropTail -> LinkDelay: the queue drops an arrival when
 * (packets waiting + 1) >= limit_ (DropTail::enque; the packet on the wire is held by LinkDelay
 * and not counted), the line serialises for 8*size/bandwidth_ and delivers delay_ later.
 * LinkDelay::recv schedules the delivery first and the line-free event (intr_) second, so on
 * equal keys a delivery runs before the line-free event of the same packet: their event ids
 * are in that order (core/sched.c breaks full ties by id). */
#include "net/link.h"

#include <stdlib.h>
#include <string.h>

#include "core/sim.h"

/* A ring of cap entries, two to a cache line (struct lentry is 32 bytes). */
static struct lentry *ring_alloc(uint32_t cap)
{
    _Static_assert(sizeof(struct lentry) == 32, "two ring entries to a cache line");
    return aligned_alloc(64, sizeof(struct lentry) * cap);
}

int link_init(struct linkdir *l, int from, int to, int64_t rate, tc_time delay, int limit,
              const struct queue_conf *qc)
{
    const struct queue_ops *q = queue_conf_ops(qc);
    memset(l, 0, sizeof *l);
    if (!q->fifo) return -1; /* the ring holds FIFO disciplines only (net/queue.h) */
    l->q = q;
    if (q->size && !(l->qst = calloc(1, q->size))) return -1;
    l->from = from;
    l->to = to;
    l->rate_bps = rate;
    l->delay = delay;
    l->delay_clk = tc_to_s(delay);
    l->limit = limit;
    l->mask = 7; /* grows by doubling; small, for networks of many idle links */
    l->ring = ring_alloc(l->mask + 1);
    if (!l->ring) return -1;
    return q->init ? q->init(l->qst, qc, l) : 0;
}

void link_free(struct linkdir *l)
{
    if (l->qst && l->q->free) l->q->free(l->qst);
    free(l->qst);
    l->qst = NULL;
    free(l->ring);
    l->ring = NULL;
}

int link_clone(struct linkdir *d, const struct linkdir *s)
{
    *d = *s;
    d->qst = NULL;
    d->ring = ring_alloc(s->mask + 1);
    if (!d->ring) return -1;
    memcpy(d->ring, s->ring, sizeof *d->ring * (s->mask + 1));
    if (s->qst) {
        if (!(d->qst = malloc(s->q->size))) return -1;
        memcpy(d->qst, s->qst, s->q->size);
        if (s->q->clone && s->q->clone(d->qst, s->qst) != 0) {
            free(d->qst);
            d->qst = NULL;
            return -1;
        }
    }
    return 0;
}

static int grow(struct linkdir *l)
{
    uint32_t cap = l->mask + 1, ncap = cap * 2;
    struct lentry *r = ring_alloc(ncap);
    if (!r) return -1;
    for (uint32_t i = l->head; i != l->tail; i++)
        r[i & (ncap - 1)] = l->ring[i & l->mask];
    free(l->ring);
    l->ring = r;
    l->mask = ncap - 1;
    return 0;
}

static inline struct lentry *entry(const struct linkdir *l, uint32_t i)
{
    return &l->ring[i & l->mask];
}

static inline int64_t now_ticks(const struct sim *s)
{
    return s->now * s->sched.div + s->now_sub;
}

static inline tc_time ns_of(const struct sim *s, int64_t ticks)
{
    return s->sched.div == 1 ? ticks : ticks / s->sched.div; /* the usual case divides nothing */
}

/* The serialisation time of size bytes: exact when div makes it whole (engine/sim.c), else the
 * nearest tick; and ns-2's txt = 8. * size / bandwidth_. */
static void tx_calc(const struct sim *s, const struct linkdir *l, int32_t size, struct link_tx *t)
{
    __int128 num = (__int128)size * 8 * 1000000000 * s->sched.div;
    t->size = size;
    t->ticks = (int64_t)((num + l->rate_bps / 2) / l->rate_bps);
    t->dticks = t->ticks + l->delay * s->sched.div;
    t->clk = 8. * size / (double)l->rate_bps;
    t->dclk = t->clk + l->delay_clk;
}

/* ... from the direction's two slots (a direction carries one or two sizes: data, ACKs), the
 * last used first; the other one is refilled on a miss */
static void tx_miss(const struct sim *s, struct linkdir *l, int32_t size)
{
    struct link_tx t = l->tx[1];
    if (t.size != size) tx_calc(s, l, size, &t);
    l->tx[1] = l->tx[0];
    l->tx[0] = t;
}
static inline const struct link_tx *tx_of(const struct sim *s, struct linkdir *l, int32_t size)
{
    if (__builtin_expect(l->tx[0].size != size, 0)) tx_miss(s, l, size);
    return &l->tx[0];
}

/* ... the same where the direction is read only */
static inline struct link_tx tx_peek(const struct sim *s, const struct linkdir *l, int32_t size)
{
    struct link_tx t;
    if (l->tx[0].size == size) return l->tx[0];
    if (l->tx[1].size == size) return l->tx[1];
    tx_calc(s, l, size, &t);
    return t;
}

/* Entry e's end, end clock and delivery clock given its serialisation time t: what
 * link_forward computes at acceptance (ns-2 LinkDelay::recv: the line is free at
 * clock_ + txt, the packet delivered at clock_ + (txt + delay_)). */
static inline int64_t e_end(const struct lentry *e, const struct link_tx *t)
{
    return e->start + t->ticks;
}
static inline double e_end_clk(const struct sim *s, const struct lentry *e, const struct link_tx *t)
{
    return s->int_clock ? sim_ticks_clk(s, e->start + t->ticks) : e->start_clk + t->clk;
}
static inline double e_deliver_clk(const struct sim *s, const struct lentry *e,
                                   const struct link_tx *t)
{
    return s->int_clock ? sim_ticks_clk(s, e->start + t->dticks) : e->start_clk + t->dclk;
}

int64_t lentry_end(const struct sim *s, const struct linkdir *l, const struct lentry *e)
{
    struct link_tx t = tx_peek(s, l, lentry_size(e));
    return e_end(e, &t);
}
double lentry_end_clk(const struct sim *s, const struct linkdir *l, const struct lentry *e)
{
    struct link_tx t = tx_peek(s, l, lentry_size(e));
    return e_end_clk(s, e, &t);
}
double lentry_deliver_clk(const struct sim *s, const struct linkdir *l, const struct lentry *e)
{
    struct link_tx t = tx_peek(s, l, lentry_size(e));
    return e_deliver_clk(s, e, &t);
}

static void set_at(struct sim *s, int ev, int64_t ticks, double clk, tc_time stamp, uint64_t seq)
{
    tc_time ns = ns_of(s, ticks);
    sched_set_sub(&s->sched, ev, ns, (int32_t)(ticks - ns * s->sched.div), clk, stamp, seq);
}

/* Did a line-free event at the current time, with ns-2 clock clk and scheduling key
 * (stamp, seq), run before the event now being processed? On an equal key it runs after (it
 * was scheduled right after the same packet's delivery). */
static int freed_before(const struct sim *s, double clk, tc_time stamp, uint64_t seq)
{
    return ev_tie_before(clk, stamp, seq, s->now_clk, s->cur_stamp, s->cur_seq);
}

/* Has entry e left the queue (begun serialisation) before the event now being processed? */
static int dequeued(const struct lentry *e, int64_t now)
{
    if (e->start != now) return e->start < now;
    return lentry_ready(e); /* queued ones are dequeued by their line-free event */
}

/* Stamps are whole ns: they only order events of one exact time and one ns-2 clock value. */
static inline __attribute__((always_inline)) void arm_delivery(struct sim *s, struct linkdir *l,
                                                               const struct lentry *e)
{
    const struct link_tx *t = tx_of(s, l, lentry_size(e));
    set_at(s, l->ev, e->start + t->dticks, e_deliver_clk(s, e, t), ns_of(s, e->start), e->seq);
}

/* Entry i waits for the line to free at the end of entry i-1's serialisation; the line-free
 * instant is keyed as ns-2 schedules it, with i-1's delivery (its key is final: i-1 is ready). */
static void set_free(struct sim *s, struct linkdir *l, uint32_t i)
{
    const struct lentry *prev = entry(l, i - 1), *e = entry(l, i);
    l->next_free = i;
    l->free_key.ticks = e->start; /* a queued entry starts at the previous one's end */
    l->free_key.clk = e->start_clk;
    l->free_key.stamp = ns_of(s, prev->start);
    l->free_key.seq = prev->seq;
}

/* The pending line-free instants are a binary min-heap of directions by free_key (s->pend[0]
 * is the earliest; keys are distinct, their seqs are): the event loop finds the next one in
 * O(1) and a change costs O(log n), however many links have packets waiting (a dumbbell of
 * 3,000 flows has hundreds). */
static int pend_less(const struct sim *s, int a, int b)
{
    return ev_before(&s->dirs[a].free_key, &s->dirs[b].free_key);
}
static void pend_place(struct sim *s, int i, int d)
{
    s->pend[i] = d;
    s->dirs[d].pend_pos = i;
}
static void pend_up(struct sim *s, int i)
{
    int d = s->pend[i];
    while (i > 0 && pend_less(s, d, s->pend[(i - 1) / 2])) {
        pend_place(s, i, s->pend[(i - 1) / 2]);
        i = (i - 1) / 2;
    }
    pend_place(s, i, d);
}
static void pend_down(struct sim *s, int i)
{
    int d = s->pend[i];
    for (;;) {
        int c = 2 * i + 1;
        if (c >= s->npend) break;
        if (c + 1 < s->npend && pend_less(s, s->pend[c + 1], s->pend[c])) c++;
        if (!pend_less(s, s->pend[c], d)) break;
        pend_place(s, i, s->pend[c]);
        i = c;
    }
    pend_place(s, i, d);
}

static void pend_free(struct sim *s, int d, uint32_t i)
{
    struct linkdir *l = &s->dirs[d];
    set_free(s, l, i);
    if (!l->free_pending) {
        l->free_pending = 1;
        pend_place(s, s->npend++, d);
        pend_up(s, s->npend - 1);
    }
}

int link_busy(const struct sim *s, const struct linkdir *l)
{
    if (l->tail == l->head) return 0;
    const struct lentry *last = entry(l, l->tail - 1);
    int64_t now = now_ticks(s);
    if (last->start > now || !lentry_ready(last)) return 1; /* still waiting: the line is busy */
    struct link_tx t = tx_peek(s, l, lentry_size(last));
    int64_t end = e_end(last, &t);
    return end > now || (end == now && !freed_before(s, e_end_clk(s, last, &t),
                                                     ns_of(s, last->start), last->seq));
}

int link_accept(struct sim *s, int d, int32_t pkt)
{
    const struct packet *p = &s->pool.pk[pkt];
    return link_forward(s, d, pkt, p->dst, p->size);
}

/* (p is only dereferenced off the DropTail fast path: drops, other disciplines, traces) */
int link_forward(struct sim *s, int d, int32_t pkt, int dst, int32_t size)
{
    struct linkdir *l = &s->dirs[d];
    struct packet *p = &s->pool.pk[pkt];
    l->arrivals++;
    if (s->hooks.queue) s->hooks.queue(s->hooks.ctx, s, '+', d, p);
    const int64_t now = now_ticks(s);
    while (l->wait != l->tail && dequeued(entry(l, l->wait), now))
        l->wait++;
    int waiting = (int)(l->tail - l->wait);
    /* the enqueue decision (net/queue.h); DropTail's is called directly, the fast path */
    int admit = l->q == &droptail_ops ? droptail_admits(waiting, l->limit)
                                      : l->q->admit(s, l, l->qst, p, waiting);
    if (!admit) {
        l->drops++;
        if (p->type == PKT_DATA) {
            l->data_drops++;
            s->flow_drops[p->flow]++;
        }
        if (s->hooks.queue) s->hooks.queue(s->hooks.ctx, s, 'd', d, p);
        if (s->hooks.drop) s->hooks.drop(s->hooks.ctx, s, d, p);
        pool_put(&s->pool, pkt);
        return 0;
    }
    if (l->tail - l->head == l->mask + 1 && grow(l) != 0) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        pool_put(&s->pool, pkt);
        return 0;
    }
    struct lentry e;
    e.start = now;
    e.start_clk = s->now_clk;
    int queued = 0;
    if (l->tail != l->head) {
        /* busy, or freeing exactly now but its line-free event comes after this arrival */
        if (l->tail_end > now ||
            (l->tail_end == now &&
             !freed_before(s, l->tail_end_clk, ns_of(s, entry(l, l->tail - 1)->start),
                           entry(l, l->tail - 1)->seq))) {
            queued = 1;
            e.start = l->tail_end;
            e.start_clk = l->tail_end_clk;
        }
    }
    /* (its end and clocks follow from start, start_clk and size: e_end, e_deliver_clk) */
    e.w = lentry_word(pkt, size, dst, !queued, queued);
    e.seq = queued ? 0 : s->sched.seq++;
    const struct link_tx *t = tx_of(s, l, size);
    l->tail_end = e_end(&e, t);
    l->tail_end_clk = e_end_clk(s, &e, t);
    if (queued && waiting + 1 > l->max_waiting) l->max_waiting = waiting + 1;
    int was_empty = l->tail == l->head;
    *entry(l, l->tail) = e;
    l->tail++;
    if (was_empty) arm_delivery(s, l, &e);
    if (queued && !l->free_pending) pend_free(s, d, l->tail - 1);
    if (!queued) {
        if (l->q->dequeued) l->q->dequeued(s, l, l->qst, p, entry(l, l->tail - 1));
        if (s->hooks.queue) s->hooks.queue(s->hooks.ctx, s, '-', d, p);
    }
    return 1;
}

void link_free_line(struct sim *s, int d)
{
    struct linkdir *l = &s->dirs[d];
    uint32_t i = l->next_free;
    struct lentry *e = entry(l, i);
    e->w |= 2;               /* ready */
    e->seq = s->sched.seq++; /* its delivery is scheduled now, as ns-2 does */
    if (i == l->head)        /* a zero-delay line: the previous packet is already delivered */
        arm_delivery(s, l, e);
    if (i + 1 != l->tail && lentry_queued(entry(l, i + 1))) {
        set_free(s, l, i + 1); /* a later key: it moves down the heap */
        pend_down(s, l->pend_pos);
    } else {
        l->free_pending = 0;
        int pos = l->pend_pos, last = s->pend[--s->npend];
        if (pos < s->npend) {
            pend_place(s, pos, last);
            pend_up(s, pos);
            pend_down(s, s->dirs[last].pend_pos);
        }
    }
    if (l->q->dequeued) l->q->dequeued(s, l, l->qst, &s->pool.pk[lentry_pkt(e)], e);
    if (s->hooks.queue) s->hooks.queue(s->hooks.ctx, s, '-', d, &s->pool.pk[lentry_pkt(e)]);
}

int32_t link_deliver(struct sim *s, int d, int *dst, int32_t *size)
{
    struct linkdir *l = &s->dirs[d];
    const struct lentry *h = entry(l, l->head);
    int32_t pkt = lentry_pkt(h);
    *dst = lentry_dst(h);
    *size = lentry_size(h);
    l->head++;
    l->departures++;
    if (l->wait - l->head > l->tail - l->head) /* wait fell behind head */
        l->wait = l->head;
    if (l->head != l->tail) {
        const struct lentry *next = entry(l, l->head);
        if (lentry_ready(next)) arm_delivery(s, l, next);
        /* Fetch ahead what the next delivery reads (the entry after, and the packet if it is
         * for an agent here): written long ago, at 3,000 flows they are out of the caches. */
        __builtin_prefetch(entry(l, l->head + 1));
        if (lentry_dst(next) == l->to) __builtin_prefetch(&s->pool.pk[lentry_pkt(next)]);
    }
    if (s->hooks.queue) s->hooks.queue(s->hooks.ctx, s, 'r', d, &s->pool.pk[pkt]);
    return pkt;
}

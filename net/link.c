/* link.c: drop-tail queue + line, as one ring of accepted packets (diagram in link.h).
 *
 * Matches ns-2.35's SimpleLink = Queue/DropTail -> LinkDelay: the queue drops an arrival when
 * (packets waiting + 1) >= limit_ (DropTail::enque; the packet on the wire is held by LinkDelay
 * and not counted), the line serialises for 8*size/bandwidth_ and delivers delay_ later. */
#include "net/link.h"

#include <stdlib.h>
#include <string.h>

#include "core/sim.h"

int link_init(struct linkdir *l, int from, int to, int64_t rate, tc_time delay, int limit)
{
    memset(l, 0, sizeof *l);
    l->from = from;
    l->to = to;
    l->rate_bps = rate;
    l->delay = delay;
    l->limit = limit;
    l->delay_clk = tc_to_s(delay);
    l->mask = 63;
    l->ring = malloc(sizeof *l->ring * (l->mask + 1));
    return l->ring ? 0 : -1;
}

void link_free(struct linkdir *l)
{
    free(l->ring);
    l->ring = NULL;
}

int link_clone(struct linkdir *d, const struct linkdir *s)
{
    *d = *s;
    d->ring = malloc(sizeof *d->ring * (s->mask + 1));
    if (!d->ring)
        return -1;
    memcpy(d->ring, s->ring, sizeof *d->ring * (s->mask + 1));
    return 0;
}

static int grow(struct linkdir *l)
{
    uint32_t cap = l->mask + 1, ncap = cap * 2;
    struct lentry *r = malloc(sizeof *r * ncap);
    if (!r)
        return -1;
    for (uint32_t i = l->head; i != l->tail; i++)
        r[i & (ncap - 1)] = l->ring[i & l->mask];
    free(l->ring);
    l->ring = r;
    l->mask = ncap - 1;
    return 0;
}

/* Did a line-free event at the current time, with ns-2 clock clk and scheduling key
 * (stamp, seq), run before the event now being processed? ns-2 schedules a packet's line-free
 * event right after its delivery, so on an equal key it sorts after. */
static int freed_before(const struct sim *s, double clk, tc_time stamp, uint64_t seq)
{
    if (clk != s->now_clk)
        return clk < s->now_clk;
    if (stamp != s->cur_stamp)
        return stamp < s->cur_stamp;
    return seq < s->cur_seq;
}

/* Has entry e left the queue (begun serialisation) before the event now being processed?
 * Entries whose start is in the past have; for start == now it depends on which of "the
 * previous packet's line-free event" and the current event ns-2 would have run first. */
static int dequeued(const struct sim *s, const struct lentry *e)
{
    if (e->start != s->now)
        return e->start < s->now;
    if (!e->queued)
        return 1; /* it started on arrival, i.e. by an event processed already */
    return freed_before(s, e->start_clk, e->dq_stamp, e->dq_seq);
}

int link_accept(struct sim *s, int d, int32_t pkt)
{
    struct linkdir *l = &s->dirs[d];
    struct packet *p = &s->pool.pk[pkt];
    l->arrivals++;
    if (s->hooks.queue)
        s->hooks.queue(s->hooks.ctx, s, '+', d, p);
    while (l->wait != l->tail && dequeued(s, &l->ring[l->wait & l->mask]))
        l->wait++;
    int waiting = (int)(l->tail - l->wait);
    if (waiting + 1 >= l->limit) {
        l->drops++;
        if (p->type == PKT_DATA) {
            l->data_drops++;
            s->tcp[p->flow].drops++;
        }
        if (s->hooks.queue)
            s->hooks.queue(s->hooks.ctx, s, 'd', d, p);
        if (s->hooks.drop)
            s->hooks.drop(s->hooks.ctx, s, d, p);
        pool_put(&s->pool, pkt);
        return 0;
    }
    if (l->tail - l->head == l->mask + 1 && grow(l) != 0) {
        pool_put(&s->pool, pkt); /* out of memory: behave as a drop, without pretending */
        l->drops++;
        return 0;
    }
    struct lentry e;
    e.pkt = pkt;
    e.queued = 0;
    e.dq_stamp = 0;
    e.dq_seq = 0;
    e.start = s->now;
    e.start_clk = s->now_clk;
    if (l->tail != l->head) {
        const struct lentry *last = &l->ring[(l->tail - 1) & l->mask];
        /* busy, or freeing exactly now but the line-free event has not run yet */
        int line_busy = last->end > s->now ||
                        (last->end == s->now &&
                         !freed_before(s, last->end_clk, last->start, last->seq));
        if (line_busy) {
            e.queued = 1;
            e.start = last->end;
            e.start_clk = last->end_clk;
            e.dq_stamp = last->start;
            e.dq_seq = last->seq;
        }
    }
    if (p->size != l->tx_size) {
        l->tx_size = p->size;
        l->tx_clk = 8. * p->size / (double)l->rate_bps;
    }
    if (!e.queued) { /* a new busy period starts exactly now */
        l->end_ns = e.start;
        l->end_rem = 0;
    }
    int64_t num = l->end_rem + (int64_t)p->size * 8 * 1000000000; /* ns * rate */
    l->end_ns += num / l->rate_bps;
    l->end_rem = num % l->rate_bps;
    e.end = l->end_ns + (2 * l->end_rem >= l->rate_bps);
    /* ns-2 LinkDelay::recv: deliver at clock_ + (txt + delay_), line free at clock_ + txt */
    e.end_clk = e.start_clk + l->tx_clk;
    e.deliver_clk = e.start_clk + (l->tx_clk + l->delay_clk);
    e.seq = s->sched.seq++;
    int was_empty = l->tail == l->head;
    l->ring[l->tail & l->mask] = e;
    l->tail++;
    if (e.queued && waiting + 1 > l->max_waiting)
        l->max_waiting = waiting + 1;
    if (was_empty)
        sched_set(&s->sched, l->ev, e.end + l->delay, e.deliver_clk, e.start, e.seq);
    if (s->hooks.queue) {
        if (!e.queued) {
            s->hooks.queue(s->hooks.ctx, s, '-', d, p);
            if (!sched_pending(&s->sched, l->ev_deq))
                l->deq_trace = l->tail;
        } else if (!sched_pending(&s->sched, l->ev_deq)) {
            l->deq_trace = l->tail - 1;
            sched_set(&s->sched, l->ev_deq, e.start, e.start_clk, e.dq_stamp, e.dq_seq);
        }
    }
    return 1;
}

void link_deliver(struct sim *s, int d)
{
    struct linkdir *l = &s->dirs[d];
    const struct lentry *e = &l->ring[l->head & l->mask];
    int32_t pkt = e->pkt;
    l->head++;
    if (l->wait - l->head > l->tail - l->head) /* wait fell behind head */
        l->wait = l->head;
    l->departures++;
    if (l->head != l->tail) {
        const struct lentry *n = &l->ring[l->head & l->mask];
        sched_set(&s->sched, l->ev, n->end + l->delay, n->deliver_clk, n->start, n->seq);
    }
    if (s->hooks.queue)
        s->hooks.queue(s->hooks.ctx, s, 'r', d, &s->pool.pk[pkt]);
    sim_node_recv(s, l->to, pkt);
}

void link_deq_trace(struct sim *s, int d)
{
    struct linkdir *l = &s->dirs[d];
    const struct lentry *e = &l->ring[l->deq_trace & l->mask];
    s->hooks.queue(s->hooks.ctx, s, '-', d, &s->pool.pk[e->pkt]);
    l->deq_trace++;
    while (l->deq_trace != l->tail && !l->ring[l->deq_trace & l->mask].queued)
        l->deq_trace++;
    if (l->deq_trace != l->tail) {
        const struct lentry *n = &l->ring[l->deq_trace & l->mask];
        sched_set(&s->sched, l->ev_deq, n->start, n->start_clk, n->dq_stamp, n->dq_seq);
    }
}

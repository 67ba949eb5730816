/* state.c: canonical relative serialisation of a simulation (see state.h). One walk over the
 * state runs twice: first collecting every scheduler seq and every (time, ns-2 clock) pair, then
 * emitting the fields with those values replaced by their dense rank. */
#include "core/state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/sim.h"

enum { COLLECT, EMIT };

struct walk {
    struct state_buf *b;
    int mode;
    tc_time now;     /* ns: every event with time <= now has run */
    int64_t div;     /* ticks per ns (struct sched) */
    int64_t horizon; /* (now + 1) * div: the first tick still ahead */
};

static int grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap) return 0;
    size_t c = *cap ? *cap : 256;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, c * size);
    if (!q) return -1;
    *p = q;
    *cap = c;
    return 0;
}

static void put(struct walk *w, uint64_t v)
{
    struct state_buf *b = w->b;
    if (w->mode != EMIT || b->oom) return;
    if (grow((void **)&b->v, &b->cap, b->n + 1, sizeof *b->v)) {
        b->oom = 1;
        return;
    }
    b->v[b->n++] = v;
}

static void put_i(struct walk *w, int64_t v)
{
    put(w, (uint64_t)v);
}
static void put_rel(struct walk *w, tc_time t)
{
    put_i(w, t - w->now);
}
static void put_d(struct walk *w, double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    put(w, u);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

static int cmp_tc(const void *a, const void *b)
{
    const struct state_tc *x = a, *y = b;
    if (x->t != y->t) return (x->t > y->t) - (x->t < y->t);
    return (x->clk > y->clk) - (x->clk < y->clk);
}

/* A scheduler seq: compared only for order, so its rank among all seqs held. */
static void key_seq(struct walk *w, uint64_t seq)
{
    struct state_buf *b = w->b;
    if (w->mode == COLLECT) {
        if (grow((void **)&b->seqs, &b->seqcap, b->nseq + 1, sizeof *b->seqs)) {
            b->oom = 1;
            return;
        }
        b->seqs[b->nseq++] = seq;
        return;
    }
    uint64_t *hit = bsearch(&seq, b->seqs, b->nseq, sizeof *b->seqs, cmp_u64);
    put(w, hit ? (uint64_t)(hit - b->seqs) : UINT64_MAX);
}

/* An instant in ticks: t - now (in ticks), and the rank of (t, clk), which keeps the order
 * of equal-t clocks. */
static void key_tc(struct walk *w, int64_t t, double clk)
{
    struct state_buf *b = w->b;
    struct state_tc k = {t, clk};
    if (w->mode == COLLECT) {
        if (grow((void **)&b->tcs, &b->tccap, b->ntc + 1, sizeof *b->tcs)) {
            b->oom = 1;
            return;
        }
        b->tcs[b->ntc++] = k;
        return;
    }
    struct state_tc *hit = bsearch(&k, b->tcs, b->ntc, sizeof *b->tcs, cmp_tc);
    put_i(w, t - w->now * w->div);
    put(w, hit ? (uint64_t)(hit - b->tcs) : UINT64_MAX);
}

static void walk_tcp(struct walk *w, const struct sim *s, const struct tcp *t)
{
    int32_t base = t->highest_ack;
    tc_time tick = tc_from_s(t->p.tcpTick_);
    put_i(w, t->started);
    put_i(w, t->curseq >= TCP_MAXSEQ ? INT64_MIN : (int64_t)t->curseq - base);
    put_i(w, t->t_seqno - base);
    put_i(w, t->last_ack - base);
    put_i(w, t->maxseq - base);
    put_i(w, t->recover - base);
    put_i(w, t->dupacks);
    put_i(w, t->dupwnd);
    put_d(w, t->cwnd);
    put_i(w, t->ssthresh);
    put_d(w, t->wnd_init);
    put_i(w, t->p.windowInitOption_);
    put_i(w, t->first_decrease);
    put_i(w, t->last_cwnd_action);
    put_i(w, t->rtt_active);
    put_i(w, t->rtt_seq - base);
    if (t->rtt_active) /* age of the timed send on the ns-2 clock (ns): only differences of it
                          and the tick phase below are ever read */
        put_i(w, llround((s->now_clk - t->rtt_ts) * 1e9));
    put_i(w, t->t_srtt);
    put_i(w, t->t_rttvar);
    put_i(w, t->t_backoff);
    put_d(w, t->t_rtxcur);
    put_i(w, tick > 0 ? w->now % tick : 0); /* phase of the RTT sampling clock */
    put_i(w, t->rtx_armed);
    if (t->rtx_armed) {
        key_tc(w, t->rtx_time * w->div + t->rtx_sub, t->rtx_clk);
        put_rel(w, t->rtx_stamp);
        key_seq(w, t->rtx_seq);
    }
}

static void walk_sink(struct walk *w, const struct sink *k, int32_t base)
{
    put_i(w, k->next - base);
    put_i(w, k->maxseen - base);
    for (int32_t i = k->next; i <= k->maxseen; i++)
        put_i(w, k->seen[(uint32_t)i & k->mask]);
}

static void walk_packet(struct walk *w, const struct sim *s, const struct packet *p)
{
    put_i(w, p->type);
    put_i(w, p->flow);
    put_i(w, p->size);
    put_i(w, p->src);
    put_i(w, p->dst);
    put_i(w, p->seqno - s->tcp[p->flow].highest_ack);
}

static void walk_link(struct walk *w, const struct sim *s, const struct linkdir *l)
{
    put_i(w, (int64_t)(l->tail - l->head));
    for (uint32_t i = l->head; i != l->tail; i++) {
        const struct lentry *e = &l->ring[i & l->mask];
        /* not ready: still queued, dequeued later by the line-free event at its start */
        put_i(w, e->ready);
        put_i(w, e->queued);
        if (!e->ready) key_tc(w, e->start, e->start_clk);
        /* an end still ahead is read: the last entry's by the next arrival, any entry's when
         * the line-free event for its successor is armed */
        if (e->end >= w->horizon) key_tc(w, e->end, e->end_clk);
        key_tc(w, e->end + l->delay * w->div, e->deliver_clk);
        put_i(w, e->start - w->now * w->div); /* the delivery's (and line-free) stamp */
        if (e->ready) key_seq(w, e->seq);
        walk_packet(w, s, &s->pool.pk[e->pkt]);
    }
    if (sched_pending(&s->sched, l->ev_free)) put_i(w, (int64_t)(l->next_free - l->head));
}

/* The retransmission timer's heap entry is left out: its true key is the sender's rtx_* fields
 * (walk_tcp), and the entry is never later than that key (set_rtx_timer moves it earlier
 * only), so when it fires early it merely re-arms itself with the true key, taking no seq, and
 * when the timer is off it fires as a no-op. Either way the dynamics are those of the rtx_*
 * fields alone. */
static void walk_events(struct walk *w, const struct sim *s)
{
    for (int id = 0; id < s->sched.nev; id++) {
        const struct event *e = &s->sched.ev[id];
        if (id == s->ev_end || e->kind == EV_RTX)
            continue; /* the end of the run is not part of the dynamics; see below for RTX */
        int pending = e->pos >= 0;
        put_i(w, pending);
        if (pending) {
            key_tc(w, e->time * w->div + e->sub, e->clk);
            put_rel(w, e->stamp);
            key_seq(w, e->seq);
        }
    }
}

static void walk(struct walk *w, const struct sim *s)
{
    put_i(w, s->nflows);
    put_i(w, s->ndirs);
    for (int f = 0; f < s->nflows; f++) {
        walk_tcp(w, s, &s->tcp[f]);
        walk_sink(w, &s->sink[f], s->tcp[f].highest_ack);
    }
    for (int d = 0; d < s->ndirs; d++)
        walk_link(w, s, &s->dirs[d]);
    walk_events(w, s);
}

static size_t uniq_u64(uint64_t *a, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (k == 0 || a[i] != a[k - 1]) a[k++] = a[i];
    return k;
}

static size_t uniq_tc(struct state_tc *a, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (k == 0 || cmp_tc(&a[i], &a[k - 1]) != 0) a[k++] = a[i];
    return k;
}

void state_buf_init(struct state_buf *b)
{
    memset(b, 0, sizeof *b);
}

void state_buf_free(struct state_buf *b)
{
    free(b->v);
    free(b->seqs);
    free(b->tcs);
    memset(b, 0, sizeof *b);
}

int state_serialize(const struct sim *s, struct state_buf *b)
{
    b->n = b->nseq = b->ntc = 0;
    b->oom = 0;
    int64_t div = s->sched.div > 0 ? s->sched.div : 1;
    struct walk w = {b, COLLECT, s->now, div, (s->now + 1) * div};
    walk(&w, s);
    qsort(b->seqs, b->nseq, sizeof *b->seqs, cmp_u64);
    b->nseq = uniq_u64(b->seqs, b->nseq);
    qsort(b->tcs, b->ntc, sizeof *b->tcs, cmp_tc);
    b->ntc = uniq_tc(b->tcs, b->ntc);
    w.mode = EMIT;
    walk(&w, s);
    return b->oom ? -1 : 0;
}

uint64_t state_hash(const struct state_buf *b)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < b->n; i++) {
        uint64_t v = b->v[i];
        for (int k = 0; k < 8; k++) {
            h ^= (v >> (8 * k)) & 0xff;
            h *= 0x100000001b3ULL;
        }
    }
    return h;
}

int state_equal(const struct state_buf *a, const struct state_buf *b)
{
    return a->n == b->n && (a->n == 0 || memcmp(a->v, b->v, a->n * sizeof *a->v) == 0);
}

int state_copy(struct state_buf *d, const struct state_buf *s)
{
    if (grow((void **)&d->v, &d->cap, s->n ? s->n : 1, sizeof *d->v)) return -1;
    if (s->n) memcpy(d->v, s->v, s->n * sizeof *s->v);
    d->n = s->n;
    return 0;
}

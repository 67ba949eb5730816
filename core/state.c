/* state.c: the machinery of the canonical relative serialisation (see state.h). One walk over
 * the state runs twice: first collecting every scheduler seq and every (time, ns-2 clock) pair,
 * then emitting the fields with those values replaced by their dense rank. What is walked is the
 * engine's (engine/state.c) and each agent's and queue's own (their ops tables' walk). */
#include "core/state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { COLLECT, EMIT };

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

static void put(struct state_walk *w, uint64_t v)
{
    struct state_buf *b = w->b;
    if (w->mode != EMIT || b->oom) return;
    if (grow((void **)&b->v, &b->cap, b->n + 1, sizeof *b->v)) {
        b->oom = 1;
        return;
    }
    b->v[b->n++] = v;
}

void state_put_i(struct state_walk *w, int64_t v)
{
    put(w, (uint64_t)v);
}
void state_put_rel(struct state_walk *w, tc_time t)
{
    state_put_i(w, t - w->now);
}
void state_put_d(struct state_walk *w, double d)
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
void state_key_seq(struct state_walk *w, uint64_t seq)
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
void state_key_tc(struct state_walk *w, int64_t t, double clk)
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
    state_put_i(w, t - w->now * w->div);
    put(w, hit ? (uint64_t)(hit - b->tcs) : UINT64_MAX);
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

int state_run(struct state_buf *b, tc_time now, int64_t div,
              void (*walk)(struct state_walk *w, const void *ctx), const void *ctx)
{
    b->n = b->nseq = b->ntc = 0;
    b->oom = 0;
    if (div < 1) div = 1;
    struct state_walk w = {b, COLLECT, now, div, (now + 1) * div};
    walk(&w, ctx);
    qsort(b->seqs, b->nseq, sizeof *b->seqs, cmp_u64);
    b->nseq = uniq_u64(b->seqs, b->nseq);
    qsort(b->tcs, b->ntc, sizeof *b->tcs, cmp_tc);
    b->ntc = uniq_tc(b->tcs, b->ntc);
    w.mode = EMIT;
    walk(&w, ctx);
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

/* chaos_sim.c: the loss recorder, instant stepping and perturbations (chaos.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos.h"

void chaos_rec_init(struct chaos_rec *r, int nflows)
{
    memset(r, 0, sizeof *r);
    r->nflows = nflows;
}

void chaos_rec_free(struct chaos_rec *r)
{
    free(r->t);
    free(r->flow);
    free(r->dir);
    free(r->seqno);
    free(r->w);
    memset(r, 0, sizeof *r);
}

static int rec_grow(struct chaos_rec *r, size_t need)
{
    if (need <= r->cap) return 0;
    size_t c = r->cap ? r->cap * 2 : 1024;
    while (c < need)
        c *= 2;
    tc_time *t = realloc(r->t, c * sizeof *t);
    if (t) r->t = t;
    int32_t *f = realloc(r->flow, c * sizeof *f);
    if (f) r->flow = f;
    int32_t *dd = realloc(r->dir, c * sizeof *dd);
    if (dd) r->dir = dd;
    int32_t *q = realloc(r->seqno, c * sizeof *q);
    if (q) r->seqno = q;
    double *w = realloc(r->w, c * (size_t)r->nflows * sizeof *w);
    if (w) r->w = w;
    if (!t || !f || !dd || !q || !w) return -1;
    r->cap = c;
    return 0;
}

double *chaos_rec_add(struct chaos_rec *r, tc_time t, int flow, int dir, long seqno)
{
    if (r->oom) return NULL;
    if (rec_grow(r, r->n + 1) != 0) {
        r->oom = 1;
        return NULL;
    }
    r->t[r->n] = t;
    r->flow[r->n] = flow;
    r->dir[r->n] = dir;
    r->seqno[r->n] = (int32_t)seqno;
    return r->w + r->n++ * (size_t)r->nflows;
}

void chaos_rec_push(struct chaos_rec *r, tc_time t, int flow, int dir, long seqno, const double *w)
{
    double *row = chaos_rec_add(r, t, flow, dir, seqno);
    if (row) memcpy(row, w, (size_t)r->nflows * sizeof *w);
}

static void on_drop(void *ctx, const struct sim *s, int d, const struct packet *p)
{
    struct chaos_rec *r = ctx;
    if (p->type != PKT_DATA) return;
    double *w = chaos_rec_add(r, s->now, p->flow, d, p->seqno);
    for (int f = 0; w && f < r->nflows; f++)
        w[f] = sim_cwnd(s, f);
}

void chaos_rec_attach(struct chaos_rec *r, struct sim *s)
{
    memset(&s->hooks, 0, sizeof s->hooks);
    s->hooks.ctx = r;
    s->hooks.drop = on_drop;
}

int chaos_rec_copy(struct chaos_rec *d, const struct chaos_rec *s)
{
    chaos_rec_init(d, s->nflows);
    if (s->n == 0) return 0;
    if (rec_grow(d, s->n) != 0) return -1;
    memcpy(d->t, s->t, s->n * sizeof *s->t);
    memcpy(d->flow, s->flow, s->n * sizeof *s->flow);
    memcpy(d->dir, s->dir, s->n * sizeof *s->dir);
    memcpy(d->seqno, s->seqno, s->n * sizeof *s->seqno);
    memcpy(d->w, s->w, s->n * (size_t)s->nflows * sizeof *s->w);
    d->n = s->n;
    return 0;
}

int chaos_step(struct sim *s)
{
    const struct event *top = sched_top(&s->sched);
    if (s->stopped || !top) return 1;
    return sim_run(s, top->time);
}

int chaos_next_loss(struct sim *s, const struct chaos_rec *r, tc_time until)
{
    size_t n0 = r->n;
    for (;;) {
        const struct event *top = sched_top(&s->sched);
        if (s->stopped || !top || top->time > until) return 1;
        if (sim_run(s, top->time)) return 1;
        if (r->n > n0) return 0;
    }
}

void chaos_perturb(struct sim *s, const double *dw)
{
    for (int f = 0; f < s->nflows; f++)
        if (dw[f] != 0) sim_set_cwnd(s, f, sim_cwnd(s, f) + dw[f]);
}

double chaos_distance(const struct sim *a, const struct sim *b, double *d)
{
    double sum = 0;
    for (int f = 0; f < a->nflows; f++) {
        double x = sim_cwnd(b, f) - sim_cwnd(a, f);
        if (d) d[f] = x;
        sum += x * x;
    }
    return sqrt(sum);
}

uint64_t chaos_halvings(const struct sim *s, int f)
{
    struct agent_stats st;
    sim_flow_stats(s, f, &st);
    return st.fast_retransmits + st.timeouts;
}

/* model.c: model state, the windows as a pure function of the current integration node, and
 * the accounting that closes a segment between nodes. Nodes sit every `macro` slots after each
 * discrete event; a slot's windows are one Runge-Kutta step from its node. Whether or not the
 * slots in between are visited, every value is the same function of the same node: that is
 * what makes the fast path exact rather than approximately equal. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/fluid.h"
#include "model/model_impl.h"

/* The model's block: every per-flow array (n entries each) at a 64-byte boundary, the names
 * last. With base NULL it only measures. The same n and names give the same layout, so a
 * copy is this layout on a new block plus one memcpy. */
static size_t carve(struct model *m, char *base)
{
    size_t n = (size_t)m->su.n, off = 0;
#define CARVE(ptr, count)                                                                          \
    do {                                                                                           \
        if (base) (ptr) = (void *)(base + off);                                                    \
        off += ((count) * sizeof *(ptr) + 63) & ~(size_t)63;                                       \
    } while (0)
    struct model_setup *su = &m->su;
    struct model_ws *ws = &m->ws;
    CARVE(su->D, n);
    CARVE(su->loop_ns, n);
    CARVE(su->phase, n);
    CARVE(su->rank, n);
    CARVE(su->start, n);
    CARVE(su->stop, n);
    CARVE(m->wn, n);
    CARVE(m->seg, n);
    CARVE(m->cub, n);
    CARVE(m->f, n);
    CARVE(m->d, n);
    CARVE(m->by_rank, n);
    for (int k = 0; k < 3; k++)
        CARVE(m->recip[k], n);
    for (int k = 0; k < 2; k++) {
        CARVE(m->memo[k].md, n);
        CARVE(m->memo[k].w, n);
        CARVE(m->memo[k].dw, n);
    }
    CARVE(m->fst, n);
    double **dbl[] = {&ws->b_w1,  &ws->b_d0,   &ws->b_d1,    &ws->node_w,   &ws->fin_w,
                      &ws->pw,    &ws->pwnew,  &ws->x,       &ws->k1,       &ws->k2,
                      &ws->k3,    &ws->k4,     &ws->y,       &ws->smp_w,    &ws->test_w,
                      &ws->run_w, &ws->slot_w, &ws->slot_w1, &ws->slot_pre, &ws->sl_wnew};
    for (size_t k = 0; k < sizeof dbl / sizeof *dbl; k++)
        CARVE(*dbl[k], n);
    CARVE(ws->sl_a, n);
    CARVE(ws->z_a, n);
    CARVE(ws->z_b, n);
    CARVE(ws->sl_drops, n);
    CARVE(ws->z_md, n);
    CARVE(ws->z_band, n);
    CARVE(su->node, su->names);
#undef CARVE
    return off;
}

double model_estimate(int n)
{
    struct model m = {.su = {.n = n > 0 ? n : 0, .names = 0}};
    /* setup block + model block (8 and 64-byte rounding: at most 64 bytes per array more) */
    return (double)sizeof m + 2.0 * (double)carve(&m, NULL) + 4096.0;
}

/* the names' pointers into the block, at the offsets they have in the source */
static void rebase_names(struct model *m, const struct model_setup *src)
{
    char *node = m->su.node;
    m->su.to = node + (src->to - src->node);
    m->su.link = node + (src->link - src->node);
}

int model_init(struct model *m, const struct model_setup *su, const struct model_params *p)
{
    memset(m, 0, sizeof *m);
    m->su = *su;
    m->p = *p;
    m->su.mem = NULL; /* the caller's: the model has its own copy of every array */
    size_t bytes = carve(m, NULL);
    if (!(m->mem = calloc(1, bytes))) {
        memset(m, 0, sizeof *m);
        return -1;
    }
    m->mem_bytes = bytes;
    carve(m, m->mem);
    size_t n = (size_t)su->n;
    memcpy(m->su.D, su->D, n * sizeof *su->D);
    memcpy(m->su.loop_ns, su->loop_ns, n * sizeof *su->loop_ns);
    memcpy(m->su.phase, su->phase, n * sizeof *su->phase);
    memcpy(m->su.rank, su->rank, n * sizeof *su->rank);
    memcpy(m->su.start, su->start, n * sizeof *su->start);
    memcpy(m->su.stop, su->stop, n * sizeof *su->stop);
    memcpy(m->su.node, su->node, su->names);
    rebase_names(m, su);
    for (int i = 0; i < su->n; i++)
        m->by_rank[su->rank[i]] = i;
    m->level[0] = 0;
    m->level[1] = su->B - p->overflow;
    m->level[2] = su->B;
    for (int i = 0; i < su->n; i++) {
        struct model_flow *f = &m->f[i];
        f->mode = m->seg[i] = MF_OFF;
        f->notify = f->leave = f->timeout = f->last_timeout = -1;
        f->backoff = 1;
        m->wn[i] = 0;
        m->d[i] = su->D[i] / su->tau;
        for (int k = 0; k < 3; k++)
            m->recip[k][i] = 1 / (m->d[i] + m->level[k]);
    }
    model_node(m);
    model_schedule(m);
    return 0;
}

int model_copy(struct model *dst, const struct model *src)
{
    *dst = *src;
    if (!(dst->mem = malloc(src->mem_bytes))) {
        memset(dst, 0, sizeof *dst);
        return -1;
    }
    carve(dst, dst->mem);
    memcpy(dst->mem, src->mem, src->mem_bytes);
    rebase_names(dst, &src->su);
    return 0;
}

void model_free(struct model *m)
{
    free(m->mem);
    memset(m, 0, sizeof *m);
}

/* The memo's entry k holds f(w) under the current modes. */
static int memo_has(const struct model *m, int k, const double *w)
{
    const struct model_slope *s = &m->memo[k];
    if (!s->ok) return 0;
    for (int i = 0; i < m->su.n; i++)
        if (s->md[i] != m->f[i].mode || memcmp(&s->w[i], &w[i], sizeof w[i]) != 0) return 0;
    return 1;
}

static void memo_put(struct model *m, int k, const double *w, const double *dw, double b)
{
    struct model_slope *s = &m->memo[k];
    s->ok = 1;
    for (int i = 0; i < m->su.n; i++) {
        s->md[i] = m->f[i].mode;
        s->w[i] = w[i];
        s->dw[i] = dw[i];
    }
    s->b = b;
}

/* The node's cubic over h slots. Most nodes start where the last Runge-Kutta step ended (the
 * cubic's end reproduces the step's to the bit: 65% of them in paper-3tcp), and a node
 * shortened at a kink is built twice from the same windows: their first stage, f(wn) with
 * its Newton solve for the backlog, is the memo's, bit for bit the value it would compute. */
static void build(struct model *m, double h)
{
    double *w1 = m->ws.b_w1, *d0 = m->ws.b_d0, *d1 = m->ws.b_d1, b0;
    int k = memo_has(m, 0, m->wn) ? 0 : memo_has(m, 1, m->wn) ? 1 : -1;
    if (k >= 0) {
        memcpy(d0, m->memo[k].dw, (size_t)m->su.n * sizeof *d0);
        b0 = m->memo[k].b;
    } else {
        b0 = fluid_rhs_b(m, m->wn, d0);
    }
    if (k != 1) memo_put(m, 1, m->wn, d0, b0);
    fluid_step(m, m->wn, d0, b0, h * m->su.tau, w1); /* d0: its first stage, f(wn) */
    double b1 = fluid_rhs_b(m, w1, d1);
    memo_put(m, 0, w1, d1, b1);
    for (int i = 0; i < m->su.n; i++) {
        double a = d0[i] * m->su.tau, b = d1[i] * m->su.tau, dp = w1[i] - m->wn[i];
        double *c = m->cub[i].c;
        c[0] = m->wn[i];
        c[1] = a;
        c[2] = (3 * dp / h - 2 * a - b) / h;
        c[3] = (b + a - 2 * dp / h) / (h * h);
    }
}

/* The ODE's right-hand side has kinks where the queue starts to fill (b = 0) and where it is
 * full (b = B). A Runge-Kutta step or a cubic across a kink is only first-order accurate there,
 * so a node interval that crosses one ends at the first slot beyond it (bisection on the cubic:
 * the windows grow, so the test is monotone in the slot). */
void model_node(struct model *m)
{
    int64_t h = m->p.macro;
    /* slow start grows e-fold per RTT: keep a step to half of that (RK4's relative error per
     * step is then (1/2)^5/120 ~ 3e-4, a few thousandths of a packet over a slow start) */
    for (int i = 0; i < m->su.n; i++)
        if (m->f[i].mode == MF_SS) {
            int64_t hs = (int64_t)(0.5 * m->su.D[i] / m->su.tau);
            if (hs < 1) hs = 1;
            if (hs < h) h = hs;
        }
    build(m, (double)h);
    const double levels[2] = {0.0, m->su.B};
    double *w = m->ws.node_w;
    for (int k = 0; k < 2; k++) {
        if (fluid_at_least(m, m->wn, levels[k])) continue;
        model_windows(m, m->node + h, w);
        if (!fluid_at_least(m, w, levels[k])) continue;
        int64_t lo = 0, hi = h;
        while (hi - lo > 1) {
            int64_t mid = lo + (hi - lo) / 2;
            model_windows(m, m->node + mid, w);
            if (fluid_at_least(m, w, levels[k]))
                hi = mid;
            else
                lo = mid;
        }
        h = hi;
        build(m, (double)h);
        break;
    }
    m->span = h;
}

void model_windows(const struct model *m, int64_t s, double *w)
{
    double u = (double)(s - m->node);
    const struct model_cubic *cb = m->cub;
    for (int i = 0, n = m->su.n; i < n; i++) {
        const double *c = cb[i].c;
        w[i] = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
    }
}

void model_reanchor(struct model *m, int64_t s, const double *w, const double *wnew)
{
    double dt = (double)(s - m->node) * m->su.tau;
    for (int i = 0; i < m->su.n; i++) {
        struct model_flow *f = &m->f[i];
        enum model_mode md = m->seg[i];
        if (md != MF_OFF) {
            f->area += 0.5 * (m->wn[i] + w[i]) * dt;
            f->active_s += dt;
        }
        if (md == MF_SS || md == MF_CA)
            f->sent += (uint64_t)(model_attr_count(md, w[i]) - model_attr_count(md, m->wn[i]));
        m->stale |= wnew[i] != w[i] || md != f->mode;
        m->wn[i] = wnew[i];
        m->seg[i] = f->mode;
    }
    m->node = s;
    m->nodes++;
    model_node(m);
}

int64_t model_rtt_slots(const struct model *m, int i, const double *w)
{
    double r = fluid_rtt(m, i, fluid_backlog(m, w));
    int64_t k = (int64_t)llround(r / m->su.tau);
    return k > 0 ? k : 1;
}

void model_halve(struct model *m, int i, double *w)
{
    struct model_flow *f = &m->f[i];
    double h = m->su.precision_reduce ? w[i] / 2 : floor(w[i] / 2);
    if (h < 1) h = 1;
    f->ssthresh = h < 2 ? 2 : (int)h;
    w[i] = h;
    f->st.fast_retransmits++;
}

void model_finish(struct model *m)
{
    if (m->node >= m->su.end) return;
    double *w = m->ws.fin_w;
    model_windows(m, m->su.end, w);
    model_reanchor(m, m->su.end, w, w);
}

void model_stats(struct model *m, struct run_stats *st)
{
    memset(st, 0, sizeof *st);
    st->engine = "model";
    st->flows = m->fst;
    st->nflows = m->su.n;
    double dur = tc_to_s(m->su.end_ns);
    for (int i = 0; i < m->su.n; i++) {
        const struct model_flow *f = &m->f[i];
        struct flow_stats *s = &st->flows[i];
        *s = f->st;
        s->sent = f->sent;
        s->retransmits = f->st.drops;
        s->acked = f->sent > f->st.drops ? f->sent - f->st.drops : 0;
        s->mean_cwnd = f->active_s > 0 ? f->area / f->active_s : 0;
        s->throughput_bps = dur > 0 ? (double)s->acked * m->su.payload * 8 / dur : 0;
    }
    st->events = m->nodes + m->losses; /* the same with and without the fast path */
    struct queue_stats *q = &m->q;
    memset(q, 0, sizeof *q);
    q->link = m->su.link; /* not owned: model stats need no summary_release */
    q->limit = m->su.bn.B;
    for (int i = 0; i < m->su.n; i++)
        q->arrivals += st->flows[i].sent;
    q->drops = q->data_drops = m->losses;
    q->max_occupancy = m->p.queue ? (int)m->max_q : m->losses ? (int)m->su.B : 0;
    st->queues = q;
    st->nqueues = 1;
    st->losses = m->losses;
    st->sim_seconds =
        tc_to_s(m->n * m->su.tau_ns < m->su.end_ns ? m->n * m->su.tau_ns : m->su.end_ns);
    st->complete = m->n >= m->su.end;
}

void model_perturb(struct model *m, const double *dw)
{
    double *w = m->ws.pw, *wnew = m->ws.pwnew;
    int any = 0;
    model_windows(m, m->n, w);
    for (int i = 0; i < m->su.n; i++) {
        int on = m->f[i].mode != MF_OFF && dw[i] != 0;
        wnew[i] = on ? fmax(1, w[i] + dw[i]) : w[i];
        any |= on;
    }
    if (any) model_reanchor(m, m->n, w, wnew);
}

static int flow_same(const struct model_flow *a, const struct model_flow *b)
{
    return a->mode == b->mode && a->ssthresh == b->ssthresh && a->notify == b->notify &&
           a->first_drop == b->first_drop && a->leave == b->leave && a->timeout == b->timeout &&
           a->ep_drops == b->ep_drops && a->ep_timeout == b->ep_timeout &&
           a->started == b->started && a->last_timeout == b->last_timeout &&
           a->backoff == b->backoff;
}

int model_same_state(const struct model *a, const struct model *b)
{
    if (a->n != b->n || a->qon != b->qon || a->qlen != b->qlen || a->su.n != b->su.n) return 0;
    if (a->node != b->node || a->span != b->span) return 0;
    for (int i = 0; i < a->su.n; i++)
        if (a->wn[i] != b->wn[i] || a->seg[i] != b->seg[i] || !flow_same(&a->f[i], &b->f[i]))
            return 0;
    return 1;
}

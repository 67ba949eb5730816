/* model_zone.c: the common slot of the loss zone, done fast. Inside the zone with the discrete
 * queue running, a slot without drops, events, samples or slow-start exit only moves the queue by
 * (arrivals - 1). This loop does exactly what one_slot() would for such slots and hands back
 * the first slot that needs more (a drop or the end of the stretch), untouched. */
#include "model/model_impl.h"

/* A congestion-avoidance window's integer band [fl, fl + 1) and the count before it
 * (struct model_band): a window grows by a few thousandths of a packet per slot, so most slots
 * stay in the band, where model_attr_count() is base + (int64_t)((w - fl) * fl), the same
 * operations on the same values. A window below 1 (counted as 1) is left to
 * model_attr_count(). */
static inline int64_t count(enum model_mode md, double w, struct model_band *b)
{
    if (md == MF_CA && w >= b->fl && w < b->fl + 1) return b->base + (int64_t)((w - b->fl) * b->fl);
    if (md == MF_CA && w >= 1) {
        int64_t k = (int64_t)w;
        b->fl = (double)k;
        b->base = (k - 1) * (k + 2) / 2;
    }
    return model_attr_count(md, w);
}

int64_t model_zone_run(struct model *m, int64_t to)
{
    int n = m->su.n;
    int64_t s = m->n, q = m->qlen, B = (int64_t)m->su.B;
    int64_t *prev = m->ws.z_a, *cur = m->ws.z_b;
    enum model_mode *md = m->ws.z_md;
    struct model_band *band = m->ws.z_band;
    for (int i = 0; i < n; i++) {
        md[i] = m->f[i].mode;
        double u = (double)(s - m->node);
        const double *c = m->cub[i].c;
        double w = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
        band[i] = (struct model_band){0, 0}; /* [0, 1) counts 0, as model_attr_count() does */
        prev[i] = (md[i] == MF_CA || md[i] == MF_SS) ? count(md[i], w, &band[i]) : 0;
        if (md[i] == MF_SS && w >= m->f[i].ssthresh)
            return s; /* the exit is due in this very slot */
    }
    /* locals: the counts are int64_t stores the compiler cannot tell from m's own fields */
    const struct model_cubic *cb = m->cub;
    const struct model_flow *f = m->f;
    const int64_t node = m->node;
    int64_t max_q = m->max_q;
    uint64_t stepped = m->slots_stepped;
    for (; s < to; s++) {
        double u = (double)(s + 1 - node);
        int64_t total = 0;
        int ss_exit = 0;
        for (int i = 0; i < n; i++) {
            if (md[i] != MF_CA && md[i] != MF_SS) {
                cur[i] = 0;
                continue;
            }
            const double *c = cb[i].c;
            double w = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
            /* a slow-start exit at slot s + 1 is one_slot()'s: stop after this slot */
            ss_exit |= md[i] == MF_SS && w >= f[i].ssthresh;
            cur[i] = count(md[i], w, &band[i]);
            int64_t d = cur[i] - prev[i];
            total += d > 0 ? d : 0;
        }
        int64_t qd = q > 0 ? q - 1 : 0;
        if (total > B - qd) break; /* a drop: one_slot() does this slot */
        q = qd + total;
        if (q > max_q) max_q = q;
        int64_t *t = prev;
        prev = cur;
        cur = t;
        stepped++;
        if (ss_exit) {
            s++;
            break;
        }
    }
    m->max_q = max_q;
    m->slots_stepped = stepped;
    m->qlen = q;
    m->n = s;
    return s;
}

/* model_slot.c: one slot at the loss surface. One buffer space frees per slot (tau = P/C0);
 * when the buffer is full, more than one arriving packet means loss. The arrivals of the slot
 * are queued in winner order (the phase effect: whoever arrives first after the space frees
 * takes it), each flow's packets together; the first 1 + free ones get in, the rest drop.
 * With overflow = k the check starts k packets below full and `free` is the room left. */
#include <math.h>

#include "model/fluid.h"
#include "model/model_impl.h"

static tc_time drop_time(const struct model *m, int64_t n, int i)
{
    tc_time t = n * m->su.tau_ns;
    /* with the phase rule, losses happen at the flow's arrival phase (and so in time order) */
    if (m->p.winner == MW_PHASE) t += m->su.loop_ns[i] % m->su.tau_ns;
    return t;
}

int model_slot_losses(struct model *m, int64_t n, double *w0, const double *w1)
{
    const struct model_setup *su = &m->su;
    int64_t *a = m->ws.sl_a, total = 0;
    for (int i = 0; i < su->n; i++) {
        a[i] = model_attr_sends(m->f[i].mode, w0[i], w1[i]);
        total += a[i];
    }
    int64_t room;
    if (m->p.queue) {
        /* the zone's discrete queue starts from the fluid estimate; one packet leaves per slot */
        if (!m->qon) {
            double b = fluid_backlog(m, w0);
            m->qlen = (int64_t)floor(b < su->B ? b : su->B);
        }
        if (m->qlen > 0) m->qlen--;
        room = (int64_t)su->B - m->qlen;
        m->qlen += total < room ? total : room;
        if (m->qlen > m->max_q) m->max_q = m->qlen;
    } else {
        double b = m->p.overflow > 0 ? fluid_backlog(m, w0) : su->B;
        room = 1 + (b < su->B ? (int64_t)floor(su->B - b) : 0);
    }
    m->qon = 1; /* in the zone (one_slot tests it); the next slot need not test again */
    if (total <= room) return 0;
    const int *by_rank = m->by_rank;
    int *drops = m->ws.sl_drops;
    for (int r = 0; r < su->n; r++) {
        int i = by_rank[r];
        int64_t in = a[i] < room ? a[i] : room;
        room -= in;
        drops[i] = (int)(a[i] - in);
    }
    /* report every drop before any window reacts (losses.csv: windows before the reaction) */
    for (int r = 0; r < su->n; r++) {
        int i = by_rank[r];
        const struct model_flow *f = &m->f[i];
        long seq = (long)(f->sent + (uint64_t)(model_attr_count(f->mode, w0[i]) -
                                               model_attr_count(f->mode, m->wn[i])));
        for (int k = 0; k < drops[i]; k++) {
            m->losses++;
            if (m->hooks.loss)
                m->hooks.loss(m->hooks.ctx, drop_time(m, n, i), i,
                              seq + (long)(a[i] - drops[i]) + k, w0);
        }
    }
    double *wnew = m->ws.sl_wnew;
    int any = 0;
    for (int i = 0; i < su->n; i++)
        wnew[i] = w0[i];
    for (int r = 0; r < su->n; r++) {
        int i = by_rank[r];
        if (drops[i] && model_on_drops(m, n, i, drops[i], wnew)) {
            any = 1;
            if (m->hooks.change)
                m->hooks.change(m->hooks.ctx, drop_time(m, n, i), i, wnew[i], m->f[i].ssthresh);
        }
    }
    if (any) {
        model_reanchor(m, n, w0, wnew);
        for (int i = 0; i < su->n; i++)
            w0[i] = wnew[i];
    }
    return any;
}

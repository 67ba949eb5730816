/* model_run.c: the slot loop and its event-driven fast path. Plain stepping visits every slot.
 * The fast path looks at the stretch up to the next node: windows only grow between discrete
 * events, so if at its end the backlog is still below the loss zone (b < B - overflow) and no
 * slow-starting flow has reached ssthresh, then no slot before it can touch the loss surface,
 * and the path jumps straight to the next scheduled event or node. Skipped slots would have
 * changed nothing and every value is the same function of the same node, so both paths give
 * identical outputs (tests/test_model_fast.c). */
#include <string.h>

#include "model/fluid.h"
#include "model/model_impl.h"

static void samples(struct model *m, int64_t from, int64_t to)
{
    for (;;) {
        tc_time t = m->next_sample * m->sample_dt;
        int64_t s = t / m->su.tau_ns;
        if (t >= m->su.end_ns || s >= to) return;
        if (s >= from) {
            double *w = m->ws.smp_w;
            model_windows(m, s, w);
            m->hooks.sample(m->hooks.ctx, t, w);
        }
        m->next_sample++;
    }
}

/* Can anything continuous (loss zone, slow-start exit) happen before slot nxt? */
static int busy_before(const struct model *m, int64_t nxt)
{
    double *w = m->ws.test_w;
    model_windows(m, nxt, w);
    for (int i = 0; i < m->su.n; i++)
        if (m->f[i].mode == MF_SS && w[i] >= m->f[i].ssthresh) return 1;
    return fluid_at_least(m, w, m->su.B - m->p.overflow);
}

/* Slot s needs one_slot(): it is in the zone or a slow-starting flow exits there. Both tests
 * are monotone in s between events (windows grow), and so is their disjunction. */
static int attention_at(const struct model *m, int64_t s)
{
    double *w = m->ws.test_w;
    model_windows(m, s, w);
    for (int i = 0; i < m->su.n; i++)
        if (m->f[i].mode == MF_SS && w[i] >= m->f[i].ssthresh) return 1;
    return fluid_at_least(m, w, m->su.B - m->p.overflow);
}

static int has_ss(const struct model *m)
{
    for (int i = 0; i < m->su.n; i++)
        if (m->f[i].mode == MF_SS) return 1;
    return 0;
}

/* Slot n: samples, events, loss surface. Returns 1 if the node moved to n. */
static int one_slot(struct model *m, int64_t n)
{
    double *w = m->ws.slot_w, *w1 = m->ws.slot_w1;
    int moved = 0;
    if (m->sample_dt > 0 && m->hooks.sample) samples(m, n, n + 1);
    model_windows(m, n, w);
    if (model_next_event(m) == n || has_ss(m)) {
        double *pre = m->ws.slot_pre;
        memcpy(pre, w, (size_t)m->su.n * sizeof *pre);
        if (model_events(m, n, w)) {
            model_reanchor(m, n, pre, w);
            moved = 1;
        }
    }
    m->slots_stepped++;
    if (!m->qon || m->stale) {
        m->stale = 0;
        if (!fluid_at_least(m, w, m->su.B - m->p.overflow)) {
            m->qon = 0;
            return moved;
        }
    }
    model_windows(m, n + 1, w1);
    moved |= model_slot_losses(m, n, w, w1);
    return moved;
}

void model_run(struct model *m, int64_t until)
{
    if (until > m->su.end) until = m->su.end;
    while (m->n < until) {
        int64_t nxt = m->node + m->span;
        int64_t lim = nxt < until ? nxt : until;
        int moved = 0;
        if (m->p.fast && !busy_before(m, nxt)) {
            /* below the zone up to nxt: only a scheduled event can happen */
            int64_t e = model_next_event(m), to = e < lim ? e : lim;
            m->qon = 0;
            if (m->sample_dt > 0 && m->hooks.sample) samples(m, m->n, to);
            m->n = to;
            if (to == e && e < lim) {
                moved = one_slot(m, e);
                m->n++;
            }
        } else {
            /* Entering the zone (or a slow-start exit): the test is monotone in the slot, so
             * bisection finds the same first slot plain stepping would; the slots before it
             * only test the zone. */
            int64_t e = model_next_event(m), hi = e < lim ? e : lim;
            if (m->p.fast && !m->qon && hi > m->n && !attention_at(m, m->n)) {
                int64_t lo = m->n; /* zone_at(lo) false; first true slot in (lo, hi] */
                while (hi - lo > 1) {
                    int64_t mid = lo + (hi - lo) / 2;
                    if (attention_at(m, mid))
                        hi = mid;
                    else
                        lo = mid;
                }
                if (m->sample_dt > 0 && m->hooks.sample) samples(m, m->n, hi);
                m->n = hi;
            }
            while (m->n < lim && !moved) {
                if (m->qon && !m->stale && m->p.queue) {
                    int64_t e = model_next_event(m), to = e < lim ? e : lim;
                    if (m->sample_dt > 0 && m->hooks.sample) {
                        int64_t ss = m->next_sample * m->sample_dt / m->su.tau_ns;
                        to = ss < to ? ss : to;
                    }
                    if (model_zone_run(m, to) >= lim) break;
                }
                moved = one_slot(m, m->n);
                m->n++;
            }
        }
        if (!moved && m->n == nxt) {
            double *w = m->ws.run_w;
            model_windows(m, nxt, w);
            model_reanchor(m, nxt, w, w);
        }
    }
}

/* model_events.c: the discrete part of Reno the model keeps (docs/model.md, switches notify,
 * recovery, timeouts, slow_start): a drop is noticed about one RTT later; a single drop in a
 * window halves it, several (or too few packets left for three dupacks) end in a timeout after
 * fast recovery, the timer fires and the flow slow-starts from one packet. */
#include <math.h>

#include "model/fluid.h"
#include "model/model_impl.h"

static void changed(struct model *m, int64_t n, int i, const double *w)
{
    if (m->hooks.change) m->hooks.change(m->hooks.ctx, n * m->su.tau_ns, i, w[i], m->f[i].ssthresh);
}

int64_t model_next_event(const struct model *m)
{
    return m->next_ev;
}

void model_schedule(struct model *m)
{
    int64_t e = INT64_MAX;
    for (int i = 0; i < m->su.n; i++) {
        const struct model_flow *f = &m->f[i];
        int64_t c[] = {f->notify, f->leave, f->timeout,
                       f->mode == MF_OFF && !f->started ? m->su.start[i] : -1,
                       f->mode != MF_OFF ? m->su.stop[i] : -1};
        for (int k = 0; k < 5; k++)
            if (c[k] >= 0 && c[k] < e) e = c[k];
    }
    m->next_ev = e;
}

/* Reno's timer backs off (doubles) when the packet retransmitted at a timeout is lost again:
 * here, when the episode's first drop falls within one RTT of the flow's last timeout. */
static int64_t timer(struct model *m, int i, int64_t rtt)
{
    struct model_flow *f = &m->f[i];
    if (m->p.backoff && f->last_timeout >= 0 && f->first_drop - f->last_timeout <= rtt)
        f->backoff = f->backoff < 64 ? 2 * f->backoff : 64;
    else
        f->backoff = 1;
    return (int64_t)llround(m->p.rto * (double)rtt) * f->backoff;
}

static void notice(struct model *m, int64_t n, int i, double *w)
{
    struct model_flow *f = &m->f[i];
    int dup_ok = (int)floor(w[i]) - f->ep_drops >= m->su.numdupacks;
    int64_t rtt = model_rtt_slots(m, i, w);
    f->ep_timeout = m->p.timeouts && (f->ep_drops >= 2 || !dup_ok);
    f->notify = -1;
    f->ep_drops = 0;
    if (f->ep_timeout && !dup_ok) {
        f->mode = MF_STALL; /* no fast retransmit: just wait for the timer */
        f->timeout = n + timer(m, i, rtt);
        return;
    }
    model_halve(m, i, w);
    if (m->p.recovery || f->ep_timeout) {
        f->mode = MF_RECOVERY;
        f->leave = n + rtt;
    } else {
        f->mode = MF_CA;
    }
}

int model_events(struct model *m, int64_t n, double *w)
{
    int any = 0;
    for (int i = 0; i < m->su.n; i++) {
        struct model_flow *f = &m->f[i];
        int c = 0;
        if (f->mode == MF_OFF && n == m->su.start[i]) {
            f->mode = m->p.slow_start ? MF_SS : MF_CA;
            f->started = 1;
            f->ssthresh = (int)m->su.rwnd;
            w[i] = m->su.window_init;
            c = 1;
        }
        if (f->mode != MF_OFF && n == m->su.stop[i]) {
            f->mode = MF_OFF;
            f->notify = f->leave = f->timeout = -1;
            w[i] = 0;
            c = 1;
        }
        if (n == f->notify) {
            notice(m, n, i, w);
            c = 1;
        }
        if (n == f->leave) {
            f->leave = -1;
            if (f->ep_timeout) {
                f->mode = MF_STALL;
                f->timeout = n + timer(m, i, model_rtt_slots(m, i, w));
            } else {
                f->mode = MF_CA;
            }
            c = 1;
        }
        if (n == f->timeout) {
            f->timeout = -1;
            f->last_timeout = n;
            f->st.timeouts++;
            double h = floor(w[i] / 2);
            f->ssthresh = h < 2 ? 2 : (int)h;
            w[i] = 1;
            f->mode = m->p.slow_start ? MF_SS : MF_CA;
            c = 1;
        }
        if (f->mode == MF_SS && w[i] >= f->ssthresh) {
            f->mode = MF_CA;
            c = 1;
        }
        if (c) changed(m, n, i, w);
        any |= c;
    }
    if (any) model_schedule(m);
    return any;
}

int model_on_drops(struct model *m, int64_t n, int i, int drops, double *w)
{
    struct model_flow *f = &m->f[i];
    f->st.drops += (uint64_t)drops;
    if (!m->p.notify) {
        model_halve(m, i, w); /* the paper: halve in the slot of the drop */
        f->mode = MF_CA;
        return 1;
    }
    if (f->notify < 0) {
        f->notify = n + model_rtt_slots(m, i, w);
        f->first_drop = n;
        /* only this notify is new: the earliest event is the cached one or it (what
         * model_schedule() would find, without looking at every flow) */
        if (f->notify < m->next_ev) m->next_ev = f->notify;
    }
    f->ep_drops += drops;
    return 0;
}

/* windows.c: every flow's cwnd_ at each drop of an ns-2 trace (ns2_trace_finish). */
#include "ns2/trace.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A separate `trace cwnd_` file prints times with 5 decimals (rounded to nearest), so a change at
 * the drop's instant may print up to 5 us later: take changes up to half a unit after the drop.
 * (The next ACK arrives at least one ACK serialisation later, 32 us at 10 Mb/s.) */
#define NS2_CWND_HALF_UNIT 5e-6

static int resolve_flows(struct ns2_trace *t, char *err, int errlen)
{
    for (long i = 0; i < t->ncw; i++) {
        struct ns2_cwnd *c = &t->cw[i];
        for (int k = 0; k < t->nflows && !c->flow; k++)
            if (t->addr[k] == c->saddr && t->port[k] == c->sport) c->flow = k + 1;
        if (!c->flow) {
            snprintf(err, (size_t)errlen,
                     "cwnd trace: no flow sends from %d.%d (no tcp packet"
                     " of it in the trace and no tcpchaos-flow line)",
                     c->saddr, c->sport);
            return -1;
        }
    }
    return 0;
}

static void apply(double *cur, const struct ns2_cwnd *c)
{
    if (!isnan(c->cwnd)) cur[c->flow - 1] = c->cwnd;
}

int ns2_trace_finish(struct ns2_trace *t, char *err, int errlen)
{
    if (resolve_flows(t, err, errlen)) return -1;
    int n = t->nflows;
    free(t->wm);
    free(t->wl);
    t->wm = NULL;
    size_t nd = (size_t)(t->ndrops > 0 ? t->ndrops : 1);
    t->wl = calloc(nd, sizeof *t->wl);
    if (t->w_loser) { /* tcpchaos-w1 lines: the losing flow's window, at every drop */
        for (long i = 0; i < t->ndrops; i++) {
            if (t->drops[i].w_n != -1) {
                snprintf(err, (size_t)errlen, "tcpchaos-w1: none after drop %ld", i + 1);
                return -1;
            }
            if (t->wl) t->wl[i] = t->w[t->drops[i].w_off];
        }
        if (t->wl) return 0;
        snprintf(err, (size_t)errlen, "out of memory");
        return -1;
    }
    t->wm = calloc(nd * (size_t)(n > 0 ? n : 1), sizeof *t->wm);
    double *cur = malloc(sizeof *cur * (size_t)(n > 0 ? n : 1));
    if (!t->wm || !cur || !t->wl) {
        free(cur);
        snprintf(err, (size_t)errlen, "out of memory");
        return -1;
    }
    for (int k = 0; k < n; k++)
        cur[k] = NAN;
    long nmain = 0; /* records of file 0 come first, in file order */
    while (nmain < t->ncw && t->cw[nmain].file == 0)
        nmain++;
    long im = 0, is = nmain;
    for (long i = 0; i < t->ndrops; i++) {
        const struct ns2_drop *d = &t->drops[i];
        double *w = t->wm + i * n;
        if (d->w_n) {
            if (d->w_n != n) { /* also a tcpchaos-w1 line among tcpchaos-w lines */
                snprintf(err, (size_t)errlen, "tcpchaos-w: %d windows at drop %ld, %d flows",
                         d->w_n, i + 1, n);
                free(cur);
                return -1;
            }
            memcpy(w, t->w + d->w_off, sizeof *w * (size_t)n);
            t->wl[i] = w[d->flow - 1];
            continue;
        }
        if (t->ncw == 0) {
            snprintf(err, (size_t)errlen,
                     "no windows for drop %ld at %.9f: the trace has neither"
                     " tcpchaos-w lines nor cwnd_ traces (give --cwnd-trace)",
                     i + 1, d->time);
            free(cur);
            return -1;
        }
        for (; im < nmain && im < d->cw_mark; im++) /* same file: exact event order */
            apply(cur, &t->cw[im]);
        for (; is < t->ncw && t->cw[is].time <= d->time + NS2_CWND_HALF_UNIT;
             is++) /* other file: by time */
            apply(cur, &t->cw[is]);
        memcpy(w, cur, sizeof *w * (size_t)n);
        t->wl[i] = w[d->flow - 1];
    }
    free(cur);
    return 0;
}

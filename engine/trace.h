/* trace.h: the event streams a run writes (formats in docs/formats.md): losses.csv, cwnd.csv
 * and the ns-2 queue trace. A `struct tracer` plugs into a simulation's hooks; it only reads
 * the simulation. The fluid model writes the same streams through trace_loss/trace_cwnd.
 *
 * losses.csv has two layouts: "wide" (the paper's: every flow's window on every row, the
 * Poincaré section) and "narrow" (the losing flow's window only, so that a row costs the same
 * at 3 and at 3,000 flows). The scenario's output.windows (or --windows) picks one; auto is wide
 * up to TRACE_WIDE_MAX flows. */
#ifndef TC_TRACE_H
#define TC_TRACE_H

#include <stdio.h>

#include "engine/sim.h"

#define TRACE_WIDE_MAX 64

static inline int trace_wide(int nflows, enum windows_mode m)
{
    return m == WIN_ALL || (m == WIN_AUTO && nflows <= TRACE_WIDE_MAX);
}

struct tracer {
    const struct scenario *sc;
    FILE *losses;  /* required */
    FILE *cwnd;    /* NULL: off */
    FILE *ns2;     /* NULL: off */
    int cwnd_grid; /* cwnd file is a sample grid rather than every change */
    int wide;      /* set by trace_headers: losses.csv carries every window */
    uint64_t nlosses;
    int *sport, *dport; /* per flow: ns-2 agent ports, for the ns-2 trace (trace_attach) */
    double *w;          /* per flow: scratch windows (trace_attach) */
    int failed;         /* a write failed */
};

/* Install the hooks (allocates per-flow tables: trace_release). 0, or -1 out of memory. */
int trace_attach(struct tracer *tr, struct sim *s);
void trace_release(struct tracer *tr);
void trace_headers(struct tracer *tr);
/* Engine-independent writers: w[] holds every flow's cwnd_. flow is 0-based here; the drop was
 * at queue from->to. */
void trace_loss(struct tracer *tr, tc_time t, int flow, long seqno, const char *from,
                const char *to, const double *w);
void trace_cwnd_change(struct tracer *tr, tc_time t, int flow, double cwnd, int ssthresh);
void trace_cwnd_sample(struct tracer *tr, tc_time t, const double *w);

#endif

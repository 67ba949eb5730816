/* trace.h: the event streams a run writes (formats in docs/formats.md): losses.csv, cwnd.csv
 * and the ns-2 queue trace. A `struct tracer` plugs into a simulation's hooks; it only reads
 * the simulation. The fluid model writes the same streams through trace_loss/trace_cwnd. */
#ifndef TC_TRACE_H
#define TC_TRACE_H

#include <stdio.h>

#include "engine/sim.h"

struct tracer {
    const struct scenario *sc;
    FILE *losses;  /* required */
    FILE *cwnd;    /* NULL: off */
    FILE *ns2;     /* NULL: off */
    int cwnd_grid; /* cwnd file is a sample grid rather than every change */
    uint64_t nlosses;
    int sport[SC_MAX_FLOWS], dport[SC_MAX_FLOWS]; /* ns-2 agent ports, for the ns-2 trace */
    int failed;                                   /* a write failed */
};

void trace_attach(struct tracer *tr, struct sim *s); /* install the hooks */
void trace_headers(struct tracer *tr);
/* Engine-independent writers: w[] holds every flow's cwnd_. flow is 0-based here. */
void trace_loss(struct tracer *tr, tc_time t, int flow, long seqno, const char *node,
                const char *link, const double *w);
void trace_cwnd_change(struct tracer *tr, tc_time t, int flow, double cwnd, int ssthresh);
void trace_cwnd_sample(struct tracer *tr, tc_time t, const double *w);

#endif

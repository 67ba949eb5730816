/* trace.h: read an ns-2.35 trace into drops, window changes and per-flow counters.
 *
 * Understood lines: queue events `+ - r d` (only `d` is kept), agent variable traces
 * (`TIME SADDR SPORT DADDR DPORT cwnd_|ssthresh_ VALUE`, other variables are skipped) and the
 * `tcpchaos-*` lines that scripts from `tcpchaos export-ns2` add (names, exact drop times and
 * windows, final counters). Flow K is the packet's fid_ K (1-based). */
#ifndef TC_NS2_TRACE_H
#define TC_NS2_TRACE_H

#include <stdio.h>

#include "net/scenario.h"

struct ns2_drop {
    double time; /* exact (tcpchaos-w) or as printed (rounded to 1 us by ns-2) */
    int flow;    /* fid, 1-based */
    int seqno;
    int from, to; /* ns-2 node ids */
    int is_data;  /* type "tcp": a loss event; ACK drops only count in summary.json queues */
    int w_n;      /* > 0: windows given by a tcpchaos-w line, at w_off in ns2_trace.w */
    long w_off;
    long cw_mark; /* cwnd records read from the drop's own file before it */
};

struct ns2_cwnd {
    double time;
    int flow;    /* 0 until resolved */
    double cwnd; /* NAN: this record is an ssthresh_ change */
    int ssthresh;
    int file;         /* 0: the main trace; 1: a separate cwnd trace */
    int saddr, sport; /* sender agent, resolved to flow by ns2_trace_finish */
};

struct ns2_final {
    int have;
    long ack, ndatapack, nrexmitpack, nrexmit, ndatabytes;
};

struct ns2_trace {
    char scenario[64];
    double duration; /* tcpchaos-meta / tcpchaos-end, or -1 */
    int nflows, nnodes;
    /* per node (cap_nodes entries): tcpchaos-node names, NULL unknown */
    char **node;
    int cap_nodes;
    /* per flow (cap_flows entries, grown as flow ids appear) */
    char **flow; /* tcpchaos-flow name, NULL unknown */
    int *pkt_size;
    int *addr, *port; /* sender agent address (-1: unknown) */
    double *start;    /* FTP start (tcpchaos-flow), else 0 */
    int *syn;         /* syn_ (tcpchaos-flow), else 1 as ns-2's default */
    struct ns2_final *fin;
    int cap_flows;
    int w_loser; /* tcpchaos-w lines carry the losing flow's window only (tcpchaos-w1) */
    struct ns2_drop *drops;
    long ndrops, cap_drops;
    double *w; /* tcpchaos-w values as read */
    long nw, cap_w;
    double *wm; /* after ns2_trace_finish: ndrops x nflows windows (NULL if w_loser) */
    double *wl; /* after ns2_trace_finish: each drop's losing flow's window */
    struct ns2_cwnd *cw;
    long ncw, cap_cw;
    double end_time; /* last time seen */
    int nfiles;
};

void ns2_trace_init(struct ns2_trace *t);
void ns2_trace_free(struct ns2_trace *t);
/* Read one file (the main trace, or a separate cwnd trace). On a malformed line: -1 and
 * "FILE:LINE: field: what" in err. */
int ns2_trace_read(struct ns2_trace *t, FILE *fp, const char *fname, char *err, int errlen);
/* At least n flows (nflows = n if larger): 0, or -1 out of memory. */
int ns2_trace_fit_flows(struct ns2_trace *t, int n);
/* After all files: fix nflows, fill windows of drops without a tcpchaos-w line from the cwnd_
 * traces (last value at or before the drop; in file order when in one file). -1 + err if there is
 * nothing to take windows from. */
int ns2_trace_finish(struct ns2_trace *t, char *err, int errlen);
/* Window of flow k (0-based) at drop i (only when wm is set). */
static inline double ns2_drop_w(const struct ns2_trace *t, long i, int k)
{
    return t->wm[i * t->nflows + k];
}

#endif

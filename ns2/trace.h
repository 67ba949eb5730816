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
    char node[SC_MAX_NODES][SC_NAME_MAX];
    char flow[SC_MAX_FLOWS][SC_NAME_MAX];
    int pkt_size[SC_MAX_FLOWS];
    int addr[SC_MAX_FLOWS], port[SC_MAX_FLOWS]; /* sender agent address (-1: unknown) */
    double start[SC_MAX_FLOWS];                 /* FTP start (tcpchaos-flow), else 0 */
    int syn[SC_MAX_FLOWS];                      /* syn_ (tcpchaos-flow), else 1 as ns-2's default */
    struct ns2_final fin[SC_MAX_FLOWS];
    struct ns2_drop *drops;
    long ndrops, cap_drops;
    double *w; /* tcpchaos-w values as read */
    long nw, cap_w;
    double *wm; /* after ns2_trace_finish: ndrops x nflows windows */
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
/* After all files: fix nflows, fill windows of drops without a tcpchaos-w line from the cwnd_
 * traces (last value at or before the drop; in file order when in one file). -1 + err if there is
 * nothing to take windows from. */
int ns2_trace_finish(struct ns2_trace *t, char *err, int errlen);
/* Window of flow k (0-based) at drop i. */
static inline double ns2_drop_w(const struct ns2_trace *t, long i, int k)
{
    return t->wm[i * t->nflows + k];
}

#endif

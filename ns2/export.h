/* export.h: scenario -> ns-2.35 OTcl script that runs the same network and writes a trace that
 * `tcpchaos import-ns2` turns into a run directory. */
#ifndef TC_NS2_EXPORT_H
#define TC_NS2_EXPORT_H

#include <stdio.h>

#include "net/scenario.h"

/* The first bytes of every script export-ns2 writes: what lets it replace its own earlier file. */
#define NS2_EXPORT_MARK "# ns-2.35 script written by `tcpchaos export-ns2`"

struct ns2_export_opts {
    const char *trace_path; /* file the script writes (a Tcl string; no quoting done) */
    int trace_cwnd;         /* also `trace cwnd_` and `ssthresh_` of every agent (big file) */
    const char *trace_all;  /* NULL, or a file for ns-2's own `$ns trace-all` (+ - r d lines) */
};

/* 0 if every feature of sc can be exported faithfully, else -1 and a message naming the feature
 * (and its scenario line when known) in err. */
int ns2_export_check(const struct scenario *sc, char *err, int errlen);
/* Writes the script (after ns2_export_check). 0, or -1 on a write error. */
int ns2_export_write(const struct scenario *sc, const struct ns2_export_opts *o, FILE *out);

#endif

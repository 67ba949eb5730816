/* import.h: write a run directory (losses.csv, cwnd.csv, summary.json; docs/formats.md) from a
 * finished ns2_trace, so analyses and `tcpchaos compare` read ns-2 runs like our own. */
#ifndef TC_NS2_IMPORT_H
#define TC_NS2_IMPORT_H

#include "net/scenario.h"
#include "ns2/trace.h"

struct ns2_import_src {
    const char *trace_path;            /* for summary.json */
    const struct scenario *sc;         /* optional: names, sizes, duration when not in trace */
    const struct sc_bottleneck *bneck; /* optional: summary.json loss_surface */
};

/* Write the three files into directory DIR (which must exist). 0, or -1 with err. */
int ns2_import_write(const struct ns2_trace *t, const struct ns2_import_src *src, const char *dir,
                     char *err, int errlen);

#endif

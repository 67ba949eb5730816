/* cmp_report.h: two run directories side by side (`tcpchaos compare`, tc_compare): per-flow
 * share, drops, loss rate, timeouts and mean cwnd at loss; the winners; the first differing
 * loss event; the invariants of analysis/analysis.json; loss-word divergences and the
 * Poincare-cloud distance (analysis/cmp_metrics.h). Computed once, written as text or JSON;
 * the same input gives byte-identical output. */
#ifndef TC_CMP_REPORT_H
#define TC_CMP_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "analysis/cmp_metrics.h"
#include "analysis/rundir.h"

struct cmp_row {
    const char *name;
    double a, b;
    int have_a, have_b;
};
enum { CMP_FLOW_ROWS = 5 }; /* share, drops, loss rate, timeouts, mean cwnd at loss */

struct cmp_result {
    const struct rundir *a, *b;
    int nflows;                           /* the larger flow count */
    int winner_a, winner_b;               /* largest throughput share, 1-based; 0: none */
    long first;                           /* cmp_first_diff */
    double jsd[CMP_MAX_WORD + 1], energy; /* jsd[n], n = 1..CMP_MAX_WORD */
};

void cmp_compute(struct cmp_result *c, const struct rundir *a, const struct rundir *b);
/* The rows of flow k (1-based); a side without flow k, or without the value, has have_x 0. */
void cmp_flow_rows(const struct cmp_result *c, int k, struct cmp_row rows[CMP_FLOW_ROWS]);
/* (b - a) / |a|; 0 when both are 0; NAN when only a is 0. */
double cmp_rel(double a, double b);

/* The report (docs/formats.md, `tcpchaos compare`); 0, or -1 when writing failed. */
int cmp_write_text(FILE *fp, const struct cmp_result *c);
int cmp_write_json(FILE *fp, const struct cmp_result *c);

/* Read both directories, compare, write: 0; -1 with "FILE:LINE: what" in err (bad input);
 * -2 out of memory or a failed write (err). */
int cmp_dirs(const char *dir_a, const char *dir_b, int as_json, FILE *fp, char *err, size_t len);

#endif

/* rundir.h: read a finished run directory (docs/formats.md): losses.csv, summary.json and, if
 * present, analysis/analysis.json. Used by `tcpchaos compare` (analysis/cmp_report.c). */
#ifndef TC_RUNDIR_H
#define TC_RUNDIR_H

#include "net/scenario.h"

struct rundir_loss {
    double time;
    int flow; /* 1-based */
    long seqno;
};

struct rundir_val {
    int have;
    double v;
};

struct rundir_flow {
    char name[SC_NAME_MAX];
    struct rundir_val share, loss_rate, timeouts, drops;
};

/* the model issue's invariants, read from analysis/analysis.json when it exists */
enum { RD_K0, RD_K1, RD_K2, RD_D0, RD_D2, RD_NANA };
extern const char *const rundir_ana_names[RD_NANA];

struct rundir {
    char path[4096];
    char engine[32];
    int nflows;
    long nloss;
    struct rundir_loss *loss;
    double *w; /* nloss x nflows windows at each loss */
    struct rundir_flow flow[SC_MAX_FLOWS];
    struct rundir_val ana[RD_NANA], ana_err[RD_NANA];
};

/* 0, or -1 with "FILE:LINE: what" in err. */
int rundir_load(struct rundir *r, const char *dir, char *err, int errlen);
void rundir_free(struct rundir *r);

#endif

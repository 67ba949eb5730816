/* exp_butterfly.h: the paper's TCP butterfly effect (Fig. 2b). A reference run is cloned at
 * `at`, the twin's windows get +dw, and both continue to `until`; the result holds both
 * trajectories sampled every dt, |dw(t)|, both loss streams, the first loss event where the
 * twins differ and the time the dominant flow's window departs from the reference. */
#ifndef TC_EXP_BUTTERFLY_H
#define TC_EXP_BUTTERFLY_H

#include "chaos/exp.h"

struct butterfly_opts {
    tc_time at, until, dt; /* until past the scenario's end: its end */
    double delta;          /* packets added to each perturbed window */
    double depart;         /* the dominant flow departs when |dw_f| > depart */
    int nflows_set;        /* 0: every flow gets +delta; else dw[] as given */
    double *dw;            /* with nflows_set: one per flow of the scenario (the caller's) */
};

struct butterfly_result {
    const char *engine; /* "packet" | "model" */
    int nflows;
    tc_time until;              /* effective end */
    size_t ns;                  /* samples, every dt from 0 to until (until included) */
    tc_time *t;                 /* ns */
    double *w_ref, *w_twin;     /* ns * nflows (before `at` the twin is the reference) */
    size_t first_div;           /* the first sample at or after `at` */
    double *dist, *dw;          /* ns: |w_twin - w_ref|; ns * nflows: w_twin - w_ref */
    struct chaos_rec ref, twin; /* every loss of both runs */
    size_t losses_before;       /* losses before the perturbation (shared by both) */
    long first;                 /* index of the first differing loss event, -1: none */
    double t_first;             /* time of the earlier of the two, s (NAN: none) */
    int dom;                    /* dominant flow (largest mean window after `at`), 0-based */
    double mean_dom;            /* its mean window */
    double t_depart;            /* s; NAN: never */
    double dmax;                /* max |dw| */
    int complete;               /* 0: cancelled (samples up to the cancellation) */
};

void butterfly_defaults(struct butterfly_opts *o); /* at 120 s, until 400 s, dt 0.1 s, ... */
/* EXP_OK, EXP_BADINPUT or EXP_FAIL (err says why). r is to be freed in every case. */
int butterfly_run(const struct scenario *sc, const struct butterfly_opts *o,
                  const struct exp_ctl *ctl, struct butterfly_result *r, char *err, size_t len);
void butterfly_free(struct butterfly_result *r);

/* Outputs: butterfly.json, trajectories.csv, divergence.csv, losses_ref.csv, losses_twin.csv,
 * butterfly.gp + divergence.gp (rendered to .png/.svg if render). notice: why figures were
 * not rendered. 0, or -1 on a write error. */
int butterfly_write(const char *dir, const struct scenario *sc, const struct butterfly_opts *o,
                    const struct butterfly_result *r, int render, char *notice, size_t len);
int butterfly_write_trajectories(const char *path, const struct butterfly_result *r);
int butterfly_write_divergence(const char *path, const struct butterfly_result *r);
int butterfly_write_scripts(const char *dir, const struct scenario *sc,
                            const struct butterfly_opts *o, const struct butterfly_result *r);
int butterfly_write_json(const char *path, const struct scenario *sc,
                         const struct butterfly_opts *o, const struct butterfly_result *r,
                         int rendered, const char *notice);

#endif

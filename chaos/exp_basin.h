/* exp_basin.h: cellular chaos (paper Fig. 8). Every perturbation dw of a cube of half-side
 * `radius` around the state at `at` is run until every window (the reference's and the
 * twin's) has been halved `halvings` times, then the twin's whole canonical state
 * (core/state.h) is compared with the reference's at the same instant: equal means the
 * perturbation converged (fell in the reference's attractive cell). */
#ifndef TC_EXP_BASIN_H
#define TC_EXP_BASIN_H

#include <stdint.h>

#include "chaos/exp.h"

#define BASIN_NBINS 10

struct basin_opts {
    tc_time at;
    double radius;
    long grid;     /* grid points per flow: grid^N perturbations (when samples == 0) */
    long samples;  /* > 0: this many uniform random perturbations instead */
    long halvings; /* compare after every window was halved this many times */
    uint64_t seed; /* of samples */
};

struct basin_outcome {
    int32_t converged, ended; /* the twin's state equals the reference's; a run ended first */
    double t_compare, dist;   /* when compared, s; |dw| then */
};

struct basin_result {
    const char *engine;
    int nflows;
    double *w0; /* nflows: the windows at `at` */
    size_t ntasks;
    int *done;                 /* ntasks: the task's result arrived */
    struct basin_outcome *out; /* ntasks */
    long ndone, nconv, nended;
    double fraction; /* nconv / (ndone - nended); NAN if none */
    double rmax;     /* radius * sqrt(N): the bins of fraction_vs_norm span [0, rmax] */
    long bin_n[BASIN_NBINS], bin_c[BASIN_NBINS];
    double max_conv, max_conv_inf; /* largest converging |dw| (L2, Linf); NAN: none */
    double min_div, min_div_inf;   /* smallest diverging; INFINITY: none */
    /* the reference's windows at every instant they changed within 2 s after `at` */
    size_t ntraj;
    tc_time *traj_t;
    double *traj_w; /* ntraj * nflows */
    int complete;   /* 0: interrupted */
};

void basin_defaults(struct basin_opts *o); /* at 120 s, radius 0.002, grid 7, halvings 1 */
/* Perturbation i of the experiment (a grid point, or the i-th sample), into dw[nflows]. */
void basin_perturbation(const struct basin_opts *o, int nflows, size_t i, double *dw);
size_t basin_ntasks(const struct basin_opts *o, int nflows); /* 0: more than 1e8 */
int basin_run(const struct scenario *sc, const struct basin_opts *o, const struct exp_ctl *ctl,
              struct basin_result *r, char *err, size_t len);
void basin_free(struct basin_result *r);

/* Outputs: basin.json, basin.csv (every perturbation), fraction.csv (converging fraction vs
 * |dw|), trajectory.csv, basin.gp (+ .png/.svg). 0, or -1. */
int basin_write(const char *dir, const struct scenario *sc, const struct basin_opts *o,
                const struct basin_result *r, int render, char *notice, size_t len);
int basin_write_cells(const char *path, const struct basin_opts *o, const struct basin_result *r);
int basin_write_fraction(const char *path, const struct basin_result *r);
int basin_write_trajectory(const char *path, const struct basin_result *r);
int basin_write_script(const char *dir, const struct scenario *sc, const struct basin_opts *o,
                       const struct basin_result *r);
int basin_write_json(const char *path, const struct scenario *sc, const struct basin_opts *o,
                     const struct basin_result *r, int rendered, const char *notice);

#endif

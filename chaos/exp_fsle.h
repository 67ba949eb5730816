/* exp_fsle.h: the finite-size Lyapunov exponent of the loss map (`tcpchaos lyapunov --fsle`).
 * One reference run is cloned at `bases` base points; base point i follows the reference over
 * its own stretch [skip + i spacing, skip + (i + 1) spacing) with a twin whose windows start
 * |dw| = delta0 away (the perturbation and the distance of `lyapunov`: chaos_eng_distance at
 * the reference's loss events). The separation is followed through the thresholds
 * delta_k = delta0 ratio^k (fsle.h); at delta_n the twin is renormalised along the reference
 * (a fresh clone of it, displaced by delta0 along the separation's direction); when it falls
 * into the reference's cell (same dynamic state) a fresh clone is displaced by delta0 in a
 * random direction. lambda(delta) with errors over the base points, the fraction of
 * perturbations that collapse from each scale (the cell), and K1 of the reference. */
#ifndef TC_EXP_FSLE_H
#define TC_EXP_FSLE_H

#include <stdint.h>

#include "chaos/exp.h"
#include "chaos/fsle.h"

struct fsle_opts {
    long bases;
    tc_time skip, spacing; /* first base point; stretch per base (0: the run split evenly) */
    struct fsle_grid grid; /* delta0, ratio, intervals */
    long horizon;          /* loss events a cycle may last before it is abandoned */
    long max_events;       /* loss events followed per base point at most (bounds the work) */
    double renorm;         /* the chain restarts at the first threshold >= this; 0: automatic */
    double plateau_lo, plateau_hi; /* the plateau's scales; 0: automatic (exp_fsle.c) */
    long probes;        /* fresh perturbations per base point and threshold (the cell probe) */
    long probe_max;     /* loss events a probe may last */
    uint64_t seed;      /* of the random directions (after a collapse, and of the probes) */
    const char *anadir; /* as lyapunov_opts */
    int anarender;
};

/* The cell probe: at each base point, `probes` fresh twins displaced by delta_k in random
 * directions, for every k, each run until it collapses into the reference's cell, grows to
 * delta_k+1 (escapes: the loss events and seconds it took, and ln(d'/delta_k)), or probe_max. */
struct fsle_probe {
    double n[FSLE_MAX], collapsed[FSLE_MAX], escaped[FSLE_MAX];
    double tau[FSLE_MAX], tau_s[FSLE_MAX], growth[FSLE_MAX];
};

struct fsle_base {
    int done;  /* its result arrived */
    double t0; /* s */
    struct fsle_acc acc;
    struct fsle_probe probe;
};

struct fsle_result {
    const char *engine;
    tc_time duration, spacing; /* spacing: as used */
    struct chaos_rec rec;
    long nbases, done;
    struct fsle_base *base;
    struct fsle_acc all; /* summed over the base points that finished */
    /* per interval k (delta_k to delta_k+1): per loss event and per second */
    struct fsle_est est[FSLE_MAX], est_s[FSLE_MAX];
    struct fsle_probe probe;    /* summed */
    double pcollapse[FSLE_MAX]; /* probes collapsed / probes, per threshold; NAN: none */
    double fresh[FSLE_MAX];     /* ln r / <tau> of the probes that escaped; INFINITY: tau 0 */
    double cell;                /* where pcollapse falls below 1/2 (log-interpolated); NAN */
    double attractor;           /* RMS |w(t) - w(t')| of the reference, t' - t long */
    int kR;                     /* the chain's restart threshold */
    struct fsle_est cycle;      /* over kR..n-1: a whole cycle, its restart included */
    int plo, phi;               /* the plateau's intervals; plo < 0: none */
    struct fsle_est plateau, plateau_s;
    struct chaos_entropies ent;
    double K1, K1_se;
    int complete;
};

void fsle_defaults(struct fsle_opts *o); /* 40 bases, skip 500 s, delta0 1e-4, ratio 2, 18, ... */
int fsle_run(const struct scenario *sc, const struct fsle_opts *o, const struct exp_ctl *ctl,
             struct fsle_result *r, char *err, size_t len);
void fsle_free(struct fsle_result *r);

/* Outputs: fsle.json, fsle.csv (one row per interval), fsle_bases.csv, losses.csv, fsle.gp
 * (+ .png/.svg); analysis/ is written by fsle_run with anadir = dir. 0, or -1. */
int fsle_write(const char *dir, const struct scenario *sc, const struct fsle_opts *o,
               const struct fsle_result *r, int render, char *notice, size_t len);

#endif

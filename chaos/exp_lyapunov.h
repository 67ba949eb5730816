/* exp_lyapunov.h: the Lyapunov exponent of the loss map. On one long reference run, `bases`
 * base points are cloned; at each the twin's windows are displaced by |dw0| = delta and |dw| is
 * followed from loss event to loss event (the reference's) until it saturates. The mean
 * exponent per loss event, with its standard error over base points, is put next to K1 of the
 * same run (the paper: K1 = <lambda>), measured by the analysis toolkit. */
#ifndef TC_EXP_LYAPUNOV_H
#define TC_EXP_LYAPUNOV_H

#include "chaos/chaos_ana.h"
#include "chaos/exp.h"

struct lyapunov_opts {
    long bases, horizon;    /* base points; loss events followed at most */
    tc_time skip, spacing;  /* first base point; between base points */
    double delta, saturate; /* |dw0|, spread equally over the flows; where growth stops */
    /* The analysis toolkit's outputs for K1 go to anadir/analysis (NULL: a temporary
     * directory, removed afterwards), rendered if anarender. */
    const char *anadir;
    int anarender;
};

struct lyapunov_base {
    int done;                 /* its task finished */
    int converged, saturated; /* fell into the reference's cell; reached saturate */
    long n;                   /* loss events until saturation (or the horizon) */
    double lambda;            /* ln(|dw_n|/|dw_0|)/n; NAN: not measured */
};

struct lyapunov_result {
    const char *engine;
    tc_time duration;
    struct chaos_rec rec; /* the reference's losses */
    long nbases;
    struct lyapunov_base *base; /* nbases */
    long done, converged, measured, saturated;
    /* the ensemble: <ln(|dw_k|/|dw_0|)> for k = 0..nk-1, over cnt[k] base points */
    size_t nk;
    double *mean, *se;
    long *cnt;
    double lambda, lambda_se;         /* mean over base points */
    double lambda_fit, lambda_fit_se; /* slope of the ensemble mean, k = 0..kfit */
    size_t kfit;
    struct chaos_entropies ent; /* of the reference after skip: K1 = ent.K[1] */
    double K1, K1_se;           /* NAN when not fitted */
    int complete;               /* 0: interrupted (what finished is kept) */
};

void lyapunov_defaults(struct lyapunov_opts *o); /* 200 bases, skip 500 s, spacing 90 s, ... */
int lyapunov_run(const struct scenario *sc, const struct lyapunov_opts *o,
                 const struct exp_ctl *ctl, struct lyapunov_result *r, char *err, size_t len);
void lyapunov_free(struct lyapunov_result *r);

/* Outputs: lyapunov.json, lyapunov.csv, bases.csv, losses.csv, lyapunov.gp (+ .png/.svg).
 * (analysis/ is written by lyapunov_run with anadir = dir.) 0, or -1. */
int lyapunov_write(const char *dir, const struct scenario *sc, const struct lyapunov_opts *o,
                   const struct lyapunov_result *r, int render, char *notice, size_t len);
int lyapunov_write_curve(const char *path, const struct lyapunov_result *r);
int lyapunov_write_bases(const char *path, const struct lyapunov_opts *o,
                         const struct lyapunov_result *r);
int lyapunov_write_script(const char *dir, const struct lyapunov_opts *o,
                          const struct lyapunov_result *r);
int lyapunov_write_json(const char *path, const struct scenario *sc, const struct lyapunov_opts *o,
                        const struct lyapunov_result *r, int rendered, const char *notice);

#endif

/* lyapunov_run.c: `tcpchaos lyapunov` without --fsle: run chaos/exp_lyapunov into an atomic
 * output directory and print the exponent (exp_cli.h). */
#include <stdio.h>

#include "cli/cli.h"
#include "cli/exp_cli.h"
#include "core/sigclean.h"

static void report(const struct scenario *sc, const struct lyapunov_result *r, const char *dir)
{
    printf("%s: %ld base points (%ld converged to the reference, %ld measured, %ld saturated)\n",
           sc->name, r->done, r->converged, r->measured, r->saturated);
    printf("lambda = %.4f +- %.4f per loss event (ensemble-mean slope %.4f +- %.4f, k <= %zu); "
           "K1 = %.4f +- %.4f\n",
           r->lambda, r->lambda_se, r->lambda_fit, r->lambda_fit_se, r->kfit, r->K1, r->K1_se);
    printf("outputs: %s/\n", dir);
}

int lyapunov_cli_run(struct cc_common *cc, const struct scenario *sc, struct lyapunov_opts *o,
                     const char *dir)
{
    char err[1200], notice[256];
    struct exp_ctl ctl;
    cc_ctl(cc, &ctl);
    struct outdir od;
    int rc = cc_out_begin(cc, dir, &od);
    if (rc) return rc;
    o->anadir = od.tmp; /* K1's analysis/ goes into the output directory */
    o->anarender = cc->render;
    struct lyapunov_result r;
    rc = cc_status(cc, lyapunov_run(sc, o, &ctl, &r, err, sizeof err), err);
    if (rc) {
        outdir_abort(&od);
    } else {
        int wbad = lyapunov_write(od.tmp, sc, o, &r, cc->render, notice, sizeof notice);
        rc = cc_out_end(cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc->quiet) report(sc, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status(); /* 128 + the signal */
    lyapunov_free(&r);
    return rc;
}

/* orbit_run.c: `tcpchaos orbit` on its loaded scenario: run chaos/exp_orbit into an atomic
 * output directory and print the orbits found (exp_cli.h). */
#include <stdio.h>

#include "cli/cli.h"
#include "cli/exp_cli.h"
#include "core/sigclean.h"

static void report(const struct scenario *sc, const struct orbit_exp_opts *o,
                   const struct orbit_exp_result *r, const char *dir)
{
    printf("%s: %d/%ld initial conditions periodic (clock %s)\n", sc->name, r->nfound, r->nics,
           o->find.int_clock ? "integer" : "ns2");
    printf("  ic  transient(losses)  transient(s)  period(losses)  period(s)  confirmed  cycle\n");
    for (long k = 0; k < r->nics; k++) {
        const struct orbit_ic *w = &r->ic[k];
        if (w->found)
            printf("  %2ld  %17zu  %12.3f  %14zu  %9.3f  %9s  %5d\n", k, w->transient,
                   tc_to_s(w->t_first), w->period, tc_to_s(w->t_period),
                   w->confirmed ? "yes" : "NO", w->cls);
        else
            printf("  %2ld  no recurrence within %zu loss events\n", k, w->n);
    }
    const struct chaos_entropies *e = &r->ent;
    if (r->have_ent)
        printf("GOY: l = %.1f, K0 = %.4f (n %d..%d), K2 = %.4f (n %d..%d): N = (8/pi l^2)^(K0/K2) "
               "= %.3g; with K0 over K2's window (%.4f): N = %.3g\n",
               r->l_mean, e->K[0], e->lo[0], e->hi[0], e->K[2], e->lo[2], e->hi[2], r->N, e->K0w,
               r->N_w);
    printf("outputs: %s/\n", dir);
}

int orbit_cli_run(struct cc_common *cc, const struct scenario *sc, struct orbit_exp_opts *o,
                  const struct exp_ctl *ctl)
{
    char err[1200], notice[256], dbuf[512];
    int rc;
    const char *dir = cc_outdir(cc, sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct outdir od;
    if ((rc = cc_out_begin(cc, dir, &od)) != 0) return rc;
    o->anadir = od.tmp;
    o->anarender = cc->render;
    struct orbit_exp_result r;
    rc = cc_status(cc, orbit_exp_run(sc, o, ctl, &r, err, sizeof err), err);
    if (rc) {
        outdir_abort(&od);
    } else {
        for (long k = 0; k < r.nics; k++)
            if (r.ic[k].failed)
                fprintf(stderr, "tcpchaos orbit: condition %ld failed (out of memory?)\n", k);
        if (r.ana_err[0]) fprintf(stderr, "tcpchaos orbit: analysis: %s\n", r.ana_err);
        int wbad = orbit_exp_write(od.tmp, sc, o, &r, cc->render, notice, sizeof notice);
        rc = cc_out_end(cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc->quiet) report(sc, o, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status(); /* 128 + the signal */
    orbit_exp_free(&r);
    return rc;
}

/* butterfly_run.c: `tcpchaos butterfly` on its loaded scenario: --flows, then chaos/exp_butterfly
 * into an atomic output directory and the report (exp_cli.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/exp_cli.h"

static int parse_flows(const struct cc_common *cc, const char *s, int nflows,
                       struct butterfly_opts *o)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", s);
    o->nflows_set = 1;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        long f;
        if (cc_long(cc, "flows", tok, 1, nflows, &f) != 0) return -1;
        o->dw[f - 1] = o->delta;
    }
    return 0;
}

static void report(const struct scenario *sc, const struct butterfly_opts *o,
                   const struct butterfly_result *r, const char *dir)
{
    const struct chaos_rec *a = &r->ref, *b = &r->twin;
    printf("%s: +%g at t = %g s, followed to %g s\n", sc->name, o->delta, tc_to_s(o->at),
           tc_to_s(r->until));
    size_t i = (size_t)r->first;
    if (r->first >= 0)
        printf("first differing loss event: #%ld (reference t = %.6f s flow %d; twin t = %.6f "
               "s flow %d)\n",
               r->first + 1, i < a->n ? tc_to_s(a->t[i]) : NAN, i < a->n ? a->flow[i] + 1 : 0,
               i < b->n ? tc_to_s(b->t[i]) : NAN, i < b->n ? b->flow[i] + 1 : 0);
    else
        printf("the loss streams are identical\n");
    printf("dominant flow %s departs (|dw| > %g) at %s%.3f s; max |dw| = %.4g\n",
           sc->flows[r->dom].name, o->depart, isfinite(r->t_depart) ? "" : "(never) ", r->t_depart,
           r->dmax);
    printf("outputs: %s/\n", dir);
}

int butterfly_cli_run(struct cc_common *cc, const struct scenario *sc, struct butterfly_opts *o,
                      const char *flows)
{
    double *dw = NULL; /* --flows: the perturbation of each of the scenario's flows */
    if (flows) {
        if (!(o->dw = dw = calloc((size_t)sc->nflows, sizeof *dw))) return EXIT_FAIL;
        if (parse_flows(cc, flows, sc->nflows, o) != 0) {
            free(dw);
            return EXIT_BADINPUT;
        }
    }
    char dbuf[512], err[1200], notice[256];
    const char *dir = cc_outdir(cc, sc, dbuf, sizeof dbuf);
    if (!dir) {
        free(dw);
        return EXIT_FAIL;
    }
    struct exp_ctl ctl;
    cc_ctl(cc, &ctl);
    struct butterfly_result r;
    int rc = cc_status(cc, butterfly_run(sc, o, &ctl, &r, err, sizeof err), err);
    struct outdir od;
    if (!rc && !(rc = cc_out_begin(cc, dir, &od))) {
        int wbad = butterfly_write(od.tmp, sc, o, &r, cc->render, notice, sizeof notice);
        rc = cc_out_end(cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc->quiet) report(sc, o, &r, dir);
    butterfly_free(&r);
    free(dw);
    return rc;
}

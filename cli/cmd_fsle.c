/* cmd_fsle.c: the --fsle half of `tcpchaos lyapunov` (cli/cmd_lyapunov.c): its help, its
 * options and its run of the finite-size Lyapunov exponent (chaos/exp_fsle.h). */
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/cmd_fsle.h"
#include "core/sigclean.h"

void fsle_cli_usage(FILE *fp)
{
    fputs("  --fsle          the finite-size Lyapunov exponent lambda(delta) instead:\n"
          "  --delta0 D      smallest threshold, packets (default 1e-4)\n"
          "  --ratio R       thresholds delta_k = D R^k (default 2)\n"
          "  --thresholds N  k = 0..N (default 18)\n"
          "  --spacing S     (fsle) the stretch of the reference per base point (default: the\n"
          "                  run after --skip split evenly; --bases default 40)\n"
          "  --horizon K     (fsle) loss events a cycle may last (default 1000)\n"
          "  --max-events K  loss events per base point at most (default 1000000)\n"
          "  --renorm D      the chain restarts at the first threshold >= D (default: where\n"
          "                  at most 10 % of fresh perturbations collapse into the cell)\n"
          "  --probes M      fresh perturbations per base point and threshold (default 2)\n"
          "  --plateau LO:HI scales of the plateau estimate (default: automatic)\n"
          "  --seed N        of the random directions (probes, restarts; default 1)\n",
          fp);
}

/* --plateau LO:HI */
static int plateau_opt(const struct cc_common *cc, const char *s, struct fsle_opts *f)
{
    char lo[64];
    const char *c = strchr(s, ':');
    if (!c || (size_t)(c - s) >= sizeof lo) {
        fprintf(stderr, "tcpchaos lyapunov: --plateau: expected LO:HI, got '%s'\n", s);
        return -1;
    }
    memcpy(lo, s, (size_t)(c - s));
    lo[c - s] = 0;
    if (cc_double(cc, "plateau", lo, 1e-300, 1e9, &f->plateau_lo) ||
        cc_double(cc, "plateau", c + 1, 1e-300, 1e9, &f->plateau_hi))
        return -1;
    if (!(f->plateau_hi > f->plateau_lo)) {
        fprintf(stderr, "tcpchaos lyapunov: --plateau: needs LO < HI, got '%s'\n", s);
        return -1;
    }
    return 0;
}

int fsle_cli_option(struct cc_common *cc, int c, const char *arg, struct fsle_opts *f,
                    const char **only_f)
{
    long n = 0;
    int bad; /* the cc_ readers' -1 */
    switch (c) {
    case FSLE_OPT_DELTA0:
        bad = cc_double(cc, "delta0", arg, 1e-300, 1e6, &f->grid.delta0);
        *only_f = "delta0";
        return bad != 0;
    case FSLE_OPT_RATIO:
        bad = cc_double(cc, "ratio", arg, 1.01, 1e6, &f->grid.ratio);
        *only_f = "ratio";
        return bad != 0;
    case FSLE_OPT_THRESHOLDS:
        bad = cc_long(cc, "thresholds", arg, 1, FSLE_MAX - 1, &n);
        f->grid.n = (int)n;
        *only_f = "thresholds";
        return bad != 0;
    case FSLE_OPT_MAX_EVENTS:
        bad = cc_long(cc, "max-events", arg, 1, 1000000000, &f->max_events);
        *only_f = "max-events";
        return bad != 0;
    case FSLE_OPT_RENORM:
        bad = cc_double(cc, "renorm", arg, 1e-300, 1e9, &f->renorm);
        *only_f = "renorm";
        return bad != 0;
    case FSLE_OPT_PROBES:
        bad = cc_long(cc, "probes", arg, 1, 10000, &f->probes);
        *only_f = "probes";
        return bad != 0;
    case FSLE_OPT_PLATEAU:
        bad = plateau_opt(cc, arg, f);
        *only_f = "plateau";
        return bad != 0;
    case FSLE_OPT_SEED:
        bad = cc_long(cc, "seed", arg, 0, 2147483647, &n);
        f->seed = (uint64_t)n;
        *only_f = "seed";
        return bad != 0;
    default:
        return -1;
    }
}

static void report_fsle(const struct scenario *sc, const struct fsle_opts *o,
                        const struct fsle_result *r, const char *dir)
{
    printf("%s: FSLE over %ld base points: cell %.3g (fresh perturbations collapsing: %.0f%% at "
           "%g), attractor %.3g packets\n",
           sc->name, r->done, r->cell, 100 * r->pcollapse[0], o->grid.delta0, r->attractor);
    printf("%.0f cycles from %g (%.0f reached %g): %.4f +- %.4f per loss event over the whole "
           "cycle\n",
           r->all.cycles, fsle_delta(&o->grid, r->kR), r->all.complete,
           fsle_delta(&o->grid, o->grid.n), r->cycle.lambda_g, r->cycle.se_g);
    if (r->plo >= 0)
        printf("plateau delta %g..%g: lambda = %.4f +- %.4f per loss event (<ln(d'/d)>/<tau>; "
               "ln r/<tau> %.4f +- %.4f); K1 = %.4f +- %.4f\n",
               fsle_delta(&o->grid, r->plo), fsle_delta(&o->grid, r->phi + 1), r->plateau.lambda_g,
               r->plateau.se_g, r->plateau.lambda, r->plateau.se, r->K1, r->K1_se);
    else
        printf("plateau: no threshold between the cell and the attractor; K1 = %.4f +- %.4f\n",
               r->K1, r->K1_se);
    printf("outputs: %s/\n", dir);
}

int fsle_cli_run(struct cc_common *cc, const struct scenario *sc, struct fsle_opts *o,
                 const char *dir)
{
    char err[1200], notice[256];
    struct exp_ctl ctl;
    cc_ctl(cc, &ctl);
    struct outdir od;
    int rc = cc_out_begin(cc, dir, &od);
    if (rc) return rc;
    o->anadir = od.tmp;
    o->anarender = cc->render;
    struct fsle_result r;
    rc = cc_status(cc, fsle_run(sc, o, &ctl, &r, err, sizeof err), err);
    if (rc) {
        outdir_abort(&od);
    } else {
        int wbad = fsle_write(od.tmp, sc, o, &r, cc->render, notice, sizeof notice);
        rc = cc_out_end(cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc->quiet) report_fsle(sc, o, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status();
    fsle_free(&r);
    return rc;
}

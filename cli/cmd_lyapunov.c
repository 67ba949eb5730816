/* cmd_lyapunov.c: `tcpchaos lyapunov SCENARIO [--bases M] [--delta D] ...`: the command line
 * of the Lyapunov experiment (chaos/exp_lyapunov.h) and, with --fsle, of the finite-size
 * Lyapunov exponent (chaos/exp_fsle.h). */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_fsle.h"
#include "chaos/exp_lyapunov.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos lyapunov SCENARIO [options]\n"
          "Mean exponential growth of a perturbation per loss event, next to K1.\n\n"
          "  --bases M       base points (default 200)\n"
          "  --skip S        first base point, s (default 500: after the start-up transient)\n"
          "  --spacing S     between base points, s (default 90)\n"
          "  --delta D       |dw0|, packets, spread equally over the flows (default 0.01)\n"
          "  --horizon K     follow at most K loss events (default 60)\n"
          "  --saturate X    |dw| at which growth stops being measured, packets (default "
          "10)\n\n"
          "  --fsle          the finite-size Lyapunov exponent lambda(delta) instead:\n"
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
          "  --seed N        of the random directions (probes, restarts; default 1)\n" CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: lyapunov.json, lyapunov.csv (mean ln(|dw_k|/|dw0|) per loss event k),\n"
          "bases.csv, losses.csv (reference), analysis/ (K1), lyapunov.gp/.png/.svg.\n"
          "With --fsle: fsle.json, fsle.csv (one row per threshold), fsle_bases.csv,\n"
          "losses.csv, analysis/ (K1), fsle.gp/.png/.svg.\n"
          "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
          fp);
}

static void report(const struct scenario *sc, const struct lyapunov_result *r, const char *dir)
{
    printf("%s: %ld base points (%ld converged to the reference, %ld measured, %ld saturated)\n",
           sc->name, r->done, r->converged, r->measured, r->saturated);
    printf("lambda = %.4f +- %.4f per loss event (ensemble-mean slope %.4f +- %.4f, k <= %zu); "
           "K1 = %.4f +- %.4f\n",
           r->lambda, r->lambda_se, r->lambda_fit, r->lambda_fit_se, r->kfit, r->K1, r->K1_se);
    printf("outputs: %s/\n", dir);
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

/* Options that belong to one mode only, given in the other: named and refused. */
static int mode_check(int fsle, const char *given_l, const char *given_f)
{
    if (fsle && given_l) {
        fprintf(stderr, "tcpchaos lyapunov: --%s: not an option of --fsle\n", given_l);
        return 1;
    }
    if (!fsle && given_f) {
        fprintf(stderr, "tcpchaos lyapunov: --%s: needs --fsle\n", given_f);
        return 1;
    }
    return 0;
}

static int run_fsle(struct cc_common *cc, const struct scenario *sc, struct fsle_opts *o,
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

int cmd_lyapunov(int argc, char **argv)
{
    static const struct option opts[] = {{"bases", required_argument, 0, 'm'},
                                         {"skip", required_argument, 0, 's'},
                                         {"spacing", required_argument, 0, 'p'},
                                         {"delta", required_argument, 0, 'D'},
                                         {"horizon", required_argument, 0, 'k'},
                                         {"saturate", required_argument, 0, 'x'},
                                         {"fsle", no_argument, 0, 'F'},
                                         {"delta0", required_argument, 0, '0'},
                                         {"ratio", required_argument, 0, 'r'},
                                         {"thresholds", required_argument, 0, 'n'},
                                         {"max-events", required_argument, 0, 'e'},
                                         {"plateau", required_argument, 0, 'P'},
                                         {"renorm", required_argument, 0, 'R'},
                                         {"probes", required_argument, 0, 'M'},
                                         {"seed", required_argument, 0, 'S'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "lyapunov");
    struct lyapunov_opts o;
    lyapunov_defaults(&o);
    struct fsle_opts f;
    fsle_defaults(&f);
    const char *only_l = NULL, *only_f = NULL; /* an option of one mode, given */
    int fsle = 0;
    long n = 0;
    int c, bad = 0;
    optind = 1;
    while (!bad && (c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r != 0) {
            bad = r < 0;
            continue;
        }
        switch (c) {
        case 'm':
            bad = cc_long(&cc, "bases", optarg, 1, 1000000, &o.bases);
            f.bases = o.bases;
            break;
        case 'k':
            bad = cc_long(&cc, "horizon", optarg, 1, 100000, &n);
            o.horizon = f.horizon = n;
            break;
        case 's':
            bad = cc_time(&cc, "skip", optarg, &o.skip);
            f.skip = o.skip;
            break;
        case 'p':
            bad = cc_time(&cc, "spacing", optarg, &o.spacing);
            if (!bad && o.spacing <= 0) {
                fprintf(stderr, "tcpchaos lyapunov: --spacing: must be positive\n");
                bad = 1;
            }
            f.spacing = o.spacing;
            break;
        case 'D':
            bad = cc_double(&cc, "delta", optarg, 1e-300, 1e6, &o.delta);
            only_l = "delta";
            break;
        case 'x':
            bad = cc_double(&cc, "saturate", optarg, 1e-300, 1e9, &o.saturate);
            only_l = "saturate";
            break;
        case 'F':
            fsle = 1;
            break;
        case '0':
            bad = cc_double(&cc, "delta0", optarg, 1e-300, 1e6, &f.grid.delta0);
            only_f = "delta0";
            break;
        case 'r':
            bad = cc_double(&cc, "ratio", optarg, 1.01, 1e6, &f.grid.ratio);
            only_f = "ratio";
            break;
        case 'n':
            bad = cc_long(&cc, "thresholds", optarg, 1, FSLE_MAX - 1, &n);
            f.grid.n = (int)n;
            only_f = "thresholds";
            break;
        case 'e':
            bad = cc_long(&cc, "max-events", optarg, 1, 1000000000, &f.max_events);
            only_f = "max-events";
            break;
        case 'R':
            bad = cc_double(&cc, "renorm", optarg, 1e-300, 1e9, &f.renorm);
            only_f = "renorm";
            break;
        case 'M':
            bad = cc_long(&cc, "probes", optarg, 1, 10000, &f.probes);
            only_f = "probes";
            break;
        case 'P':
            bad = plateau_opt(&cc, optarg, &f);
            only_f = "plateau";
            break;
        case 'S':
            bad = cc_long(&cc, "seed", optarg, 0, 2147483647, &n);
            f.seed = (uint64_t)n;
            only_f = "seed";
            break;
        case 'h':
            usage(stdout);
            return EXIT_OK;
        default:
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (bad || mode_check(fsle, only_l, only_f)) return EXIT_BADINPUT;
    if (optind != argc - 1) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    char dbuf[512], err[1200], notice[256];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    if (fsle) return run_fsle(&cc, &sc, &f, dir);
    struct exp_ctl ctl;
    cc_ctl(&cc, &ctl);
    struct outdir od;
    if ((rc = cc_out_begin(&cc, dir, &od)) != 0) return rc;
    o.anadir = od.tmp; /* K1's analysis/ goes into the output directory */
    o.anarender = cc.render;
    struct lyapunov_result r;
    rc = cc_status(&cc, lyapunov_run(&sc, &o, &ctl, &r, err, sizeof err), err);
    if (rc) {
        outdir_abort(&od);
    } else {
        int wbad = lyapunov_write(od.tmp, &sc, &o, &r, cc.render, notice, sizeof notice);
        rc = cc_out_end(&cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc.quiet) report(&sc, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status(); /* 128 + the signal */
    lyapunov_free(&r);
    return rc;
}

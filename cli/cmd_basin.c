/* cmd_basin.c: `tcpchaos basin SCENARIO --at T --radius R (--grid K | --samples M)`: the
 * command line of the basin experiment (chaos/exp_basin.h). */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_basin.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos basin SCENARIO --at T --radius R (--grid K | --samples M) [options]\n"
          "Which perturbations of the windows at T vanish once every window has been halved?\n\n"
          "  --at T          base point, s (default 120)\n"
          "  --radius R      half-side of the perturbation cube, packets (default 0.002)\n"
          "  --grid K        K points per flow, K^N perturbations (default 7)\n"
          "  --samples M     M uniform random perturbations instead of a grid\n"
          "  --seed S        seed of --samples (default 1)\n"
          "  --halvings H    compare after every window was halved H times (default 1)\n" CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: basin.json, basin.csv (every perturbation), fraction.csv (converging\n"
          "fraction vs |dw|), trajectory.csv, basin.gp/.png/.svg (Fig. 8).\n"
          "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
          fp);
}

static void report(const struct scenario *sc, const struct basin_opts *o,
                   const struct basin_result *r, const char *dir)
{
    printf("%s: %ld of %ld perturbations (|dw|inf <= %g) converge after every window was "
           "halved %ld time(s)\n",
           sc->name, r->nconv, r->ndone - r->nended, o->radius, o->halvings);
    printf("largest converging |dw| = %.4g (Linf %.4g); smallest diverging |dw| = %.4g (Linf "
           "%.4g)\n",
           r->max_conv, r->max_conv_inf, r->min_div, r->min_div_inf);
    printf("outputs: %s/\n", dir);
}

/* The experiment on the loaded scenario into its directory, and the report. */
static int run(struct cc_common *cc, const struct scenario *sc, const struct basin_opts *o)
{
    char dbuf[512], err[1200], notice[256];
    const char *dir = cc_outdir(cc, sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct exp_ctl ctl;
    cc_ctl(cc, &ctl);
    struct basin_result r;
    int rc = cc_status(cc, basin_run(sc, o, &ctl, &r, err, sizeof err), err);
    struct outdir od;
    if (!rc && !(rc = cc_out_begin(cc, dir, &od))) {
        int wbad = basin_write(od.tmp, sc, o, &r, cc->render, notice, sizeof notice);
        rc = cc_out_end(cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc->quiet) report(sc, o, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status(); /* 128 + the signal */
    basin_free(&r);
    return rc;
}

int cmd_basin(int argc, char **argv)
{
    static const struct option opts[] = {{"at", required_argument, 0, 'a'},
                                         {"radius", required_argument, 0, 'r'},
                                         {"grid", required_argument, 0, 'g'},
                                         {"samples", required_argument, 0, 'm'},
                                         {"seed", required_argument, 0, 'S'},
                                         {"halvings", required_argument, 0, 'H'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "basin");
    struct basin_opts o;
    basin_defaults(&o);
    long seed = 1;
    int c, bad = 0, have_grid = 0;
    optind = 1;
    while (!bad && (c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r != 0) {
            bad = r < 0;
            continue;
        }
        switch (c) {
        case 'a':
            bad = cc_time(&cc, "at", optarg, &o.at);
            break;
        case 'r':
            bad = cc_double(&cc, "radius", optarg, 0, 1e6, &o.radius);
            break;
        case 'g':
            bad = cc_long(&cc, "grid", optarg, 1, 1000000, &o.grid), have_grid = 1;
            break;
        case 'm':
            bad = cc_long(&cc, "samples", optarg, 1, 100000000, &o.samples);
            break;
        case 'S':
            bad = cc_long(&cc, "seed", optarg, 0, 1L << 62, &seed);
            break;
        case 'H':
            bad = cc_long(&cc, "halvings", optarg, 1, 1000, &o.halvings);
            break;
        case 'h':
            usage(stdout);
            return EXIT_OK;
        default:
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (bad) return EXIT_BADINPUT;
    if (optind != argc - 1) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    if (have_grid && o.samples) {
        fprintf(stderr, "tcpchaos basin: --grid and --samples exclude each other\n");
        return EXIT_BADINPUT;
    }
    o.seed = (uint64_t)seed;
    struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    rc = run(&cc, &sc, &o);
    scenario_free(&sc);
    return rc;
}

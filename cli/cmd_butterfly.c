/* cmd_butterfly.c: `tcpchaos butterfly SCENARIO --at T --delta D [--until U]`: the command
 * line of the butterfly experiment (chaos/exp_butterfly.h). */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_butterfly.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos butterfly SCENARIO --at T --delta D [options]\n"
          "Run SCENARIO to time T, clone it, add D to the perturbed flows' cwnd_ in the twin, and\n"
          "follow both to --until.\n\n"
          "  --at T          perturbation time, s (default 120)\n"
          "  --delta D       added to each perturbed window, packets (default 0.01)\n"
          "  --until U       end of the comparison, s (default 400)\n"
          "  --flows LIST    perturbed flows, 1-based, comma-separated (default: all)\n"
          "  --dt S          sampling interval of the trajectories, s (default 0.1)\n"
          "  --depart X      the dominant flow departs when |dw| > X packets (default 1)\n" CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: butterfly.json, trajectories.csv, divergence.csv, losses_ref.csv,\n"
          "losses_twin.csv, butterfly.gp/.png/.svg (Fig. 2b), divergence.gp/.png/.svg.\n"
          "Exit status: 0 done, 1 failure, 2 bad input.\n",
          fp);
}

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

/* The experiment on the loaded scenario into its directory, and the report. */
static int run(struct cc_common *cc, const struct scenario *sc, struct butterfly_opts *o,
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

int cmd_butterfly(int argc, char **argv)
{
    static const struct option opts[] = {{"at", required_argument, 0, 'a'},
                                         {"delta", required_argument, 0, 'D'},
                                         {"until", required_argument, 0, 'u'},
                                         {"flows", required_argument, 0, 'f'},
                                         {"dt", required_argument, 0, 't'},
                                         {"depart", required_argument, 0, 'x'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "butterfly");
    struct butterfly_opts o;
    butterfly_defaults(&o);
    const char *flows = NULL;
    int c, bad = 0;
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
        case 'u':
            bad = cc_time(&cc, "until", optarg, &o.until);
            break;
        case 't':
            bad = cc_time(&cc, "dt", optarg, &o.dt);
            break;
        case 'D':
            bad = cc_double(&cc, "delta", optarg, -1e6, 1e6, &o.delta);
            break;
        case 'x':
            bad = cc_double(&cc, "depart", optarg, 0, 1e9, &o.depart);
            break;
        case 'f':
            flows = optarg;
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
    struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    rc = run(&cc, &sc, &o, flows);
    scenario_free(&sc);
    return rc;
}

/* cmd_orbit.c: `tcpchaos orbit SCENARIO [--ics K] [--max-events M] [--clock integer|ns2]`: the
 * command line of the orbit experiment (chaos/exp_orbit.h). */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_orbit.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"

static void usage(FILE *fp)
{
    fputs(
        "usage: tcpchaos orbit SCENARIO [options]\n"
        "Exact periodic-orbit detection: hash the whole relative state at every loss instant,\n"
        "confirm the first recurrence by full comparison and by one more period.\n\n"
        "  --ics K           initial conditions (start times, initial windows; default 5)\n"
        "  --max-events M    give up after M loss events per condition (default 200000)\n"
        "  --clock MODE      'integer' (exact integer-time clock, default) or 'ns2' (ns-2.35's\n"
        "                    double clock: recurrences of the integer state need not persist)\n"
        "  --hash-bits B     hash width (default 64; fewer forces collisions: for tests)\n"
        "  --keep-states     confirm from stored states instead of replaying (for tests)\n" CC_HELP
        "  -h, --help        this help\n\n"
        "Outputs in DIR: orbit.json, orbits.csv, words.csv, losses.csv (condition 0),\n"
        "section.csv + orbit.gp/.png/.svg, analysis/ (entropies for the GOY estimate).\n"
        "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
        fp);
}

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

int cmd_orbit(int argc, char **argv)
{
    static const struct option opts[] = {{"ics", required_argument, 0, 'k'},
                                         {"max-events", required_argument, 0, 'm'},
                                         {"clock", required_argument, 0, 'c'},
                                         {"hash-bits", required_argument, 0, 'b'},
                                         {"keep-states", no_argument, 0, 'K'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "orbit");
    struct orbit_exp_opts o;
    orbit_exp_defaults(&o);
    long maxev = (long)o.find.max_events, bits = o.find.hash_bits;
    int c, bad = 0;
    optind = 1;
    while (!bad && (c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r != 0) {
            bad = r < 0;
            continue;
        }
        switch (c) {
        case 'k':
            bad = cc_long(&cc, "ics", optarg, 1, ORBIT_MAX_ICS, &o.ics);
            break;
        case 'm':
            bad = cc_long(&cc, "max-events", optarg, 1, 100000000, &maxev);
            break;
        case 'b':
            bad = cc_long(&cc, "hash-bits", optarg, 1, 64, &bits);
            break;
        case 'K':
            o.find.keep_states = 1;
            break;
        case 'c':
            o.find.int_clock = !strcmp(optarg, "integer");
            if (!o.find.int_clock && strcmp(optarg, "ns2")) {
                fprintf(stderr, "tcpchaos orbit: --clock: expected 'integer' or 'ns2', got '%s'\n",
                        optarg);
                return EXIT_BADINPUT;
            }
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
    o.find.max_events = (size_t)maxev;
    o.find.hash_bits = (int)bits;
    struct exp_ctl ctl;
    cc_ctl(&cc, &ctl);
    char err[1200], notice[256], dbuf[512];
    if (cc.model) /* refused before the scenario is read */
        return cc_status(&cc, orbit_exp_run(NULL, &o, &ctl, NULL, err, sizeof err), err);
    int has_dur = 0;
    for (int i = 0; i < cc.nsets; i++)
        has_dur |= !strncmp(cc.sets[i], "duration=", 9);
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    if (!has_dur) /* the run must not end before the orbit is found (--max-events bounds it) */
        sc.duration = (tc_time)1000000000 * TC_S;
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct outdir od;
    if ((rc = cc_out_begin(&cc, dir, &od)) != 0) return rc;
    o.anadir = od.tmp;
    o.anarender = cc.render;
    struct orbit_exp_result r;
    rc = cc_status(&cc, orbit_exp_run(&sc, &o, &ctl, &r, err, sizeof err), err);
    if (rc) {
        outdir_abort(&od);
    } else {
        for (long k = 0; k < r.nics; k++)
            if (r.ic[k].failed)
                fprintf(stderr, "tcpchaos orbit: condition %ld failed (out of memory?)\n", k);
        if (r.ana_err[0]) fprintf(stderr, "tcpchaos orbit: analysis: %s\n", r.ana_err);
        int wbad = orbit_exp_write(od.tmp, &sc, &o, &r, cc.render, notice, sizeof notice);
        rc = cc_out_end(&cc, &od, wbad, dir, notice);
    }
    if (!rc && !cc.quiet) report(&sc, &o, &r, dir);
    if (!rc && !r.complete) rc = sigclean_status(); /* 128 + the signal */
    orbit_exp_free(&r);
    return rc;
}

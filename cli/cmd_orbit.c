/* cmd_orbit.c: `tcpchaos orbit SCENARIO [--ics K] [--max-events M] [--clock integer|ns2]`: the
 * command line of the orbit experiment (chaos/exp_orbit.h). */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_orbit.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "cli/exp_cli.h"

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
    char err[1200];
    if (cc.model) /* refused before the scenario is read */
        return cc_status(&cc, orbit_exp_run(NULL, &o, &ctl, NULL, err, sizeof err), err);
    int has_dur = 0;
    for (int i = 0; i < cc.nsets; i++)
        has_dur |= !strncmp(cc.sets[i], "duration=", 9);
    struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    if (!has_dur) /* the run must not end before the orbit is found (--max-events bounds it) */
        sc.duration = (tc_time)1000000000 * TC_S;
    rc = orbit_cli_run(&cc, &sc, &o, &ctl);
    scenario_free(&sc);
    return rc;
}

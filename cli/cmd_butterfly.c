/* cmd_butterfly.c: `tcpchaos butterfly SCENARIO --at T --delta D [--until U]`: the command
 * line of the butterfly experiment (chaos/exp_butterfly.h). */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_butterfly.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "cli/exp_cli.h"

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
    rc = butterfly_cli_run(&cc, &sc, &o, flows);
    scenario_free(&sc);
    return rc;
}

/* cmd_lyapunov.c: `tcpchaos lyapunov SCENARIO [--bases M] [--delta D] ...`: the command line
 * of the Lyapunov experiment (chaos/exp_lyapunov.h) and, with --fsle, of the finite-size
 * Lyapunov exponent (chaos/exp_fsle.h). */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/exp_lyapunov.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "cli/cmd_fsle.h"
#include "cli/exp_cli.h"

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
          "10)\n\n",
          fp);
    fsle_cli_usage(fp);
    fputs(CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: lyapunov.json, lyapunov.csv (mean ln(|dw_k|/|dw0|) per loss event k),\n"
          "bases.csv, losses.csv (reference), analysis/ (K1), lyapunov.gp/.png/.svg.\n"
          "With --fsle: fsle.json, fsle.csv (one row per threshold), fsle_bases.csv,\n"
          "losses.csv, analysis/ (K1), fsle.gp/.png/.svg.\n"
          "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
          fp);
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

int cmd_lyapunov(int argc, char **argv)
{
    static const struct option opts[] = {{"bases", required_argument, 0, 'm'},
                                         {"skip", required_argument, 0, 's'},
                                         {"spacing", required_argument, 0, 'p'},
                                         {"delta", required_argument, 0, 'D'},
                                         {"horizon", required_argument, 0, 'k'},
                                         {"saturate", required_argument, 0, 'x'},
                                         {"fsle", no_argument, 0, 'F'},
                                         FSLE_LONGOPTS,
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
        if (r == 0) { /* 0 taken, 1 bad, -1 not an --fsle option */
            int fr = fsle_cli_option(&cc, c, optarg, &f, &only_f);
            r = fr == 0 ? 1 : fr == 1 ? -1 : 0;
        }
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
    struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    char dbuf[512];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    rc = !dir   ? EXIT_FAIL
         : fsle ? fsle_cli_run(&cc, &sc, &f, dir)
                : lyapunov_cli_run(&cc, &sc, &o, dir);
    scenario_free(&sc);
    return rc;
}

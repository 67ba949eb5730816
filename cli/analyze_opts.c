/* analyze_opts.c: the options of `tcpchaos analyze` into struct ana_opts. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli/analyze.h"
#include "cli/cli.h"

static int bad(const char *opt, const char *val, const char *why)
{
    fprintf(stderr, "tcpchaos analyze: option %s: '%s': %s\n", opt, val, why);
    return EXIT_BADINPUT;
}

static int parse_q(const char *s, struct ana_opts *o)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", s);
    o->nq = 0;
    for (char *save = buf, *tok; (tok = strsep(&save, ",")) != NULL;) {
        double q;
        if (o->nq == SYM_MAX_Q || cli_double(tok, &q) || q < -20 || q > 20) return -1;
        for (int k = 0; k < o->nq; k++)
            if (o->q[k] == q) return -1;
        o->q[o->nq++] = q;
    }
    return o->nq ? 0 : -1;
}

int analyze_parse(int argc, char **argv, struct ana_opts *o, const char **dir)
{
    enum { SKIP = 256, NMAX, FITN, FITEPS, Q, QQ, MFN, SCALES };
    enum { MINM = SCALES + 1, NORENDER, EST, BOOT, BOOTB, BOOTS, K0C };
    static const struct option lo[] = {{"skip", 1, 0, SKIP},
                                       {"nmax", 1, 0, NMAX},
                                       {"fit-n", 1, 0, FITN},
                                       {"fit-eps", 1, 0, FITEPS},
                                       {"q", 1, 0, Q},
                                       {"Q", 1, 0, QQ},
                                       {"mf-n", 1, 0, MFN},
                                       {"scales", 1, 0, SCALES},
                                       {"min-match", 1, 0, MINM},
                                       {"no-render", 0, 0, NORENDER},
                                       {"help", 0, 0, 'h'},
                                       {"boot", 1, 0, BOOT},
                                       {"boot-block", 1, 0, BOOTB},
                                       {"boot-seed", 1, 0, BOOTS},
                                       {"estimator", 1, 0, EST},
                                       {"k0", 1, 0, K0C},
                                       {0, 0, 0, 0}};
    int c, v;
    double a, b;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, "h", lo, NULL)) != -1) {
        const char *name = optind > 1 ? argv[optind - 1] : "?";
        switch (c) {
        case SKIP:
            if (cli_double(optarg, &o->skip) || o->skip < 0)
                return bad("--skip", optarg, "expected seconds >= 0");
            break;
        case NMAX:
            if (cli_int(optarg, 1, 64, &o->nmax))
                return bad("--nmax", optarg, "expected an integer 1..64");
            break;
        case FITN:
            /* B at most the longest word (--nmax <= 64): (int)B is defined */
            if (cli_range(optarg, &a, &b) || a < 1 || b > 64 || a != floor(a) || b != floor(b))
                return bad("--fit-n", optarg, "expected A:B, integers 1 <= A < B <= 64");
            o->fit_n[0] = (int)a;
            o->fit_n[1] = (int)b;
            break;
        case FITEPS:
            if (cli_range(optarg, &a, &b) || a <= 0)
                return bad("--fit-eps", optarg, "expected A:B with 0 < A < B");
            o->fit_eps[0] = a;
            o->fit_eps[1] = b;
            break;
        case Q:
            if (parse_q(optarg, o))
                return bad("--q", optarg, "expected distinct numbers in [-20,20], at most 16");
            break;
        case QQ:
            if (cli_double(optarg, &o->Q) || o->Q <= 0)
                return bad("--Q", optarg, "expected a positive number of packets");
            o->has_Q = 1;
            break;
        case MFN:
            if (cli_int(optarg, 1, 64, &o->mf_n))
                return bad("--mf-n", optarg, "expected an integer 1..64");
            break;
        case SCALES:
            if (cli_int(optarg, 3, ANA_MAX_SCALES, &v))
                return bad("--scales", optarg, "expected an integer 3..40");
            o->scales = v;
            break;
        case MINM:
            if (cli_int(optarg, 1, 1 << 30, &v))
                return bad("--min-match", optarg, "expected a positive integer");
            o->min_match = (size_t)v;
            break;
        case EST:
            if (!strcmp(optarg, "plateau"))
                o->est = SYM_EST_PLATEAU;
            else if (!strcmp(optarg, "slope"))
                o->est = SYM_EST_SLOPE;
            else
                return bad("--estimator", optarg, "expected plateau or slope");
            break;
        case K0C:
            if (!strcmp(optarg, "chao1"))
                o->k0_h = SYM_H_CHAO1;
            else if (!strcmp(optarg, "seen"))
                o->k0_h = SYM_H_LNN;
            else
                return bad("--k0", optarg, "expected chao1 or seen");
            break;
        case BOOT:
            if (cli_int(optarg, 0, 100000, &o->boot) || o->boot == 1)
                return bad("--boot", optarg, "expected 0 (none) or 2..100000 replicates");
            break;
        case BOOTB:
            if (cli_int(optarg, 1, 1 << 30, &v))
                return bad("--boot-block", optarg, "expected a positive integer");
            o->boot_block = (size_t)v;
            break;
        case BOOTS:
            if (cli_int(optarg, 0, 1 << 30, &v))
                return bad("--boot-seed", optarg, "expected an integer 0..2^30");
            o->boot_seed = (uint64_t)v;
            break;
        case NORENDER:
            o->render = 0;
            break;
        case 'h':
            analyze_usage(stdout);
            return -1;
        default:
            fprintf(stderr, "tcpchaos analyze: unknown or incomplete option '%s'\n", name);
            analyze_usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (optind != argc - 1) {
        fprintf(stderr, "tcpchaos analyze: expected exactly one run directory\n");
        analyze_usage(stderr);
        return EXIT_BADINPUT;
    }
    *dir = argv[optind];
    return 0;
}

/* analyze.c: `tcpchaos analyze DIR`: option parsing and the atomic DIR/analysis/ output. The
 * measurements live in analysis/ (ana_run); this file only turns argv into ana_opts. */
#include "analysis/ana.h"
#include "cli/cli.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: tcpchaos analyze DIR [options]\n"
            "Chaos analysis of a run directory (DIR/losses.csv, DIR/summary.json); writes\n"
            "DIR/analysis/: analysis.json, CSV data, gnuplot scripts, PNG and SVG figures.\n\n"
            "  --skip SECONDS   drop loss events before this simulated time (transient)\n"
            "  --nmax N         longest word for N(n) and Kq(n) (default 20; at most 64/bits)\n"
            "  --fit-n A:B      entropies over word lengths A..B (default: automatic)\n"
            "  --estimator E    entropies: plateau (of h(n) = H(n+1) - H(n), default) or slope\n"
            "  --boot R         moving-block bootstrap replicates for the errors (default 100; 0: "
            "none)\n"
            "  --boot-block L   bootstrap block length in symbols (default: max(M^1/3, 4 n))\n"
            "  --boot-seed S    bootstrap random seed (default 1)\n"
            "  --fit-eps A:B    fit dimensions over box sizes A <= eps <= B (default: automatic)\n"
            "  --q LIST         Renyi orders, comma separated (default 0,0.5,1,2,3)\n"
            "  --Q VALUE        loss surface sum w = Q (default: summary.json loss_surface.Q)\n"
            "  --mf-n N         word length of the P(x) figure (default 10)\n"
            "  --scales K       box sizes eps = extent/2 ... extent/2^K (default 12)\n"
            "  --min-match M    period: symbols that must repeat beyond one period (default 64)\n"
            "  --no-render      write data and scripts but do not run gnuplot\n"
            "  -h, --help       this text\n\n"
            "Exit status: 0 done, 1 runtime failure, 2 bad input (options or files).\n"
            "See docs/analysis.md for the measurements and docs/figures.md for the figures.\n");
}

static int bad(const char *opt, const char *val, const char *why)
{
    fprintf(stderr, "tcpchaos analyze: option %s: '%s': %s\n", opt, val, why);
    return EXIT_BADINPUT;
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && !errno && isfinite(*v) ? 0 : -1;
}

static int parse_int(const char *s, int lo, int hi, int *v)
{
    char *end;
    errno = 0;
    long x = strtol(s, &end, 10);
    if (end == s || *end || errno || x < lo || x > hi) return -1;
    *v = (int)x;
    return 0;
}

/* "A:B" with A < B (A <= B for integers). */
static int parse_range(const char *s, double *a, double *b)
{
    char buf[128];
    snprintf(buf, sizeof buf, "%s", s);
    char *colon = strchr(buf, ':');
    if (!colon) return -1;
    *colon = '\0';
    return parse_double(buf, a) || parse_double(colon + 1, b) || !(*a < *b) ? -1 : 0;
}

static int parse_q(const char *s, struct ana_opts *o)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", s);
    o->nq = 0;
    for (char *save = buf, *tok; (tok = strsep(&save, ",")) != NULL;) {
        double q;
        if (o->nq == SYM_MAX_Q || parse_double(tok, &q) || q < -20 || q > 20) return -1;
        for (int k = 0; k < o->nq; k++)
            if (o->q[k] == q) return -1;
        o->q[o->nq++] = q;
    }
    return o->nq ? 0 : -1;
}

static int parse_opts(int argc, char **argv, struct ana_opts *o, const char **dir)
{
    enum {
        SKIP = 256,
        NMAX,
        FITN,
        FITEPS,
        Q,
        QQ,
        MFN,
        SCALES,
        MINM,
        NORENDER,
        EST,
        BOOT,
        BOOTB,
        BOOTS
    };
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
                                       {0, 0, 0, 0}};
    int c, v;
    double a, b;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, "h", lo, NULL)) != -1) {
        const char *name = optind > 1 ? argv[optind - 1] : "?";
        switch (c) {
        case SKIP:
            if (parse_double(optarg, &o->skip) || o->skip < 0)
                return bad("--skip", optarg, "expected seconds >= 0");
            break;
        case NMAX:
            if (parse_int(optarg, 1, 64, &o->nmax))
                return bad("--nmax", optarg, "expected an integer 1..64");
            break;
        case FITN:
            /* B at most the longest word (--nmax <= 64): (int)B is defined */
            if (parse_range(optarg, &a, &b) || a < 1 || b > 64 || a != floor(a) || b != floor(b))
                return bad("--fit-n", optarg, "expected A:B, integers 1 <= A < B <= 64");
            o->fit_n[0] = (int)a;
            o->fit_n[1] = (int)b;
            break;
        case FITEPS:
            if (parse_range(optarg, &a, &b) || a <= 0)
                return bad("--fit-eps", optarg, "expected A:B with 0 < A < B");
            o->fit_eps[0] = a;
            o->fit_eps[1] = b;
            break;
        case Q:
            if (parse_q(optarg, o))
                return bad("--q", optarg, "expected distinct numbers in [-20,20], at most 16");
            break;
        case QQ:
            if (parse_double(optarg, &o->Q) || o->Q <= 0)
                return bad("--Q", optarg, "expected a positive number of packets");
            o->has_Q = 1;
            break;
        case MFN:
            if (parse_int(optarg, 1, 64, &o->mf_n))
                return bad("--mf-n", optarg, "expected an integer 1..64");
            break;
        case SCALES:
            if (parse_int(optarg, 3, ANA_MAX_SCALES, &v))
                return bad("--scales", optarg, "expected an integer 3..40");
            o->scales = v;
            break;
        case MINM:
            if (parse_int(optarg, 1, 1 << 30, &v))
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
        case BOOT:
            if (parse_int(optarg, 0, 100000, &o->boot) || o->boot == 1)
                return bad("--boot", optarg, "expected 0 (none) or 2..100000 replicates");
            break;
        case BOOTB:
            if (parse_int(optarg, 1, 1 << 30, &v))
                return bad("--boot-block", optarg, "expected a positive integer");
            o->boot_block = (size_t)v;
            break;
        case BOOTS:
            if (parse_int(optarg, 0, 1 << 30, &v))
                return bad("--boot-seed", optarg, "expected an integer 0..2^30");
            o->boot_seed = (uint64_t)v;
            break;
        case NORENDER:
            o->render = 0;
            break;
        case 'h':
            usage(stdout);
            return -1;
        default:
            fprintf(stderr, "tcpchaos analyze: unknown or incomplete option '%s'\n", name);
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (optind != argc - 1) {
        fprintf(stderr, "tcpchaos analyze: expected exactly one run directory\n");
        usage(stderr);
        return EXIT_BADINPUT;
    }
    *dir = argv[optind];
    return 0;
}

static int load(const char *dir, struct ana_input *in, int *no_summary)
{
    char path[4200], err[4400];
    snprintf(path, sizeof path, "%s/losses.csv", dir);
    if (ana_read_losses(path, in, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos analyze: %s\n", err);
        return EXIT_BADINPUT;
    }
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rc = ana_read_summary(path, in, err, sizeof err);
    if (rc < 0) {
        fprintf(stderr, "tcpchaos analyze: %s\n", err);
        return EXIT_BADINPUT;
    }
    *no_summary = rc > 0;
    return 0;
}

/* "%.4f", or "n/a" for a number that was not measured. */
static const char *f4(char *buf, double x)
{
    if (isnan(x))
        snprintf(buf, 16, "n/a");
    else
        snprintf(buf, 16, "%.4f", x);
    return buf;
}

/* K = value +- error (estimator, window); its parts; the other estimator and the paper's window
 * (with its bootstrap error). */
static void entropy(const char *name, const struct ana_fit *f)
{
    if (!f->ok) {
        printf("  %-4s   not measured (n %d..%d: too short)\n", name, f->lo, f->hi);
        return;
    }
    const struct sym_est *e = &f->e;
    int plateau = f->est == SYM_EST_PLATEAU;
    char b[4][16];
    printf("  %-4s = %.4f +- %s   (%s, n %d..%d, %s)\n", name, f->f.slope, f4(b[0], f->f.se_slope),
           plateau ? "plateau of h(n)" : "slope of H(n)", f->lo, f->hi,
           f->user            ? "user"
           : f->plateau_found ? "auto"
                              : "auto, no plateau");
    printf("         error: %s %s, bootstrap %s;  %s %.4f;  paper (slope n 1..%d) ",
           plateau ? "spread" : "fit", f4(b[1], f->se_window), f4(b[2], f->se_boot),
           plateau ? "slope" : "plateau", plateau ? e->slope.slope : e->plateau, f->paper_hi);
    if (f->paper_ok)
        printf("%.4f +- %s\n", f->paper.slope, f4(b[3], f->paper_se_boot));
    else
        printf("n/a\n");
}

static void dimension(const char *name, const struct ana_fit *f, const struct ana_result *r)
{
    char range[64] = "no scales", b[3][16];
    if (f->lo >= 0 && f->hi < r->nscales && f->lo <= f->hi)
        snprintf(range, sizeof range, "eps %.4g..%.4g", r->scales[f->hi].eps, r->scales[f->lo].eps);
    if (!f->ok) {
        printf("  %-4s   not measured (%s: too short)\n", name, range);
        return;
    }
    printf("  %-4s = %.4f +- %s   (%s, %s)\n", name, f->f.slope, f4(b[0], f->f.se_slope), range,
           f->user            ? "user"
           : f->plateau_found ? "auto"
                              : "auto, no plateau of the local slopes");
    printf("         error: window %s, bootstrap %s\n", f4(b[1], f->se_window),
           f4(b[2], f->se_boot));
}

/* The headline numbers on stdout; everything is in analysis.json. */
static void summary(const struct ana_opts *o, const struct ana_result *r, const char *out)
{
    printf("%zu symbols over %d flows (%zu events skipped)\n", r->m, r->L, r->skipped);
    if (r->boot.replicates)
        printf("  errors: window (+) moving-block bootstrap, %d replicates of blocks of %zu\n",
               r->boot.replicates, r->boot.block);
    entropy("K0", &r->k0);
    for (int k = 0; k < o->nq; k++) {
        char name[16];
        snprintf(name, sizeof name, "K%g", o->q[k]);
        if (o->q[k] != 0) entropy(name, &r->kq[k]);
    }
    if (r->sat.detected)
        printf("  N(n) grows linearly from n = %d: %.1f n %+.1f\n", r->sat.from_n, r->sat.lin.slope,
               r->sat.lin.intercept);
    if (r->period.found)
        printf("  period %zu after a transient of %zu symbols\n", r->period.period,
               r->period.transient);
    if (r->nscales) {
        dimension("D0", &r->d0, r);
        dimension("D2", &r->d2, r);
    }
    printf("written %s/\n", out);
}

int cmd_analyze(int argc, char **argv)
{
    struct ana_opts o;
    ana_opts_default(&o);
    const char *dir = NULL;
    int rc = parse_opts(argc, argv, &o, &dir);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    struct ana_input in = {0};
    int no_summary = 0;
    if ((rc = load(dir, &in, &no_summary)) != 0) {
        ana_input_free(&in);
        return rc;
    }
    size_t used = 0;
    for (size_t i = 0; i < in.n; i++)
        used += in.time[i] >= o.skip;
    if (used < 2) {
        fprintf(stderr,
                "tcpchaos analyze: %s/losses.csv: %zu loss events after --skip %g: "
                "need at least 2\n",
                dir, used, o.skip);
        ana_input_free(&in);
        return EXIT_BADINPUT;
    }
    char out[4200], err[4400];
    snprintf(out, sizeof out, "%s/analysis", dir);
    struct outdir od;
    if (outdir_begin(&od, out) != 0) {
        ana_input_free(&in);
        return outdir_report(&od, "analyze");
    }
    struct ana_result *r = malloc(sizeof *r);
    rc = r ? ana_run(&o, &in, od.tmp, r, err, sizeof err) : -1;
    if (!r) snprintf(err, sizeof err, "out of memory");
    if (rc == 0 && outdir_commit(&od) != 0) {
        snprintf(err, sizeof err, "%s", od.why);
        rc = -1;
    }
    if (rc != 0) {
        outdir_abort(&od);
        fprintf(stderr, "tcpchaos analyze: %s\n", err);
    } else {
        if (r->notice[0]) fprintf(stderr, "tcpchaos analyze: note: %s\n", r->notice);
        if (!r->has_Q)
            fprintf(stderr, "tcpchaos analyze: note: loss surface omitted: %s/summary.json %s\n",
                    dir, no_summary ? "not found (give --Q)" : "has no loss_surface.Q (give --Q)");
        summary(&o, r, out);
    }
    free(r);
    ana_input_free(&in);
    return rc ? EXIT_FAIL : EXIT_OK;
}

/* cmd_sweep.c: `tcpchaos sweep SPEC -o DIR [-j N] [--shard I/N]` and
 * `tcpchaos sweep merge -o OUT DIR...`: parse, call chaos/sweep.h, print. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "chaos/sweep.h"
#include "cli/cli.h"

enum { EXIT_SOME_FAILED = 3, EXIT_INTERRUPTED = 130 }; /* 130: as the other pool commands */

static void usage(FILE *fp)
{
    fputs(
        "usage: tcpchaos sweep SPEC -o DIR [-j N] [--shard I/N] [--no-render] [-q]\n"
        "       tcpchaos sweep merge -o OUT DIR...\n"
        "Run a parameter study (docs/sweeps.md): every point of the spec's axes, times its\n"
        "ensemble, on its engines; analyse each run; write DIR/results.csv, DIR/results.json\n"
        "and DIR/figures/. Rerunning the same command resumes: only missing or failed runs run.\n\n"
        "  -o, --output DIR   the sweep directory (created, or an earlier one resumed)\n"
        "  -j, --jobs N       worker processes (default: one per CPU)\n"
        "      --shard I/N    only the points with index % N == I (0 <= I < N)\n"
        "      --no-render    write the figures' scripts and data but do not run gnuplot\n"
        "  -q, --quiet        no summary on stdout\n"
        "  -h, --help         this help\n\n"
        "merge: the table of shard directories DIR... of one spec into OUT, byte-identical to\n"
        "a single run of the whole spec; refuses shards of different specs or missing shards.\n"
        "Exit status: 0 done, 1 runtime failure, 2 bad spec or options (before anything runs)\n"
        "or DIR not ours, 3 finished but some runs failed, 130 interrupted (rerun to finish).\n",
        fp);
}

static int parse_int(const char *s, int lo, int hi, int *v)
{
    char *end;
    long x = strtol(s, &end, 10);
    if (end == s || *end || x < lo || x > hi) return -1;
    *v = (int)x;
    return 0;
}

static int status(int rc, const char *err, const struct sw_report *r, const char *out, int quiet)
{
    if (rc == SW_FAIL || rc == SW_REFUSED) {
        fprintf(stderr, "tcpchaos sweep: %s\n", err);
        return rc == SW_REFUSED ? EXIT_BADINPUT : EXIT_FAIL;
    }
    if (!quiet) {
        if (r->ex.runs)
            printf("%zu runs: %zu done before, %zu ran (%zu failed), %zu not run; %.1f s\n",
                   r->ex.runs, r->ex.done_before, r->ex.ran, r->ex.failed, r->ex.missing,
                   r->ex.wall);
        printf("%zu points: %zu runs ok, %zu failed, %zu missing\nwritten %s/results.csv, "
               "%s/results.json\n",
               r->tot.points, r->tot.ok, r->tot.failed, r->tot.missing, out, out);
    }
    if (r->notice[0]) fprintf(stderr, "tcpchaos sweep: note: %s\n", r->notice);
    if (rc == SW_INTERRUPTED) {
        fprintf(stderr,
                "tcpchaos sweep: interrupted; finished runs are kept in %s/runs: run the "
                "same command again to finish\n",
                out);
        return EXIT_INTERRUPTED;
    }
    if (rc == SW_SOME_FAILED) {
        fprintf(stderr, "tcpchaos sweep: %zu runs failed, %zu missing (errors in %s/results.csv)\n",
                r->tot.failed, r->tot.missing, out);
        return EXIT_SOME_FAILED;
    }
    return EXIT_OK;
}

struct args {
    const char *out;
    struct sw_opts o;
    int quiet;
};

/* argv of `sweep SPEC ...` (merge 0) or `sweep merge ...` (merge 1, no -j or --shard): -1 to
 * go on, else the exit status. */
static int parse(int argc, char **argv, int merge, struct args *a)
{
    static const struct option lo[] = {
        {"output", 1, 0, 'o'}, {"no-render", 0, 0, 'R'}, {"quiet", 0, 0, 'q'}, {"help", 0, 0, 'h'},
        {"jobs", 1, 0, 'j'},   {"shard", 1, 0, 'S'},     {0, 0, 0, 0}};
    static const struct option merge_lo[] = {{"output", 1, 0, 'o'},
                                             {"no-render", 0, 0, 'R'},
                                             {"quiet", 0, 0, 'q'},
                                             {"help", 0, 0, 'h'},
                                             {0, 0, 0, 0}};
    *a = (struct args){
        .o = {.figures = 1, .exec = {.shard = {0, 1}, .progress = isatty(2), .signals = 1}}};
    optind = 1;
    for (int c; (c = getopt_long(argc, argv, merge ? "o:qh" : "o:j:qh", merge ? merge_lo : lo,
                                 NULL)) != -1;) {
        if (c == 'o') {
            a->out = optarg;
        } else if (c == 'j' && parse_int(optarg, 1, 4096, &a->o.exec.workers)) {
            fprintf(stderr, "tcpchaos sweep: -j '%s': expected a number of workers 1..4096\n",
                    optarg);
            return EXIT_BADINPUT;
        } else if (c == 'S' && sw_shard_parse(&a->o.exec.shard, optarg)) {
            fprintf(stderr, "tcpchaos sweep: --shard '%s': expected I/N with 0 <= I < N\n", optarg);
            return EXIT_BADINPUT;
        } else if (c == 'R') {
            a->o.figures = 0;
        } else if (c == 'q') {
            a->quiet = 1;
        } else if (c == 'h') {
            usage(stdout);
            return EXIT_OK;
        } else if (c != 'j' && c != 'S') {
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    return -1;
}

int cmd_sweep(int argc, char **argv)
{
    int merge = argc >= 2 && !strcmp(argv[1], "merge");
    struct args a;
    int rc = parse(argc - merge, argv + merge, merge, &a);
    if (rc >= 0) return rc;
    char err[2048] = "";
    struct sw_report rep;
    if (merge) {
        if (!a.out || optind >= argc - 1) {
            fprintf(stderr, "tcpchaos sweep merge: expected -o OUT and at least one DIR\n");
            return EXIT_BADINPUT;
        }
        rc = sw_merge(a.out, (const char *const *)argv + 1 + optind, argc - 1 - optind, a.o.figures,
                      &rep, err, sizeof err);
    } else {
        if (optind != argc - 1 || !a.out) {
            fprintf(stderr, "tcpchaos sweep: expected SPEC and -o DIR\n");
            usage(stderr);
            return EXIT_BADINPUT;
        }
        rc = sw_sweep_spec(argv[optind], a.out, &a.o, &rep, err, sizeof err);
    }
    return status(rc, err, &rep, a.out, a.quiet);
}

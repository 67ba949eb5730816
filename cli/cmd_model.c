/* cmd_model.c: `tcpchaos model SCENARIO [-o DIR] [--duration S] [--set k=v]... [--cwnd MODE]`:
 * run the fluid+phase model (docs/model.md) on a scenario and write the same run directory as
 * `tcpchaos run` (losses.csv, summary.json, cwnd.csv) plus model.json, the resolved model.
 * Parse, call chaos/run_write.h, print. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "chaos/run_write.h"
#include "cli/cli.h"
#include "cli/scen_opts.h"

static void model_usage(FILE *fp)
{
    fputs("usage: tcpchaos model SCENARIO [options]\n"
          "Run SCENARIO in the fluid+phase model (docs/model.md). Same scenario files and the\n"
          "same run directory as `tcpchaos run`.\n\n"
          "  -o, --output DIR     run directory (default runs/NAME-model); written atomically\n"
          "      --duration S     simulated seconds (overrides the scenario's duration)\n"
          "      --set KEY=VALUE  any scenario setting, and the model's: model.preset=paper|best,\n"
          "                       model.winner=phase|largest-delay|tcp3,tcp1,tcp2,\n"
          "                       model.overflow=K, model.queue=, model.notify=,\n"
          "                       model.rtt=paper|exact, model.recovery=, model.timeouts=,\n"
          "                       model.slow_start=, model.backoff=, model.rto=RTTS,\n"
          "                       model.fast=, model.macro=SLOTS (true/false; repeatable)\n"
          "      --cwnd MODE      cwnd.csv: 'every' discrete change, a sample interval DT (s), "
          "'off'\n"
          "      --windows MODE   losses.csv: 'all', 'loser' or 'auto' (docs/formats.md)\n"
          "  -q, --quiet          no per-flow table on stdout\n"
          "  -h, --help           this help\n\n"
          "Outputs: DIR/losses.csv, DIR/summary.json (engine \"model\"), DIR/cwnd.csv, "
          "DIR/model.json.\n"
          "Exit status: 0 done, 1 runtime failure, 2 bad scenario, options, or a scenario outside\n"
          "the model's class (one drop-tail buffer shared by every flow).\n",
          fp);
}

static void progress(void *ctx, const struct rw_progress *p)
{
    (void)ctx;
    double eta = p->frac > 0 ? p->elapsed * (1 - p->frac) / p->frac : 0;
    fprintf(stderr, "\r[%s model] t=%.0f/%.0f s  %5.1f%%  %llu losses  ETA %.0f s   %s", p->name,
            p->now, p->end, 100 * p->frac, (unsigned long long)p->losses, eta,
            p->final ? "\n" : "");
    fflush(stderr);
}

static int model_to_dir(const struct scenario *sc, struct model *m, const char *dir, int quiet)
{
    struct rw_opts o = {.wall = 1, .progress = isatty(2) ? progress : NULL, .every = 0.25};
    struct rw_result res;
    char err[4400];
    int rc = rw_dir(sc, m, dir, &o, &res, err, sizeof err);
    if (rc != RW_OK) {
        fprintf(stderr, "tcpchaos model: %s\n", err);
        return rc == RW_REFUSED ? EXIT_BADINPUT : EXIT_FAIL;
    }
    if (!quiet) {
        printf("%s (model): %.0f simulated s, %llu loss events, %.3f s wall\n", sc->name,
               res.st.sim_seconds, (unsigned long long)res.st.losses, res.wall);
        summary_print(stdout, sc, &res.st);
        printf("outputs: %s/ (losses.csv, summary.json, model.json%s)\n", dir,
               sc->cwnd ? ", cwnd.csv" : "");
    }
    rw_result_free(&res);
    return EXIT_OK;
}

int cmd_model(int argc, char **argv)
{
    struct scen_opts o;
    int rc = scen_opts_parse(&o, "model", argc, argv, 0, model_usage);
    if (rc >= 0) return rc;
    struct scenario *sc = malloc(sizeof *sc);
    struct model *m = malloc(sizeof *m);
    char err[1200], dflt[256];
    if (!sc || !m) {
        fprintf(stderr, "tcpchaos model: out of memory\n");
        rc = EXIT_FAIL;
    } else if ((rc = scen_opts_load(&o, sc)) == 0) {
        if (rw_model_build(m, sc, o.file, err, sizeof err) != 0) {
            fprintf(stderr, "tcpchaos model: %s\n", err);
            rc = EXIT_BADINPUT;
        } else {
            const char *out = scen_opts_outdir(&o, sc, "-model", dflt, sizeof dflt);
            rc = out ? model_to_dir(sc, m, out, o.quiet) : EXIT_FAIL;
            model_free(m);
        }
        scenario_free(sc);
    }
    free(m);
    free(sc);
    return rc;
}

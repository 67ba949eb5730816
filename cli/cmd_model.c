/* cmd_model.c: `tcpchaos model SCENARIO [-o DIR] [--duration S] [--set k=v]... [--cwnd MODE]`:
 * run the fluid+phase model (docs/model.md) on a scenario and write the same run directory as
 * `tcpchaos run` (losses.csv, summary.json, cwnd.csv) plus model.json, the resolved model. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/scen_opts.h"
#include "engine/summary.h"
#include "engine/trace.h"
#include "model/model.h"
#include "model/model_out.h"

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
          "  -q, --quiet          no per-flow table on stdout\n"
          "  -h, --help           this help\n\n"
          "Outputs: DIR/losses.csv, DIR/summary.json (engine \"model\"), DIR/cwnd.csv, "
          "DIR/model.json.\n"
          "Exit status: 0 done, 1 runtime failure, 2 bad scenario, options, or a scenario outside\n"
          "the model's class (one drop-tail buffer shared by every flow).\n",
          fp);
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static void progress(const struct model *m, const char *name, double t0, int final)
{
    double el = wall_now() - t0;
    double frac = (double)m->n / (double)m->su.end;
    double eta = frac > 0 ? el * (1 - frac) / frac : 0;
    fprintf(stderr, "\r[%s model] t=%.0f/%.0f s  %5.1f%%  %llu losses  ETA %.0f s   %s", name,
            tc_to_s(m->n * m->su.tau_ns), tc_to_s(m->su.end_ns), 100 * frac,
            (unsigned long long)m->losses, eta, final ? "\n" : "");
    fflush(stderr);
}

static void on_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    struct model_out *o = ctx;
    trace_loss(o->tr, t, flow, seqno, o->node, o->link, w);
}

static void on_change(void *ctx, tc_time t, int flow, double w, int ssthresh)
{
    struct model_out *o = ctx;
    trace_cwnd_change(o->tr, t, flow, w, ssthresh);
}

static void on_sample(void *ctx, tc_time t, const double *w)
{
    struct model_out *o = ctx;
    trace_cwnd_sample(o->tr, t, w);
}

static FILE *open_in(const struct outdir *o, const char *name)
{
    char path[4200];
    return fopen(outdir_path(o, name, path, sizeof path), "w");
}

static int model_to_dir(const struct scenario *sc, struct model *m, const char *dir, int quiet)
{
    struct outdir od;
    if (outdir_begin(&od, dir) != 0) return outdir_report(&od, "model");
    struct tracer tr = {.sc = sc};
    struct model_out mo = {.tr = &tr, .node = m->su.node, .link = m->su.link};
    int rc = EXIT_FAIL;
    tr.losses = open_in(&od, "losses.csv");
    if (sc->cwnd != CWND_OFF) {
        tr.cwnd = open_in(&od, "cwnd.csv");
        tr.cwnd_grid = sc->cwnd == CWND_GRID;
    }
    if (!tr.losses || (sc->cwnd != CWND_OFF && !tr.cwnd)) {
        fprintf(stderr, "tcpchaos model: cannot write in %s: %s\n", od.tmp, strerror(errno));
        goto done;
    }
    trace_headers(&tr);
    m->hooks = (struct model_hooks){.ctx = &mo, .loss = on_loss};
    if (sc->cwnd == CWND_EVERY) m->hooks.change = on_change;
    if (sc->cwnd == CWND_GRID) {
        m->hooks.sample = on_sample;
        m->sample_dt = sc->cwnd_dt;
    }
    int tty = isatty(2);
    double t0 = wall_now(), last = t0;
    int64_t chunk = m->su.end / 200 + 1;
    while (m->n < m->su.end) {
        model_run(m, m->n + chunk);
        if (tty && wall_now() - last > 0.25) {
            progress(m, sc->name, t0, 0);
            last = wall_now();
        }
    }
    model_finish(m);
    double wall = wall_now() - t0;
    if (tty && wall > 0.25) progress(m, sc->name, t0, 1);
    struct run_stats st;
    model_stats(m, &st);
    st.wall_seconds = wall;
    char path[4200];
    int ok = !tr.failed && fclose(tr.losses) == 0;
    tr.losses = NULL;
    if (tr.cwnd) {
        ok &= fclose(tr.cwnd) == 0;
        tr.cwnd = NULL;
    }
    ok &= summary_write(outdir_path(&od, "summary.json", path, sizeof path), sc, &st) == 0;
    ok &= model_out_json(outdir_path(&od, "model.json", path, sizeof path), sc, m) == 0;
    if (!ok) {
        fprintf(stderr, "tcpchaos model: writing %s failed: %s\n", dir, strerror(errno));
        goto done;
    }
    if (outdir_commit(&od) != 0) {
        rc = outdir_report(&od, "model");
        goto done;
    }
    if (!quiet) {
        printf("%s (model): %.0f simulated s, %llu loss events, %.3f s wall\n", sc->name,
               st.sim_seconds, (unsigned long long)st.losses, wall);
        summary_print(stdout, sc, &st);
        printf("outputs: %s/ (losses.csv, summary.json, model.json%s)\n", dir,
               sc->cwnd ? ", cwnd.csv" : "");
    }
    rc = EXIT_OK;
done:
    if (tr.losses) fclose(tr.losses);
    if (tr.cwnd) fclose(tr.cwnd);
    if (rc != EXIT_OK) outdir_abort(&od);
    return rc;
}

int cmd_model(int argc, char **argv)
{
    struct scen_opts o;
    int rc = scen_opts_parse(&o, "model", argc, argv, 0, model_usage);
    if (rc >= 0) return rc;
    static struct scenario sc; /* large; one per process */
    static struct model m;
    char err[1024];
    if ((rc = scen_opts_load(&o, &sc)) != 0) return rc;
    const char *file = o.file;
    struct model_params p;
    struct model_setup su;
    if (model_params_parse(&p, &sc, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos model: %s\n", err);
        return EXIT_BADINPUT;
    }
    if (model_setup(&su, &sc, &p, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos model: %s: %s\n", file, err);
        return EXIT_BADINPUT;
    }
    model_init(&m, &su, &p);
    char dflt[256];
    const char *out = scen_opts_outdir(&o, &sc, "-model", dflt, sizeof dflt);
    return out ? model_to_dir(&sc, &m, out, o.quiet) : EXIT_FAIL;
}

/* cmd_run.c: `tcpchaos run SCENARIO [-o DIR] [--duration S] [--set k=v]... [--cwnd MODE]
 * [--ns2-trace FILE] [--quiet]`: run the packet-level simulator and write a run directory. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/scen_opts.h"
#include "engine/sim.h"
#include "engine/summary.h"
#include "engine/trace.h"

static void run_usage(FILE *fp)
{
    fputs(
        "usage: tcpchaos run SCENARIO [options]\n"
        "Run SCENARIO (a libconfig file, see docs/scenarios.md) in the packet-level simulator.\n\n"
        "  -o, --output DIR     run directory (default runs/NAME); written atomically\n"
        "      --duration S     simulated seconds (overrides the scenario's duration)\n"
        "      --set KEY=VALUE  override any scenario setting, e.g. tcp.windowInit_=1,\n"
        "                       flows.tcp2.start=0.5, links.r0-r1.limit=80 (repeatable)\n"
        "      --cwnd MODE      cwnd.csv: 'every' change, a sample interval DT (s), or 'off'\n"
        "      --ns2-trace FILE also write an ns-2 queue trace (+ - r d lines) to FILE,\n"
        "                       byte-compatible with ns-2.35's trace-all; '-' for stdout\n"
        "  -q, --quiet          no per-flow table on stdout\n"
        "  -h, --help           this help\n\n"
        "Outputs: DIR/losses.csv, DIR/summary.json, DIR/cwnd.csv (docs/formats.md).\n"
        "Exit status: 0 done, 1 runtime failure, 2 bad scenario or options.\n",
        fp);
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static void progress(const struct sim *s, double t0, int final)
{
    double el = wall_now() - t0;
    double frac = (double)s->now / (double)s->sc->duration;
    double eps = el > 0 ? (double)s->events / el : 0;
    double eta = frac > 0 ? el * (1 - frac) / frac : 0;
    fprintf(stderr, "\r[%s] t=%.0f/%.0f s  %5.1f%%  %.2fM ev/s  ETA %.0f s   %s", s->sc->name,
            tc_to_s(s->now), tc_to_s(s->sc->duration), 100 * frac, eps / 1e6, eta,
            final ? "\n" : "");
    fflush(stderr);
}

static FILE *open_in(const struct outdir *o, const char *name)
{
    char path[4200];
    return fopen(outdir_path(o, name, path, sizeof path), "w");
}

static int run_to_dir(const struct scenario *sc, const char *dir, int quiet)
{
    struct outdir od;
    if (outdir_begin(&od, dir) != 0) return outdir_report(&od, "run");
    struct tracer tr = {.sc = sc};
    struct afile ns2 = {0};
    struct sim s;
    int rc = EXIT_FAIL, have_sim = 0;
    tr.losses = open_in(&od, "losses.csv");
    if (sc->cwnd != CWND_OFF) {
        tr.cwnd = open_in(&od, "cwnd.csv");
        tr.cwnd_grid = sc->cwnd == CWND_GRID;
    }
    int ns2_stdout = !strcmp(sc->ns2_trace, "-");
    FILE *report = ns2_stdout ? stderr : stdout; /* stdout carries the trace then */
    if (ns2_stdout) {
        tr.ns2 = stdout;
    } else if (sc->ns2_trace[0]) {
        if (af_open(&ns2, sc->ns2_trace, NULL) != 0) {
            fprintf(stderr, "tcpchaos run: %s\n", ns2.why);
            if (ns2.refused) rc = EXIT_BADINPUT;
            goto done;
        }
        tr.ns2 = ns2.fp;
    }
    if (!tr.losses || (sc->cwnd != CWND_OFF && !tr.cwnd)) {
        fprintf(stderr, "tcpchaos run: cannot write in %s: %s\n", od.tmp, strerror(errno));
        goto done;
    }
    trace_headers(&tr);
    if (sim_init(&s, sc) != 0) {
        fprintf(stderr, "tcpchaos run: out of memory building the simulation\n");
        goto done;
    }
    have_sim = 1;
    trace_attach(&tr, &s);
    if (sc->cwnd == CWND_GRID) sim_sample_every(&s, sc->cwnd_dt);
    int tty = isatty(2);
    double t0 = wall_now(), last = t0;
    tc_time chunk = sc->duration / 200 > TC_S ? sc->duration / 200 : TC_S;
    while (!sim_run(&s, s.now + chunk)) {
        if (s.stopped < 0) break;
        if (tty && wall_now() - last > 0.25) {
            progress(&s, t0, 0);
            last = wall_now();
        }
    }
    double wall = wall_now() - t0;
    if (tty && wall > 0.25) progress(&s, t0, 1);
    if (s.stopped < 0) {
        fprintf(stderr, "tcpchaos run: out of memory at t=%.9f s\n", tc_to_s(s.now));
        goto done;
    }
    struct run_stats st;
    if (summary_from_sim(&st, &s, wall) != 0) goto done;
    st.losses = tr.nlosses;
    char path[4200];
    int ok = !tr.failed && fclose(tr.losses) == 0;
    tr.losses = NULL;
    if (tr.cwnd) {
        ok &= fclose(tr.cwnd) == 0;
        tr.cwnd = NULL;
    }
    ok &= summary_write(outdir_path(&od, "summary.json", path, sizeof path), sc, &st) == 0;
    if (ns2.fp) {
        ok &= af_close(&ns2, 1) == 0;
        tr.ns2 = NULL;
    } else if (ns2_stdout) {
        ok &= fflush(stdout) == 0;
    }
    if (!ok) {
        fprintf(stderr, "tcpchaos run: writing %s failed: %s\n", dir, strerror(errno));
        summary_release(&st);
        goto done;
    }
    if (outdir_commit(&od) != 0) {
        rc = outdir_report(&od, "run");
        summary_release(&st);
        goto done;
    }
    if (!quiet) {
        fprintf(report, "%s: %.0f simulated s, %llu loss events, %.2f s wall (%.1fM events/s)\n",
                sc->name, st.sim_seconds, (unsigned long long)st.losses, wall,
                wall > 0 ? (double)st.events / wall / 1e6 : 0);
        summary_print(report, sc, &st);
        fprintf(report, "outputs: %s/ (losses.csv, summary.json%s)\n", dir,
                sc->cwnd ? ", cwnd.csv" : "");
    }
    summary_release(&st);
    rc = EXIT_OK;
done:
    if (tr.losses) fclose(tr.losses);
    if (tr.cwnd) fclose(tr.cwnd);
    if (ns2.fp) af_close(&ns2, 0);
    if (rc != EXIT_OK) outdir_abort(&od);
    if (have_sim) sim_free(&s);
    return rc;
}

int cmd_run(int argc, char **argv)
{
    struct scen_opts o;
    int rc = scen_opts_parse(&o, "run", argc, argv, 1, run_usage);
    if (rc >= 0) return rc;
    static struct scenario sc; /* large; one per process */
    if ((rc = scen_opts_load(&o, &sc)) != 0) return rc;
    char dflt[256];
    const char *out = scen_opts_outdir(&o, &sc, "", dflt, sizeof dflt);
    return out ? run_to_dir(&sc, out, o.quiet) : EXIT_FAIL;
}

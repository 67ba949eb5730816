/* run_write.c: a run directory from one packet-level or model run (run_write.h). */
#include "chaos/run_write.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "engine/sim.h"
#include "engine/trace.h"
#include "model/model_out.h"

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static int fail(char *err, size_t len, int rc, const char *fmt, const char *a, const char *b)
{
    snprintf(err, len, fmt, a, b);
    return rc;
}

/* The trace files the scenario asks for, opened in od; the tracer's losses and cwnd. */
static void open_streams(struct tracer *tr, const struct scenario *sc, const struct outdir *od)
{
    char path[4300];
    tr->losses = fopen(outdir_path(od, "losses.csv", path, sizeof path), "w");
    if (sc->cwnd != CWND_OFF) {
        tr->cwnd = fopen(outdir_path(od, "cwnd.csv", path, sizeof path), "w");
        tr->cwnd_grid = sc->cwnd == CWND_GRID;
    }
}

static int streams_ok(const struct tracer *tr, const struct scenario *sc, const struct outdir *od,
                      char *err, size_t len)
{
    if (tr->losses && (sc->cwnd == CWND_OFF || tr->cwnd)) return 0;
    return fail(err, len, RW_FAIL, "cannot write in %s: %s", od->tmp, strerror(errno));
}

/* Close the streams and write summary.json (and model.json); RW_OK or RW_FAIL. */
static int finish(struct tracer *tr, const struct scenario *sc, const struct outdir *od,
                  const struct run_stats *st, const struct model *m, char *err, size_t len)
{
    char path[4300];
    int ok = !tr->failed && fclose(tr->losses) == 0;
    tr->losses = NULL;
    if (tr->cwnd) {
        ok &= fclose(tr->cwnd) == 0;
        tr->cwnd = NULL;
    }
    ok &= summary_write(outdir_path(od, "summary.json", path, sizeof path), sc, st) == 0;
    if (m) ok &= model_out_json(outdir_path(od, "model.json", path, sizeof path), sc, m) == 0;
    return ok ? RW_OK
              : fail(err, len, RW_FAIL, "writing %s failed: %s", od->final, strerror(errno));
}

static void close_streams(struct tracer *tr)
{
    if (tr->losses) fclose(tr->losses);
    if (tr->cwnd) fclose(tr->cwnd);
    tr->losses = tr->cwnd = NULL;
}

static int stopped(const struct rw_opts *o)
{
    return o->stop && *o->stop;
}

/* Call the progress callback when due; *last: elapsed s at the previous call. */
static void report(const struct rw_opts *o, struct rw_progress *p, double t0, double *last,
                   int final)
{
    if (!o->progress) return;
    p->elapsed = wall_now() - t0;
    p->final = final;
    if (final ? p->elapsed <= o->every : p->elapsed - *last <= o->every) return;
    *last = p->elapsed;
    o->progress(o->ctx, p);
}

static int ns2_open(struct afile *ns2, struct tracer *tr, const struct scenario *sc, char *err,
                    size_t len)
{
    if (!strcmp(sc->ns2_trace, "-")) {
        tr->ns2 = stdout;
    } else if (sc->ns2_trace[0]) {
        if (af_open(ns2, sc->ns2_trace, NULL) != 0)
            return fail(err, len, ns2->refused ? RW_REFUSED : RW_FAIL, "%s%s", ns2->why, "");
        tr->ns2 = ns2->fp;
    }
    return RW_OK;
}

static void sim_progress(struct rw_progress *p, const struct sim *s)
{
    p->now = tc_to_s(s->now);
    p->end = tc_to_s(s->sc->duration);
    p->frac = (double)s->now / (double)s->sc->duration;
    p->events = s->events;
}

int rw_packet(const struct scenario *sc, const struct outdir *od, const struct rw_opts *o,
              struct rw_result *res, char *err, size_t len)
{
    struct tracer tr = {.sc = sc};
    struct afile ns2 = {0};
    struct sim *s = NULL;
    int rc;
    open_streams(&tr, sc, od);
    if ((rc = ns2_open(&ns2, &tr, sc, err, len)) != RW_OK) goto done;
    if ((rc = streams_ok(&tr, sc, od, err, len)) != RW_OK) goto done;
    trace_headers(&tr);
    rc = RW_FAIL;
    if (!(s = malloc(sizeof *s)) || sim_init(s, sc) != 0) {
        free(s);
        s = NULL;
        snprintf(err, len, "out of memory building the simulation");
        goto done;
    }
    if (trace_attach(&tr, s) != 0) {
        snprintf(err, len, "out of memory building the simulation");
        goto done;
    }
    if (sc->cwnd == CWND_GRID) sim_sample_every(s, sc->cwnd_dt);
    int slices = o->slices > 0 ? o->slices : 200;
    struct rw_progress p = {.name = sc->name};
    double t0 = wall_now(), last = 0;
    tc_time chunk = sc->duration / slices > TC_S ? sc->duration / slices : TC_S;
    while (!sim_run(s, s->now + chunk) && s->stopped >= 0 && !stopped(o)) {
        sim_progress(&p, s);
        report(o, &p, t0, &last, 0);
    }
    res->wall = wall_now() - t0;
    sim_progress(&p, s);
    report(o, &p, t0, &last, 1);
    if (stopped(o)) {
        rc = RW_STOPPED;
        snprintf(err, len, "interrupted");
    } else if (s->stopped < 0) {
        snprintf(err, len, "out of memory at t=%.9f s", tc_to_s(s->now));
    } else if (summary_from_sim(&res->st, s, o->wall ? res->wall : 0) != 0) {
        snprintf(err, len, "out of memory summarising the run");
    } else {
        res->st.losses = tr.nlosses;
        res->owned = 1;
        rc = finish(&tr, sc, od, &res->st, NULL, err, len);
        if (rc == RW_OK && ns2.fp) {
            tr.ns2 = NULL;
            if (af_close(&ns2, 1) != 0)
                rc = fail(err, len, RW_FAIL, "writing %s failed: %s", sc->ns2_trace,
                          strerror(errno));
        } else if (rc == RW_OK && tr.ns2 == stdout && fflush(stdout) != 0) {
            rc =
                fail(err, len, RW_FAIL, "writing %s failed: %s", "the ns-2 trace", strerror(errno));
        }
        if (rc != RW_OK) rw_result_free(res);
    }
done:
    close_streams(&tr);
    if (ns2.fp) af_close(&ns2, 0);
    if (s) sim_free(s);
    free(s);
    trace_release(&tr);
    return rc;
}

int rw_model_build(struct model *m, const struct scenario *sc, const char *file, char *err,
                   size_t len)
{
    struct model_params p;
    struct model_setup su;
    char why[1024];
    memset(m, 0, sizeof *m); /* model_free(m) is then safe whatever happens */
    if (model_params_parse(&p, sc, why, sizeof why) != 0)
        return fail(err, len, -1, "%s%s", why, "");
    if (model_setup(&su, sc, &p, why, sizeof why) != 0)
        return fail(err, len, -1, file ? "%s: %s" : "%s%s", file ? file : why, file ? why : "");
    int rc = model_init(m, &su, &p);
    model_setup_free(&su);
    if (rc != 0) return fail(err, len, -1, "%s%s", "out of memory", "");
    return 0;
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

static void model_progress(struct rw_progress *p, const struct model *m)
{
    p->now = tc_to_s(m->n * m->su.tau_ns);
    p->end = tc_to_s(m->su.end_ns);
    p->frac = (double)m->n / (double)m->su.end;
    p->losses = m->losses;
}

int rw_model(const struct scenario *sc, struct model *m, const struct outdir *od,
             const struct rw_opts *o, struct rw_result *res, char *err, size_t len)
{
    struct tracer tr = {.sc = sc};
    struct model_out mo = {.tr = &tr, .node = m->su.node, .link = m->su.to};
    int rc;
    open_streams(&tr, sc, od);
    if ((rc = streams_ok(&tr, sc, od, err, len)) != RW_OK) goto done;
    trace_headers(&tr);
    m->hooks = (struct model_hooks){.ctx = &mo, .loss = on_loss};
    if (sc->cwnd == CWND_EVERY) m->hooks.change = on_change;
    if (sc->cwnd == CWND_GRID) {
        m->hooks.sample = on_sample;
        m->sample_dt = sc->cwnd_dt;
    }
    int slices = o->slices > 0 ? o->slices : 200;
    struct rw_progress p = {.name = sc->name};
    double t0 = wall_now(), last = 0;
    int64_t chunk = m->su.end / slices + 1;
    while (m->n < m->su.end && !stopped(o)) {
        model_run(m, m->n + chunk);
        model_progress(&p, m);
        report(o, &p, t0, &last, 0);
    }
    if (stopped(o)) {
        rc = RW_STOPPED;
        snprintf(err, len, "interrupted");
        goto done;
    }
    model_finish(m);
    res->wall = wall_now() - t0;
    model_progress(&p, m);
    report(o, &p, t0, &last, 1);
    model_stats(m, &res->st);
    res->owned = 0; /* st.queues is m->q */
    res->st.wall_seconds = o->wall ? res->wall : 0;
    rc = finish(&tr, sc, od, &res->st, m, err, len);
done:
    m->hooks = (struct model_hooks){0};
    close_streams(&tr);
    return rc;
}

static int od_fail(const struct outdir *od, char *err, size_t len)
{
    snprintf(err, len, "%s", od->why[0] ? od->why : "output directory failed");
    return od->refused ? RW_REFUSED : RW_FAIL;
}

int rw_dir(const struct scenario *sc, struct model *m, const char *dir, const struct rw_opts *o,
           struct rw_result *res, char *err, size_t len)
{
    struct outdir od;
    if (outdir_begin(&od, dir) != 0) return od_fail(&od, err, len);
    int rc = m ? rw_model(sc, m, &od, o, res, err, len) : rw_packet(sc, &od, o, res, err, len);
    if (rc == RW_OK && outdir_commit(&od) != 0) {
        rc = od_fail(&od, err, len);
        rw_result_free(res);
    }
    if (rc != RW_OK) outdir_abort(&od);
    return rc;
}

void rw_result_free(struct rw_result *res)
{
    if (res->owned) summary_release(&res->st);
    res->owned = 0;
}

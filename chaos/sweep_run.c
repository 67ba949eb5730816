/* sweep_run.c: one run of a sweep into DIR/runs/ID (a run directory as `tcpchaos run` or
 * `tcpchaos model` writes it, analysed as `tcpchaos analyze --no-render` would, plus run.json),
 * committed atomically. A run that fails leaves DIR/runs/ID with run.json only, saying why. */
#include <errno.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "chaos/sweep.h"
#include "core/outdir.h"
#include "engine/sim.h"
#include "engine/summary.h"
#include "engine/trace.h"
#include "model/model.h"
#include "model/model_out.h"
#include "model/model_params.h"
#include "model/model_setup.h"
#include "version.h"

static FILE *open_in(const struct outdir *o, const char *name)
{
    char path[4300];
    return fopen(outdir_path(o, name, path, sizeof path), "w");
}

static int run_packet(const struct scenario *sc, const struct outdir *od,
                      volatile sig_atomic_t *stop, char *err, size_t len)
{
    struct tracer tr = {.sc = sc};
    struct sim *s = malloc(sizeof *s);
    tr.losses = open_in(od, "losses.csv");
    int rc = -1;
    if (!s || !tr.losses) {
        snprintf(err, len, "cannot write losses.csv: %s", strerror(errno));
        goto out;
    }
    trace_headers(&tr);
    if (sim_init(s, sc) != 0) {
        snprintf(err, len, "out of memory building the simulation");
        free(s);
        s = NULL;
        goto out;
    }
    trace_attach(&tr, s);
    tc_time chunk = sc->duration / 64 > TC_S ? sc->duration / 64 : TC_S;
    while (!sim_run(s, s->now + chunk) && s->stopped >= 0 && !*stop) {
    }
    if (*stop) {
        snprintf(err, len, "interrupted");
    } else if (s->stopped < 0) {
        snprintf(err, len, "out of memory at t=%.9f s", tc_to_s(s->now));
    } else {
        struct run_stats st;
        if (summary_from_sim(&st, s, 0) == 0) {
            st.losses = tr.nlosses;
            char path[4300];
            int ok = !tr.failed && fclose(tr.losses) == 0;
            tr.losses = NULL;
            ok &= summary_write(outdir_path(od, "summary.json", path, sizeof path), sc, &st) == 0;
            summary_release(&st);
            rc = ok ? 0 : -1;
            if (!ok) snprintf(err, len, "writing the run failed: %s", strerror(errno));
        } else {
            snprintf(err, len, "out of memory summarising the run");
        }
    }
    sim_free(s);
out:
    free(s);
    if (tr.losses) fclose(tr.losses);
    return rc;
}

static void on_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    struct model_out *o = ctx;
    trace_loss(o->tr, t, flow, seqno, o->node, o->link, w);
}

static int run_model(const struct scenario *sc, const struct outdir *od,
                     volatile sig_atomic_t *stop, char *err, size_t len)
{
    struct model_params p;
    struct model_setup su;
    char why[1024];
    if (model_params_parse(&p, sc, why, sizeof why) != 0 ||
        model_setup(&su, sc, &p, why, sizeof why) != 0) {
        snprintf(err, len, "%s", why);
        return -1;
    }
    struct model *m = malloc(sizeof *m);
    struct tracer tr = {.sc = sc};
    tr.losses = open_in(od, "losses.csv");
    int rc = -1;
    if (!m || !tr.losses) {
        snprintf(err, len, "cannot write losses.csv: %s", strerror(errno));
        goto out;
    }
    model_init(m, &su, &p);
    struct model_out mo = {.tr = &tr, .node = m->su.node, .link = m->su.link};
    trace_headers(&tr);
    m->hooks = (struct model_hooks){.ctx = &mo, .loss = on_loss};
    int64_t chunk = m->su.end / 64 + 1;
    while (m->n < m->su.end && !*stop)
        model_run(m, m->n + chunk);
    if (*stop) {
        snprintf(err, len, "interrupted");
        goto out;
    }
    model_finish(m);
    struct run_stats st;
    model_stats(m, &st);
    char path[4300];
    int ok = !tr.failed && fclose(tr.losses) == 0;
    tr.losses = NULL;
    ok &= summary_write(outdir_path(od, "summary.json", path, sizeof path), sc, &st) == 0;
    ok &= model_out_json(outdir_path(od, "model.json", path, sizeof path), sc, m) == 0;
    rc = ok ? 0 : -1;
    if (!ok) snprintf(err, len, "writing the run failed: %s", strerror(errno));
out:
    free(m);
    if (tr.losses) fclose(tr.losses);
    return rc;
}

static int analyse(const struct ana_opts *o, const struct outdir *od, char *err, size_t len)
{
    char path[4300], dir[4300];
    struct ana_input in = {0};
    char e[4400];
    int rc = -1;
    struct ana_result *r = NULL;
    if (ana_read_losses(outdir_path(od, "losses.csv", path, sizeof path), &in, e, sizeof e) != 0 ||
        ana_read_summary(outdir_path(od, "summary.json", path, sizeof path), &in, e, sizeof e) !=
            0) {
        snprintf(err, len, "analysis: %.1900s", e);
        goto out;
    }
    size_t used = 0;
    for (size_t i = 0; i < in.n; i++)
        used += in.time[i] >= o->skip;
    if (used < 2) {
        snprintf(err, len, "analysis: %zu loss events after the %g s transient: need at least 2",
                 used, o->skip);
        goto out;
    }
    outdir_path(od, "analysis", dir, sizeof dir);
    if (mkdir(dir, 0777) != 0 || !(r = malloc(sizeof *r))) {
        snprintf(err, len, "analysis: cannot create %.1500s: %s", dir, strerror(errno));
        goto out;
    }
    if (ana_run(o, &in, dir, r, e, sizeof e) != 0) {
        snprintf(err, len, "analysis: %.1900s", e);
        goto out;
    }
    rc = 0;
out:
    free(r);
    ana_input_free(&in);
    return rc;
}

static int write_run_json(const struct outdir *od, const char *scenario, const struct sw_run *r,
                          const char *const *sets, int nsets, const char *error)
{
    json_t *o = json_object(), *a = json_array();
    json_object_set_new(o, "program", json_string("tcpchaos"));
    json_object_set_new(o, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(o, "run", json_string(r->id));
    json_object_set_new(o, "engine", json_string(sw_engine_names[r->engine]));
    json_object_set_new(o, "scenario", json_string(scenario));
    for (int i = 0; i < nsets; i++)
        json_array_append_new(a, json_string(sets[i]));
    json_object_set_new(o, "set", a);
    json_object_set_new(o, "status", json_string(error ? "failed" : "ok"));
    if (error) json_object_set_new(o, "error", json_string(error));
    char path[4300];
    int rc = json_dump_file(o, outdir_path(od, "run.json", path, sizeof path),
                            JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(o);
    return rc;
}

int sw_run_one(const struct sw_plan *p, const struct sw_run *r, const char *dir,
               volatile sig_atomic_t *stop, char *err, size_t len)
{
    static char buf[SW_SETS_BYTES];
    static struct scenario sc;
    const char *sets[SW_MAX_SETS + SW_MAX_AXES + 24];
    int n = sw_run_sets(p, r, sets, (int)(sizeof sets / sizeof *sets), buf, sizeof buf);
    char final[4300], why[2048] = "", file[1100];
    snprintf(final, sizeof final, "%s/runs/%s", dir, r->id);
    struct outdir od;
    if (outdir_begin(&od, final) != 0) {
        snprintf(err, len, "%s", od.why);
        return -2;
    }
    int rc = -1;
    if (n < 0) {
        snprintf(why, sizeof why, "too many overrides");
    } else if (scenario_load(&sc, sw_run_scenario(p, r, file, sizeof file), sets, n, why,
                             sizeof why) == 0) {
        rc = r->engine == SW_MODEL ? run_model(&sc, &od, stop, why, sizeof why)
                                   : run_packet(&sc, &od, stop, why, sizeof why);
        if (rc == 0) rc = analyse(&p->spec->ana, &od, why, sizeof why);
    }
    if (*stop) {
        outdir_abort(&od);
        snprintf(err, len, "interrupted");
        return -2;
    }
    if (rc != 0) { /* keep only the record of the failure */
        outdir_abort(&od);
        if (outdir_begin(&od, final) != 0) {
            snprintf(err, len, "%s", od.why);
            return -2;
        }
    }
    if (write_run_json(&od, sw_run_scenario(p, r, file, sizeof file), r, sets, n < 0 ? 0 : n,
                       rc ? why : NULL) != 0 ||
        outdir_commit(&od) != 0) {
        snprintf(err, len, "%s: %s", final, od.why[0] ? od.why : "cannot write run.json");
        outdir_abort(&od);
        return -2;
    }
    if (rc) snprintf(err, len, "%s", why);
    return rc ? -1 : 0;
}

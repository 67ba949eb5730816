/* sweep_run.c: one run of a sweep into DIR/runs/ID (the run directory `tcpchaos run` or
 * `tcpchaos model` writes, by the same code, chaos/run_write.c; analysed as `tcpchaos analyze
 * --no-render` would, plus run.json), committed atomically. A run that fails leaves DIR/runs/ID
 * with run.json only, saying why. */
#include <errno.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "chaos/run_write.h"
#include "chaos/sweep.h"
#include "core/outdir.h"
#include "version.h"

/* The run's own files (chaos/run_write.h, as `tcpchaos run` and `tcpchaos model` write
 * them, with no wall time so that the bytes repeat), in 64 slices between which stop is
 * polled. */
static int run_engine(struct scenario *sc, int engine, const struct outdir *od,
                      volatile sig_atomic_t *stop, char *err, size_t len)
{
    /* a sweep keeps only what the table needs: no cwnd.csv, no ns-2 trace */
    sc->cwnd = CWND_OFF;
    sc->ns2_trace[0] = '\0';
    struct rw_opts o = {.slices = 64, .stop = stop};
    struct rw_result res;
    struct model *m = NULL;
    int rc = -1;
    if (engine == SW_MODEL && !(m = malloc(sizeof *m)))
        snprintf(err, len, "out of memory");
    else if (m && rw_model_build(m, sc, NULL, err, len) != 0)
        rc = -1;
    else if ((m ? rw_model(sc, m, od, &o, &res, err, len)
                : rw_packet(sc, od, &o, &res, err, len)) == RW_OK) {
        rw_result_free(&res);
        rc = 0;
    }
    if (m) model_free(m);
    free(m);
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

/* run.json into od (error: the run failed, why), then od committed. 0, or -1 (err). */
static int commit(struct outdir *od, const char *scenario, const struct sw_run *r,
                  const char *const *sets, int nsets, const char *error, char *err, size_t len)
{
    if (write_run_json(od, scenario, r, sets, nsets, error) == 0 && outdir_commit(od) == 0)
        return 0;
    snprintf(err, len, "%s: %s", od->final, od->why[0] ? od->why : "cannot write run.json");
    outdir_abort(od);
    return -1;
}

/* TCPCHAOS_TEST_SWEEP_ABORT=POINT (tests/cli/sweep.sh): every run of that point aborts its
 * worker midway, its temporary directory left behind, as a crash would. */
static void test_abort(const struct sw_run *r)
{
    const char *e = getenv("TCPCHAOS_TEST_SWEEP_ABORT");
    if (e && *e && strtoul(e, NULL, 10) == r->point) abort();
}

static int one(const struct sw_plan *p, const struct sw_run *r, const char *dir,
               volatile sig_atomic_t *stop, struct scenario *sc, char *buf, size_t buflen,
               char *err, size_t len)
{
    const char *sets[SW_MAX_SETS + SW_MAX_AXES + 24];
    int n = sw_run_sets(p, r, sets, (int)(sizeof sets / sizeof *sets), buf, buflen);
    char final[4300], why[2048] = "", file[1100];
    snprintf(final, sizeof final, "%s/runs/%s", dir, r->id);
    struct outdir od;
    if (outdir_begin(&od, final) != 0) {
        snprintf(err, len, "%s", od.why);
        return -2;
    }
    test_abort(r);
    int rc = -1;
    if (n < 0) {
        snprintf(why, sizeof why, "too many overrides");
    } else if (scenario_load(sc, sw_run_scenario(p, r, file, sizeof file), sets, n, why,
                             sizeof why) == 0) {
        rc = run_engine(sc, r->engine, &od, stop, why, sizeof why);
        if (rc == 0) rc = analyse(&p->spec->ana, &od, why, sizeof why);
        scenario_free(sc); /* names and arrays are allocated */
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
    if (commit(&od, sw_run_scenario(p, r, file, sizeof file), r, sets, n < 0 ? 0 : n,
               rc ? why : NULL, err, len) != 0)
        return -2;
    if (rc) snprintf(err, len, "%s", why);
    return rc ? -1 : 0;
}

int sw_run_one(const struct sw_plan *p, const struct sw_run *r, const char *dir,
               volatile sig_atomic_t *stop, char *err, size_t len)
{
    enum { BUFLEN = SW_SETS_BYTES };
    char *buf = malloc(BUFLEN);
    struct scenario *sc = malloc(sizeof *sc);
    if (!buf || !sc) {
        free(buf);
        free(sc);
        snprintf(err, len, "out of memory");
        return -2;
    }
    int rc = one(p, r, dir, stop, sc, buf, BUFLEN, err, len);
    free(buf);
    free(sc);
    return rc;
}

int sw_run_failed(const struct sw_plan *p, const struct sw_run *r, const char *dir, long pid,
                  const char *why, char *err, size_t len)
{
    enum { BUFLEN = SW_SETS_BYTES };
    char *buf = malloc(BUFLEN), final[4300], file[1100];
    const char *sets[SW_MAX_SETS + SW_MAX_AXES + 24];
    if (!buf) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    int n = sw_run_sets(p, r, sets, (int)(sizeof sets / sizeof *sets), buf, BUFLEN);
    snprintf(final, sizeof final, "%s/runs/%s", dir, r->id);
    outdir_abort_pid(final, pid); /* what the dead worker was writing */
    struct outdir od;
    int rc = -1;
    if (outdir_begin(&od, final) != 0)
        snprintf(err, len, "%s", od.why);
    else
        rc = commit(&od, sw_run_scenario(p, r, file, sizeof file), r, sets, n < 0 ? 0 : n, why, err,
                    len);
    free(buf);
    return rc;
}

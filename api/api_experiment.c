/* api_experiment.c: the experiments behind one call (include/tcpchaos.h): "key=value"
 * options parsed into chaos/exp_*.h's options structs, the run, every output written into a
 * directory (the caller's, or a temporary one) and the experiment's JSON read back. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos.h"
#include "api/api_impl.h"
#include "chaos/exp_basin.h"
#include "chaos/exp_butterfly.h"
#include "chaos/exp_fsle.h"
#include "chaos/exp_lyapunov.h"
#include "chaos/exp_orbit.h"

enum kind { K_TIME, K_DOUBLE, K_LONG, K_SIZE, K_INT, K_FLAG, K_U64 };

struct key {
    const char *name;
    enum kind kind;
    size_t off;
    double lo, hi;
};

#define BF(f) offsetof(struct butterfly_opts, f)
#define LY(f) offsetof(struct lyapunov_opts, f)
#define BA(f) offsetof(struct basin_opts, f)
#define OR(f) offsetof(struct orbit_exp_opts, f)
#define FS(f) offsetof(struct fsle_opts, f)
/* the CLI's ranges (cli/cmd_*.c) */
static const struct key bf_keys[] = {{"at", K_TIME, BF(at), 0, 0},
                                     {"until", K_TIME, BF(until), 0, 0},
                                     {"dt", K_TIME, BF(dt), 0, 0},
                                     {"delta", K_DOUBLE, BF(delta), -1e6, 1e6},
                                     {"depart", K_DOUBLE, BF(depart), 0, 1e9},
                                     {NULL, 0, 0, 0, 0}};
static const struct key ly_keys[] = {{"bases", K_LONG, LY(bases), 1, 1000000},
                                     {"horizon", K_LONG, LY(horizon), 1, 100000},
                                     {"skip", K_TIME, LY(skip), 0, 0},
                                     {"spacing", K_TIME, LY(spacing), 0, 0},
                                     {"delta", K_DOUBLE, LY(delta), 1e-300, 1e6},
                                     {"saturate", K_DOUBLE, LY(saturate), 1e-300, 1e9},
                                     {NULL, 0, 0, 0, 0}};
static const struct key fs_keys[] = {{"bases", K_LONG, FS(bases), 1, 1000000},
                                     {"skip", K_TIME, FS(skip), 0, 0},
                                     {"spacing", K_TIME, FS(spacing), 0, 0},
                                     {"horizon", K_LONG, FS(horizon), 1, 100000},
                                     {"delta0", K_DOUBLE, FS(grid.delta0), 1e-300, 1e6},
                                     {"ratio", K_DOUBLE, FS(grid.ratio), 1.01, 1e6},
                                     {"thresholds", K_INT, FS(grid.n), 1, FSLE_MAX - 1},
                                     {"max_events", K_LONG, FS(max_events), 1, 1000000000},
                                     {"renorm", K_DOUBLE, FS(renorm), 1e-300, 1e9},
                                     {"probes", K_LONG, FS(probes), 1, 10000},
                                     {"seed", K_U64, FS(seed), 0, 2147483647},
                                     {NULL, 0, 0, 0, 0}};
static const struct key ba_keys[] = {{"at", K_TIME, BA(at), 0, 0},
                                     {"radius", K_DOUBLE, BA(radius), 0, 1e6},
                                     {"grid", K_LONG, BA(grid), 1, 1000000},
                                     {"samples", K_LONG, BA(samples), 1, 100000000},
                                     {"seed", K_U64, BA(seed), 0, 4611686018427387904.0},
                                     {"halvings", K_LONG, BA(halvings), 1, 1000},
                                     {NULL, 0, 0, 0, 0}};
static const struct key or_keys[] = {{"ics", K_LONG, OR(ics), 1, ORBIT_MAX_ICS},
                                     {"max_events", K_SIZE, OR(find.max_events), 1, 100000000},
                                     {"hash_bits", K_INT, OR(find.hash_bits), 1, 64},
                                     {"keep_states", K_FLAG, OR(find.keep_states), 0, 1},
                                     {NULL, 0, 0, 0, 0}};

static int set_key(const struct key *k, void *opts, const char *name, const char *v, tc_error *err)
{
    char *p = (char *)opts + k->off, *end;
    errno = 0;
    if (k->kind == K_TIME) {
        tc_time t;
        if (tc_parse_time(v, &t) != 0 || t < 0 || t > TC_TIME_INPUT_MAX)
            return api_fail(err, TC_EINPUT, "%s: expected a time (e.g. 120, 1.5s, 200ms), got '%s'",
                            name, v);
        memcpy(p, &t, sizeof t);
        return TC_OK;
    }
    double x = strtod(v, &end);
    if (end == v || *end || errno || !isfinite(x) || x < k->lo || x > k->hi ||
        (k->kind != K_DOUBLE && x != floor(x)))
        return api_fail(err, TC_EINPUT, "%s: expected a %s in [%g, %g], got '%s'", name,
                        k->kind == K_DOUBLE ? "number" : "whole number", k->lo, k->hi, v);
    switch (k->kind) {
    case K_DOUBLE:
        memcpy(p, &x, sizeof x);
        break;
    case K_LONG:
        *(long *)(void *)p = (long)x;
        break;
    case K_SIZE:
        *(size_t *)(void *)p = (size_t)x;
        break;
    case K_INT:
    case K_FLAG:
        *(int *)(void *)p = (int)x;
        break;
    case K_U64:
        *(uint64_t *)(void *)p = (uint64_t)x;
        break;
    default:
        break;
    }
    return TC_OK;
}

/* Options the tables cannot express: butterfly flows=1,3; orbit clock=integer|ns2; fsle
 * plateau=LO:HI. */
static int special(const char *exp, void *opts, const char *name, const char *v, int nflows,
                   tc_error *err)
{
    if (!strcmp(exp, "butterfly") && !strcmp(name, "flows")) {
        struct butterfly_opts *o = opts;
        o->nflows_set = 1;
        memset(o->dw, 0, (size_t)nflows * sizeof *o->dw);
        for (const char *s = v; *s;) {
            char *end;
            long f = strtol(s, &end, 10);
            if (end == s || f < 1 || f > nflows || (*end && *end != ','))
                return api_fail(err, TC_EINPUT,
                                "flows: expected flows 1..%d, comma-separated, got '%s'", nflows,
                                v);
            o->dw[f - 1] = 1; /* scaled by delta once every option is read */
            s = *end ? end + 1 : end;
        }
        return TC_OK;
    }
    if (!strcmp(exp, "fsle") && !strcmp(name, "plateau")) {
        struct fsle_opts *o = opts;
        char *end, *end2;
        o->plateau_lo = strtod(v, &end);
        o->plateau_hi = *end == ':' ? strtod(end + 1, &end2) : 0;
        if (end == v || *end != ':' || *end2 || !(o->plateau_lo > 0) ||
            !(o->plateau_hi > o->plateau_lo) || !isfinite(o->plateau_hi))
            return api_fail(err, TC_EINPUT, "plateau: expected LO:HI with 0 < LO < HI, got '%s'",
                            v);
        return TC_OK;
    }
    if (!strcmp(exp, "orbit") && !strcmp(name, "clock")) {
        struct orbit_exp_opts *o = opts;
        if (strcmp(v, "integer") && strcmp(v, "ns2"))
            return api_fail(err, TC_EINPUT, "clock: expected 'integer' or 'ns2', got '%s'", v);
        o->find.int_clock = !strcmp(v, "integer");
        return TC_OK;
    }
    return -1;
}

static int parse(const char *exp, const struct key *keys, void *opts, const char *const *options,
                 int nflows, tc_error *err)
{
    for (int i = 0; options && options[i]; i++) {
        const char *eq = strchr(options[i], '=');
        char name[64];
        if (!eq || (size_t)(eq - options[i]) >= sizeof name)
            return api_fail(err, TC_EINPUT, "option '%s': expected key=value", options[i]);
        snprintf(name, sizeof name, "%.*s", (int)(eq - options[i]), options[i]);
        int rc = special(exp, opts, name, eq + 1, nflows, err);
        if (rc >= 0) {
            if (rc) return rc;
            continue;
        }
        const struct key *k = keys;
        while (k->name && strcmp(k->name, name))
            k++;
        if (!k->name) return api_fail(err, TC_EINPUT, "%s: unknown option '%s'", exp, name);
        if ((rc = set_key(k, opts, name, eq + 1, err)) != 0) return rc;
    }
    return TC_OK;
}

static int status(int rc)
{
    return rc == EXP_BADINPUT ? TC_EINPUT : rc == EXP_OK ? TC_OK : TC_EFAIL;
}

static int run(const struct scenario *sc, const char *name, const char *const *options,
               const struct exp_ctl *ctl, const char *dir, int render, tc_error *err)
{
    char why[1200] = "", notice[256];
    int rc, complete = 1, wbad = 0;
    if (!strcmp(name, "butterfly")) {
        struct butterfly_opts o;
        butterfly_defaults(&o);
        if (!(o.dw = malloc((size_t)sc->nflows * sizeof *o.dw + 1)))
            return api_fail(err, TC_ENOMEM, "out of memory");
        if ((rc = parse(name, bf_keys, &o, options, sc->nflows, err)) != 0) {
            free(o.dw);
            return rc;
        }
        for (int f = 0; f < sc->nflows && o.nflows_set; f++)
            o.dw[f] *= o.delta;
        struct butterfly_result r;
        rc = butterfly_run(sc, &o, ctl, &r, why, sizeof why);
        if (!rc) wbad = butterfly_write(dir, sc, &o, &r, render, notice, sizeof notice);
        complete = r.complete;
        butterfly_free(&r);
        free(o.dw);
    } else if (!strcmp(name, "lyapunov")) {
        struct lyapunov_opts o;
        lyapunov_defaults(&o);
        if ((rc = parse(name, ly_keys, &o, options, sc->nflows, err)) != 0) return rc;
        o.anadir = dir;
        o.anarender = render;
        struct lyapunov_result r;
        rc = lyapunov_run(sc, &o, ctl, &r, why, sizeof why);
        if (!rc) wbad = lyapunov_write(dir, sc, &o, &r, render, notice, sizeof notice);
        complete = r.complete;
        lyapunov_free(&r);
    } else if (!strcmp(name, "fsle")) {
        struct fsle_opts o;
        fsle_defaults(&o);
        if ((rc = parse(name, fs_keys, &o, options, sc->nflows, err)) != 0) return rc;
        o.anadir = dir;
        o.anarender = render;
        struct fsle_result r;
        rc = fsle_run(sc, &o, ctl, &r, why, sizeof why);
        if (!rc) wbad = fsle_write(dir, sc, &o, &r, render, notice, sizeof notice);
        complete = r.complete;
        fsle_free(&r);
    } else if (!strcmp(name, "basin")) {
        struct basin_opts o;
        basin_defaults(&o);
        if ((rc = parse(name, ba_keys, &o, options, sc->nflows, err)) != 0) return rc;
        struct basin_result r;
        rc = basin_run(sc, &o, ctl, &r, why, sizeof why);
        if (!rc) wbad = basin_write(dir, sc, &o, &r, render, notice, sizeof notice);
        complete = r.complete;
        basin_free(&r);
    } else if (!strcmp(name, "orbit")) {
        /* as the CLI without --duration: max_events bounds the run, not the scenario's end */
        struct scenario *copy = malloc(sizeof *copy);
        if (!copy) return api_fail(err, TC_ENOMEM, "out of memory");
        *copy = *sc;
        copy->duration = (tc_time)1000000000 * TC_S;
        sc = copy;
        struct orbit_exp_opts o;
        orbit_exp_defaults(&o);
        if ((rc = parse(name, or_keys, &o, options, sc->nflows, err)) != 0) {
            free(copy);
            return rc;
        }
        o.anadir = dir;
        o.anarender = render;
        struct orbit_exp_result r;
        rc = orbit_exp_run(sc, &o, ctl, &r, why, sizeof why);
        if (!rc) wbad = orbit_exp_write(dir, sc, &o, &r, render, notice, sizeof notice);
        complete = r.complete;
        orbit_exp_free(&r);
        free(copy);
    } else {
        return api_fail(err, TC_EINPUT,
                        "unknown experiment '%s' (butterfly, lyapunov, fsle, basin, orbit)", name);
    }
    if (rc) return api_fail(err, status(rc), "%s: %s", name, why);
    if (wbad) return api_fail(err, TC_EFAIL, "%s: writing %s failed", name, dir);
    if (!complete) return api_fail(err, TC_ECANCELLED, "%s: cancelled", name);
    return TC_OK;
}

char *tc_experiment(const tc_scenario *sc, const char *name, const char *const *options,
                    const tc_run_ctl *ctl, const char *outdir, tc_error *err)
{
    if (!sc || !name) return api_fail(err, TC_EINPUT, "no scenario or experiment given"), NULL;
    struct exp_ctl c = {0};
    if (ctl) {
        c.model = ctl->engine == TC_MODEL;
        c.workers = ctl->workers;
        c.progress = ctl->progress;
        c.cancel = ctl->cancel;
        c.ctx = ctl->ctx;
    }
    char tmp[4200], path[4300];
    if (!outdir && exp_anadir(NULL, "experiment", tmp, sizeof tmp) != 0)
        return api_fail(err, TC_EFAIL, "cannot create a temporary directory"), NULL;
    const char *dir = outdir ? outdir : tmp;
    int rc = run(&sc->sc, name, options, &c, dir, outdir && ctl && ctl->render, err);
    char *json = NULL;
    if (rc == TC_OK) {
        snprintf(path, sizeof path, "%s/%s.json", dir, name);
        if (!(json = api_slurp(path)))
            api_fail(err, TC_EFAIL, "cannot read %s back", path);
        else
            api_ok(err);
    }
    if (!outdir) exp_tmpdir_remove(tmp);
    return json;
}

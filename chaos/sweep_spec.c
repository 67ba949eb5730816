/* sweep_spec.c: the sweep specification file (docs/sweeps.md), read strictly: an unknown key,
 * a value of the wrong type or out of range is an error naming SPEC:LINE: field. */
#include <jansson.h>
#include <libconfig.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/sweep.h"
#include "core/errmsg.h"
#include "net/scen_input.h"

const char *const sw_engine_names[3] = {"", "packet", "model"};

struct sctx {
    const char *file;
    char *err;
    size_t len;
};

__attribute__((format(printf, 4, 5))) static int fail(struct sctx *c, const config_setting_t *s,
                                                      const char *field, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    tc_verr_at(c->err, c->len, c->file, s ? config_setting_source_line(s) : 0, field, fmt, ap);
    va_end(ap);
    return -1;
}

static int only_keys(struct sctx *c, const config_setting_t *g, const char *where,
                     const char *const *keys)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *m = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(m);
        int ok = 0;
        for (const char *const *k = keys; *k && !ok; k++)
            ok = name && !strcmp(name, *k);
        if (!ok) {
            char f[300];
            snprintf(f, sizeof f, "%s%s", where, name ? name : "?");
            return fail(c, m, f, "unknown key");
        }
    }
    return 0;
}

static int is_num(const config_setting_t *s)
{
    int t = config_setting_type(s);
    return t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64 || t == CONFIG_TYPE_FLOAT;
}

static int is_int(const config_setting_t *s)
{
    int t = config_setting_type(s);
    return t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64;
}

static double num(const config_setting_t *s)
{
    return config_setting_type(s) == CONFIG_TYPE_FLOAT ? config_setting_get_float(s)
                                                       : (double)config_setting_get_int64(s);
}

/* Shortest text that reads back as v. */
static void fmt_num(char *buf, size_t n, double v)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
}

/* A number in [lo, hi] (NaN and infinities are outside); integer: an integer one. */
static int get_num(struct sctx *c, const config_setting_t *g, const char *key, const char *field,
                   double lo, double hi, int integer, double *v)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    if (!s) return 0;
    if (integer ? !is_int(s) : !is_num(s))
        return fail(c, s, field, integer ? "expected an integer" : "expected a number");
    double x = num(s);
    if (!(x >= lo && x <= hi)) return fail(c, s, field, "%g is outside [%g, %g]", x, lo, hi);
    *v = x;
    return 1;
}

/* UTF-8 (jansson writes it to sweep.json) without control characters */
static int printable(const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if (*p < 0x20 || *p == 0x7f) return 0;
    json_t *j = json_string(s);
    json_decref(j);
    return j != NULL;
}

static int axis_alloc(struct sw_axis *a, int n)
{
    a->n = n;
    a->text = calloc((size_t)n, sizeof *a->text);
    a->num = calloc((size_t)n, sizeof *a->num);
    return a->text && a->num ? 0 : -1;
}

static int parse_values(struct sctx *c, const config_setting_t *v, struct sw_axis *a, const char *f)
{
    int n = config_setting_length(v);
    char field[300];
    snprintf(field, sizeof field, "%s.values", f);
    if (!config_setting_is_array(v) && !config_setting_is_list(v))
        return fail(c, v, field, "expected a list [ ... ]");
    if (n < 1 || n > SW_MAX_POINTS)
        return fail(c, v, field, "expected 1..%d values", SW_MAX_POINTS);
    if (axis_alloc(a, n)) return fail(c, v, field, "out of memory");
    for (int i = 0; i < n; i++) {
        const config_setting_t *e = config_setting_get_elem(v, (unsigned)i);
        a->num[i] = NAN;
        switch (config_setting_type(e)) {
        case CONFIG_TYPE_INT:
        case CONFIG_TYPE_INT64:
            snprintf(a->text[i], sizeof a->text[i], "%lld", (long long)config_setting_get_int64(e));
            a->num[i] = num(e);
            break;
        case CONFIG_TYPE_FLOAT:
            a->num[i] = num(e);
            /* libconfig reads 1e999 as infinity: no scenario field takes it */
            if (!isfinite(a->num[i]))
                return fail(c, e, field, "value %d: not a finite number", i + 1);
            fmt_num(a->text[i], sizeof a->text[i], a->num[i]);
            break;
        case CONFIG_TYPE_BOOL:
            snprintf(a->text[i], sizeof a->text[i], "%s",
                     config_setting_get_bool(e) ? "true" : "false");
            a->num[i] = config_setting_get_bool(e);
            break;
        case CONFIG_TYPE_STRING: {
            const char *s = config_setting_get_string(e);
            if (!*s || strlen(s) >= sizeof a->text[i] || !printable(s))
                return fail(c, e, field,
                            "value %d: expected a non-empty string under 64 bytes, UTF-8 "
                            "without control characters",
                            i + 1);
            snprintf(a->text[i], sizeof a->text[i], "%s", s);
            char *end;
            double x = strtod(s, &end);
            if (end != s && !*end) a->num[i] = x;
            break;
        }
        default:
            return fail(c, e, field, "value %d: expected a number, string or boolean", i + 1);
        }
        for (int j = 0; j < i; j++)
            if (!strcmp(a->text[j], a->text[i]))
                return fail(c, e, field, "value '%s' given twice", a->text[i]);
    }
    return 0;
}

/* range = [from, to]; steps = N; scale = "linear" | "log". Integer ends give integer values
 * (rounded, duplicates dropped: a log range over a small integer span). */
static int parse_range(struct sctx *c, const config_setting_t *g, const config_setting_t *r,
                       struct sw_axis *a, const char *f)
{
    char field[300];
    snprintf(field, sizeof field, "%s.range", f);
    if ((!config_setting_is_array(r) && !config_setting_is_list(r)) ||
        config_setting_length(r) != 2)
        return fail(c, r, field, "expected [from, to]");
    const config_setting_t *e0 = config_setting_get_elem(r, 0), *e1 = config_setting_get_elem(r, 1);
    if (!is_num(e0) || !is_num(e1)) return fail(c, r, field, "expected two numbers");
    double lo = num(e0), hi = num(e1);
    int integer = is_int(e0) && is_int(e1);
    if (!isfinite(lo) || !isfinite(hi) || lo == hi)
        return fail(c, r, field, "expected finite from != to");
    /* every value between is computed as lo + t * (hi - lo); integer ends print as long long */
    if (!isfinite(hi - lo)) return fail(c, r, field, "to - from is beyond the range of a double");
    if (integer && (fabs(lo) > SW_MAX_INT_END || fabs(hi) > SW_MAX_INT_END))
        return fail(c, r, field, "integer ends beyond +-%.0f (2^53, exact in a double)",
                    SW_MAX_INT_END);
    const config_setting_t *st = config_setting_get_member(g, "steps");
    snprintf(field, sizeof field, "%s.steps", f);
    if (!st) return fail(c, r, field, "missing (the number of values of the range)");
    if (!is_int(st) || config_setting_get_int64(st) < 2 ||
        config_setting_get_int64(st) > SW_MAX_POINTS)
        return fail(c, st, field, "expected an integer 2..%d", SW_MAX_POINTS);
    int n = (int)config_setting_get_int64(st), logscale = 0;
    const config_setting_t *sc = config_setting_get_member(g, "scale");
    if (sc) {
        const char *s = config_setting_get_string(sc);
        snprintf(field, sizeof field, "%s.scale", f);
        if (!s || (strcmp(s, "linear") && strcmp(s, "log")))
            return fail(c, sc, field, "expected \"linear\" or \"log\"");
        logscale = !strcmp(s, "log");
        if (logscale && !(lo > 0 && hi > 0))
            return fail(c, sc, field, "a log range needs from > 0 and to > 0");
    }
    if (axis_alloc(a, n)) return fail(c, r, field, "out of memory");
    int k = 0;
    for (int i = 0; i < n; i++) {
        double t = (double)i / (n - 1), x;
        x = logscale ? exp(log(lo) + t * (log(hi) - log(lo))) : lo + t * (hi - lo);
        if (i == n - 1) x = hi; /* the end exactly, whatever the rounding */
        if (integer) x = floor(x + 0.5);
        if (!isfinite(x)) return fail(c, r, field, "value %d is not a finite number", i + 1);
        if (k && a->num[k - 1] == x) continue;
        a->num[k] = x;
        if (integer)
            snprintf(a->text[k], sizeof a->text[k], "%lld", (long long)x);
        else
            fmt_num(a->text[k], sizeof a->text[k], x);
        k++;
    }
    a->n = k;
    return 0;
}

static int parse_axes(struct sctx *c, const config_setting_t *axes, struct sw_spec *s)
{
    static const char *const keys[] = {"key", "values", "range", "steps", "scale", NULL};
    if (!config_setting_is_list(axes))
        return fail(c, axes, "axes", "expected a list of groups ( { key = ...; ... }, ... )");
    int n = config_setting_length(axes);
    if (n > SW_MAX_AXES) return fail(c, axes, "axes", "at most %d axes", SW_MAX_AXES);
    double total = 1;
    for (int i = 0; i < n; i++) {
        const config_setting_t *g = config_setting_get_elem(axes, (unsigned)i);
        char f[64], pre[80], field[300];
        snprintf(f, sizeof f, "axes[%d]", i);
        snprintf(pre, sizeof pre, "%s.", f);
        if (!config_setting_is_group(g)) return fail(c, g, f, "expected a group { key = ...; }");
        if (only_keys(c, g, pre, keys)) return -1;
        struct sw_axis *a = &s->axes[s->naxes++];
        a->line = config_setting_source_line(g);
        const config_setting_t *k = config_setting_get_member(g, "key");
        snprintf(field, sizeof field, "%s.key", f);
        const char *key = k ? config_setting_get_string(k) : NULL;
        if (!key || !*key || strlen(key) >= sizeof a->key || strchr(key, '='))
            return fail(c, k ? k : g, field,
                        k ? "expected a scenario key as --set takes it, e.g. "
                            "\"links.r0-r1.limit\""
                          : "missing (the scenario key this axis sets)");
        snprintf(a->key, sizeof a->key, "%s", key);
        for (int j = 0; j < i; j++)
            if (!strcmp(s->axes[j].key, key))
                return fail(c, k, field, "'%s' is already axes[%d]", key, j);
        const config_setting_t *v = config_setting_get_member(g, "values");
        const config_setting_t *r = config_setting_get_member(g, "range");
        if (!!v == !!r) return fail(c, g, f, "give either values = [ ... ] or range = [from, to]");
        if (v && (config_setting_get_member(g, "steps") || config_setting_get_member(g, "scale")))
            return fail(c, g, f, "steps and scale belong to a range, not to values");
        if (v ? parse_values(c, v, a, f) : parse_range(c, g, r, a, f)) return -1;
        total *= a->n;
        if (total > SW_MAX_POINTS) return fail(c, g, "axes", "more than %d points", SW_MAX_POINTS);
    }
    return 0;
}

static int parse_ensemble(struct sctx *c, const config_setting_t *g, struct sw_spec *s)
{
    static const char *const keys[] = {"size",    "flows", "start", "start_range",
                                       "offsets", "seed",  NULL};
    if (!config_setting_is_group(g))
        return fail(c, g, "ensemble", "expected a group { size = N; ... }");
    if (only_keys(c, g, "ensemble.", keys)) return -1;
    s->ens_line = config_setting_source_line(g);
    const config_setting_t *sz = config_setting_get_member(g, "size");
    if (!sz) return fail(c, g, "ensemble.size", "missing (the number of members)");
    if (!is_int(sz) || config_setting_get_int64(sz) < 1 ||
        config_setting_get_int64(sz) > SW_MAX_ENS)
        return fail(c, sz, "ensemble.size", "expected an integer 1..%d", SW_MAX_ENS);
    s->ens_size = (int)config_setting_get_int64(sz);
    const config_setting_t *x;
    if ((x = config_setting_get_member(g, "seed"))) {
        if (config_setting_type(x) != CONFIG_TYPE_BOOL)
            return fail(c, x, "ensemble.seed", "expected true or false");
        s->ens_seed = config_setting_get_bool(x);
    }
    if ((x = config_setting_get_member(g, "offsets"))) {
        if (config_setting_type(x) != CONFIG_TYPE_BOOL)
            return fail(c, x, "ensemble.offsets", "expected true or false");
        s->ens_offsets = config_setting_get_bool(x);
    }
    const config_setting_t *fl = config_setting_get_member(g, "flows");
    const config_setting_t *st = config_setting_get_member(g, "start");
    const config_setting_t *sr = config_setting_get_member(g, "start_range");
    if (st && sr) return fail(c, sr, "ensemble.start_range", "give start or start_range, not both");
    if (!!fl != (st || sr))
        return fail(c, fl ? fl : (st ? st : sr), fl ? "ensemble.start" : "ensemble.flows",
                    "flows and start (or start_range) go together");
    if (fl) {
        if (!config_setting_is_array(fl) && !config_setting_is_list(fl))
            return fail(c, fl, "ensemble.flows", "expected a list of flow names");
        int n = config_setting_length(fl);
        if (n < 1 || n > 16) return fail(c, fl, "ensemble.flows", "expected 1..16 flow names");
        for (int i = 0; i < n; i++) {
            const char *name = config_setting_get_string_elem(fl, (unsigned)i);
            if (!name || !*name || strlen(name) >= sizeof s->ens_flows[0])
                return fail(c, fl, "ensemble.flows", "entry %d: expected a flow name", i + 1);
            snprintf(s->ens_flows[s->ens_nflows++], sizeof s->ens_flows[0], "%s", name);
        }
        s->ens_start = calloc((size_t)s->ens_size, sizeof *s->ens_start);
        if (!s->ens_start) return fail(c, g, "ensemble", "out of memory");
        const config_setting_t *l = st ? st : sr;
        const char *field = st ? "ensemble.start" : "ensemble.start_range";
        int want = st ? s->ens_size : 2;
        if ((!config_setting_is_array(l) && !config_setting_is_list(l)) ||
            config_setting_length(l) != want)
            return fail(c, l, field,
                        st ? "expected a list of %d start times (one per member)"
                           : "expected [from, to] (spread over the %d members)",
                        st ? want : s->ens_size);
        for (int i = 0; i < want; i++)
            if (!is_num(config_setting_get_elem(l, (unsigned)i)))
                return fail(c, l, field, "entry %d: expected seconds", i + 1);
        for (int i = 0; i < s->ens_size; i++) {
            if (st) {
                s->ens_start[i] = num(config_setting_get_elem(st, (unsigned)i));
            } else {
                double a = num(config_setting_get_elem(sr, 0)),
                       b = num(config_setting_get_elem(sr, 1));
                s->ens_start[i] = s->ens_size == 1 ? a : a + (b - a) * i / (s->ens_size - 1);
            }
            if (!isfinite(s->ens_start[i]))
                return fail(c, l, field, "member %d: start time is not a finite number", i + 1);
            if (!(s->ens_start[i] >= 0) && !s->ens_offsets)
                return fail(c, l, field, "start times must be >= 0");
        }
    }
    if (s->ens_size > 1 && !s->ens_seed && !fl)
        return fail(c, g, "ensemble",
                    "members differ in nothing: give flows with start, or seed = true");
    return 0;
}

static int parse_analysis(struct sctx *c, const config_setting_t *g, struct sw_spec *s)
{
    static const char *const keys[] = {"nmax",   "fit_n",     "fit_eps", "q",
                                       "scales", "min_match", "mf_n",    NULL};
    if (!config_setting_is_group(g)) return fail(c, g, "analysis", "expected a group { ... }");
    if (only_keys(c, g, "analysis.", keys)) return -1;
    struct ana_opts *o = &s->ana;
    double v;
    int r;
    if ((r = get_num(c, g, "nmax", "analysis.nmax", 1, 64, 1, &v)) < 0) return -1;
    if (r) o->nmax = (int)v;
    if ((r = get_num(c, g, "scales", "analysis.scales", 3, ANA_MAX_SCALES, 1, &v)) < 0) return -1;
    if (r) o->scales = (int)v;
    if ((r = get_num(c, g, "mf_n", "analysis.mf_n", 1, 64, 1, &v)) < 0) return -1;
    if (r) o->mf_n = (int)v;
    if ((r = get_num(c, g, "min_match", "analysis.min_match", 1, 1 << 30, 1, &v)) < 0) return -1;
    if (r) o->min_match = (size_t)v;
    const char *pair[2] = {"fit_n", "fit_eps"};
    for (int k = 0; k < 2; k++) {
        const config_setting_t *x = config_setting_get_member(g, pair[k]);
        char field[64];
        snprintf(field, sizeof field, "analysis.%s", pair[k]);
        if (!x) continue;
        if ((!config_setting_is_array(x) && !config_setting_is_list(x)) ||
            config_setting_length(x) != 2 || !is_num(config_setting_get_elem(x, 0)) ||
            !is_num(config_setting_get_elem(x, 1)))
            return fail(c, x, field, "expected [from, to]");
        double a = num(config_setting_get_elem(x, 0)), b = num(config_setting_get_elem(x, 1));
        /* fit_n: word lengths, at most the longest word (nmax <= 64) */
        if (!(a < b) || (k == 0 && (a < 1 || b > 64 || a != floor(a) || b != floor(b))) ||
            (k == 1 && (a <= 0 || !isfinite(b))))
            return fail(c, x, field,
                        k ? "expected finite 0 < from < to"
                          : "expected integers 1 <= from < to <= 64");
        if (k == 0) {
            o->fit_n[0] = (int)a;
            o->fit_n[1] = (int)b;
        } else {
            o->fit_eps[0] = a;
            o->fit_eps[1] = b;
        }
    }
    const config_setting_t *q = config_setting_get_member(g, "q");
    if (q) {
        if (!config_setting_is_array(q) && !config_setting_is_list(q))
            return fail(c, q, "analysis.q", "expected a list of Renyi orders");
        int n = config_setting_length(q);
        if (n < 1 || n > SYM_MAX_Q)
            return fail(c, q, "analysis.q", "expected 1..%d orders", SYM_MAX_Q);
        o->nq = 0;
        for (int i = 0; i < n; i++) {
            const config_setting_t *e = config_setting_get_elem(q, (unsigned)i);
            if (!is_num(e) || num(e) < -20 || num(e) > 20)
                return fail(c, e, "analysis.q", "entry %d: expected a number in [-20, 20]", i + 1);
            for (int k = 0; k < o->nq; k++)
                if (o->q[k] == num(e))
                    return fail(c, e, "analysis.q", "order %g given twice", num(e));
            o->q[o->nq++] = num(e);
        }
    }
    return 0;
}

static int parse(struct sctx *c, config_t *cfg, struct sw_spec *s)
{
    static const char *const keys[] = {"scenario", "duration", "skip",     "engines", "set",
                                       "axes",     "ensemble", "analysis", NULL};
    const config_setting_t *root = config_root_setting(cfg), *x;
    if (only_keys(c, root, "", keys)) return -1;
    const char *slash = strrchr(c->file, '/');
    if (slash) snprintf(s->dir, sizeof s->dir, "%.*s", (int)(slash - c->file), c->file);
    x = config_setting_get_member(root, "scenario");
    const char *sc = x ? config_setting_get_string(x) : NULL;
    if (x && (!sc || !*sc)) return fail(c, x, "scenario", "expected a file name");
    if (sc) sw_resolve(s, sc, s->scenario, sizeof s->scenario);
    double v;
    if (get_num(c, root, "duration", "duration", 1e-6, 1e9, 0, &v) < 0) return -1;
    if (config_setting_get_member(root, "duration")) s->duration = v;
    if (get_num(c, root, "skip", "skip", 0, 1e12, 0, &s->ana.skip) < 0) return -1;
    s->engines = SW_PACKET;
    if ((x = config_setting_get_member(root, "engines"))) {
        const char *e = config_setting_get_string(x);
        if (e && !strcmp(e, "packet"))
            s->engines = SW_PACKET;
        else if (e && !strcmp(e, "model"))
            s->engines = SW_MODEL;
        else if (e && !strcmp(e, "both"))
            s->engines = SW_PACKET | SW_MODEL;
        else
            return fail(c, x, "engines", "expected \"packet\", \"model\" or \"both\"");
    }
    if ((x = config_setting_get_member(root, "set"))) {
        if (!config_setting_is_array(x) && !config_setting_is_list(x))
            return fail(c, x, "set", "expected a list of \"key=value\" strings");
        for (int i = 0; i < config_setting_length(x); i++) {
            const char *kv = config_setting_get_string_elem(x, (unsigned)i);
            if (!kv || !strchr(kv, '=') || kv[0] == '=')
                return fail(c, x, "set", "entry %d: expected \"key=value\"", i + 1);
            if (strlen(kv) > SCI_MAX_OVERRIDE)
                return fail(c, x, "set", "entry %d: longer than %d bytes (as --set)", i + 1,
                            SCI_MAX_OVERRIDE);
            if (s->nsets == SW_MAX_SETS)
                return fail(c, x, "set", "at most %d entries", SW_MAX_SETS);
            if (!(s->sets[s->nsets++] = strdup(kv))) return fail(c, x, "set", "out of memory");
        }
    }
    if ((x = config_setting_get_member(root, "axes")) && parse_axes(c, x, s)) return -1;
    s->scenario_axis = -1;
    for (int i = 0; i < s->naxes; i++)
        if (!strcmp(s->axes[i].key, "scenario")) s->scenario_axis = i;
    if (s->scenario_axis >= 0 && sc)
        return fail(c, x, "scenario", "give the scenario either here or as an axis, not both");
    if (s->scenario_axis >= 0)
        sw_resolve(s, s->axes[s->scenario_axis].text[0], s->scenario, sizeof s->scenario);
    else if (!sc)
        return fail(c, root, "scenario", "missing (the base scenario file, or an axis over them)");
    if ((x = config_setting_get_member(root, "ensemble")) && parse_ensemble(c, x, s)) return -1;
    /* the plan holds (and resolves) every run before any runs: bound their number */
    double points = 1;
    for (int i = 0; i < s->naxes; i++)
        points *= s->axes[i].n;
    int engines = s->engines == (SW_PACKET | SW_MODEL) ? 2 : 1;
    double runs = points * engines * s->ens_size;
    if (runs > SW_MAX_RUNS) {
        const config_setting_t *e = config_setting_get_member(root, "ensemble");
        return fail(c, e ? e : config_setting_get_member(root, "engines"),
                    e ? "ensemble.size" : "engines",
                    "%.0f points x %d engines x %d members = %.0f runs, more than %d", points,
                    engines, s->ens_size, runs, SW_MAX_RUNS);
    }
    if ((x = config_setting_get_member(root, "analysis")) && parse_analysis(c, x, s)) return -1;
    for (int i = 0; i < s->naxes; i++) {
        const char *k = s->axes[i].key;
        if (s->ens_seed && !strcmp(k, "seed"))
            return fail(c, config_setting_get_member(root, "ensemble"), "ensemble.seed",
                        "the seed is also axes[%d]", i);
        if (!strcmp(k, "duration") && s->duration > 0)
            return fail(c, config_setting_get_member(root, "duration"), "duration",
                        "duration is also axes[%d]", i);
        for (int f = 0; f < s->ens_nflows; f++) {
            char key[128];
            snprintf(key, sizeof key, "flows.%s.start", s->ens_flows[f]);
            if (!strcmp(k, key))
                return fail(c, config_setting_get_member(root, "ensemble"), "ensemble.flows",
                            "%s is also axes[%d]", key, i);
        }
    }
    return 0;
}

void sw_resolve(const struct sw_spec *s, const char *name, char *buf, size_t len)
{
    int n = name[0] == '/' || !s->dir[0] ? snprintf(buf, len, "%s", name)
                                         : snprintf(buf, len, "%s/%s", s->dir, name);
    if (n < 0 || (size_t)n >= len) buf[0] = '\0'; /* too long: reads as a missing file */
}

int sw_spec_load(struct sw_spec *s, const char *file, char *err, size_t len)
{
    memset(s, 0, sizeof *s);
    snprintf(s->file, sizeof s->file, "%s", file);
    ana_opts_default(&s->ana);
    s->ana.render = 0;
    s->ens_size = 1;
    struct sctx c = {file, err, len};
    config_t cfg;
    config_init(&cfg);
    /* the scenario files' input limits first (net/scen_input.c): libconfig is quadratic in
     * some inputs */
    char *text;
    size_t n;
    if (sci_read(file, &text, &n, err, (int)len)) {
        config_destroy(&cfg);
        return -1;
    }
    int ok = config_read_string(&cfg, text);
    free(text);
    if (!ok) {
        snprintf(err, len, "%s:%d: syntax: %s", file, config_error_line(&cfg),
                 config_error_text(&cfg));
        config_destroy(&cfg);
        return -1;
    }
    int rc = parse(&c, &cfg, s);
    config_destroy(&cfg);
    if (rc) sw_spec_free(s);
    return rc;
}

void sw_spec_free(struct sw_spec *s)
{
    for (int i = 0; i < s->nsets; i++)
        free(s->sets[i]);
    for (int i = 0; i < s->naxes; i++) {
        free(s->axes[i].text);
        free(s->axes[i].num);
    }
    free(s->ens_start);
    s->nsets = s->naxes = 0;
    s->ens_start = NULL;
}

/* sweep_plan.c: a spec's runs, each resolved and content-addressed (sweep.h).
 *
 * A run's address is FNV-1a 64 of what decides its outputs: the program version, the engine,
 * the resolved scenario written as its ns-2 export (the complete network and every TCP
 * parameter after all overrides, maintained with the ns-2 identity tests; the file name and
 * the override-order hash blanked), the model group for model runs (the packet engine ignores
 * it, so a packet run does not depend on model.* axes and is run once for all of them), and the
 * analysis options. Two runs with the same address would write the same files. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/sweep.h"
#include "model/model.h"
#include "model/model_params.h"
#include "model/model_setup.h"
#include "net/scenario.h"
#include "ns2/export.h"
#include "version.h"

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

static uint64_t fnv_str(uint64_t h, const char *s)
{
    return fnv(h, s, strlen(s) + 1);
}

const char *sw_run_scenario(const struct sw_plan *p, const struct sw_run *r, char *buf, size_t len)
{
    const struct sw_spec *s = p->spec;
    if (s->scenario_axis < 0) return s->scenario;
    sw_resolve(s, s->axes[s->scenario_axis].text[sw_point_index(p, r->point, s->scenario_axis)],
               buf, len);
    return buf;
}

int sw_point_index(const struct sw_plan *p, size_t point, int axis)
{
    const struct sw_spec *s = p->spec;
    size_t div = 1;
    for (int a = s->naxes - 1; a > axis; a--)
        div *= (size_t)s->axes[a].n;
    return (int)((point / div) % (size_t)s->axes[axis].n);
}

int sw_in_shard(const struct sw_shard *sh, size_t point)
{
    return sh->n <= 1 || (int)(point % (size_t)sh->n) == sh->i;
}

static int parse_int(const char *s, int lo, int hi, int *v)
{
    char *end;
    long x = strtol(s, &end, 10);
    if (end == s || *end || x < lo || x > hi) return -1;
    *v = (int)x;
    return 0;
}

int sw_shard_parse(struct sw_shard *sh, const char *text)
{
    char a[32] = "", b[32] = "";
    const char *slash = strchr(text, '/');
    if (slash && slash - text < 31 && strlen(slash + 1) < 31) {
        snprintf(a, sizeof a, "%.*s", (int)(slash - text), text);
        snprintf(b, sizeof b, "%s", slash + 1);
    }
    struct sw_shard x;
    if (!slash || parse_int(b, 1, SW_MAX_SHARDS, &x.n) || parse_int(a, 0, x.n - 1, &x.i)) return -1;
    *sh = x;
    return 0;
}

static int put(const char **out, int *n, int max, char **buf, size_t *left, const char *fmt,
               const char *a, const char *b)
{
    if (*n >= max) return -1;
    int k = snprintf(*buf, *left, fmt, a, b);
    if (k < 0 || (size_t)k >= *left) return -1;
    out[(*n)++] = *buf;
    *buf += k + 1;
    *left -= (size_t)k + 1;
    return 0;
}

int sw_run_sets(const struct sw_plan *p, const struct sw_run *r, const char **out, int max,
                char *buf, size_t len)
{
    const struct sw_spec *s = p->spec;
    int n = 0;
    char v[64];
    for (int i = 0; i < s->nsets; i++)
        if (put(out, &n, max, &buf, &len, "%s%s", s->sets[i], "")) return -1;
    for (int a = 0; a < s->naxes; a++)
        if (a != s->scenario_axis && put(out, &n, max, &buf, &len, "%s=%s", s->axes[a].key,
                                         s->axes[a].text[sw_point_index(p, r->point, a)]))
            return -1;
    if (s->ens_size > 1 || s->ens_nflows) {
        for (int f = 0; f < s->ens_nflows; f++) {
            double t = s->ens_start[r->member] + (s->ens_offsets ? p->start0[f] : 0);
            snprintf(v, sizeof v, "%.17g", t);
            char key[128];
            snprintf(key, sizeof key, "flows.%s.start", s->ens_flows[f]);
            if (put(out, &n, max, &buf, &len, "%s=%s", key, v)) return -1;
        }
        if (s->ens_seed) {
            snprintf(v, sizeof v, "%" PRIu64, p->seed0 + (uint64_t)r->member);
            if (put(out, &n, max, &buf, &len, "seed=%s%s", v, "")) return -1;
        }
    }
    if (s->duration > 0) {
        snprintf(v, sizeof v, "%.17g", s->duration);
        if (put(out, &n, max, &buf, &len, "duration=%s%s", v, "")) return -1;
    }
    return n;
}

static int base_of(const struct sw_spec *s, struct scenario *sc, struct sw_plan *b, char *err,
                   size_t len)
{
    char e[1024];
    if (scenario_load(sc, s->scenario, (const char *const *)s->sets, s->nsets, e, sizeof e)) {
        snprintf(err, len, "%s: scenario: %s", s->file, e);
        return -1;
    }
    b->seed0 = sc->seed;
    for (int f = 0; f < s->ens_nflows; f++) {
        int k = -1;
        for (int i = 0; i < sc->nflows && k < 0; i++)
            if (!strcmp(sc->flows[i].name, s->ens_flows[f])) k = i;
        if (k < 0) {
            snprintf(err, len, "%s:%d: ensemble.flows: no flow \"%s\" in %s", s->file, s->ens_line,
                     s->ens_flows[f], s->scenario);
            return -1;
        }
        b->start0[f] = tc_to_s(sc->flows[k].start);
    }
    return 0;
}

static void ana_text(FILE *fp, const struct ana_opts *o)
{
    fprintf(fp,
            "analysis skip=%.17g nmax=%d fit_n=%d:%d fit_eps=%.17g:%.17g mf_n=%d scales=%d "
            "min_match=%zu q=",
            o->skip, o->nmax, o->fit_n[0], o->fit_n[1], o->fit_eps[0], o->fit_eps[1], o->mf_n,
            o->scales, o->min_match);
    for (int i = 0; i < o->nq; i++)
        fprintf(fp, "%s%.17g", i ? "," : "", o->q[i]);
    fputc('\n', fp);
}

/* The run's address from its loaded scenario. -1 out of memory. */
static int address(const struct sw_spec *s, const struct scenario *sc, int engine, uint64_t *h)
{
    char *text = NULL;
    size_t n = 0;
    struct scenario *blank = malloc(sizeof *blank); /* large: not on the stack */
    FILE *fp = blank ? open_memstream(&text, &n) : NULL;
    if (!fp) {
        free(blank);
        return -1;
    }
    fprintf(fp, "tcpchaos sweep run 1 %s\nengine %s\n", TCPCHAOS_VERSION, sw_engine_names[engine]);
    char why[512];
    if (ns2_export_check(sc, why, sizeof why) == 0) {
        *blank = *sc; /* a shallow copy, only read: the file name and the hash blanked */
        blank->file[0] = '\0';
        blank->hash = 0;
        struct ns2_export_opts eo = {.trace_path = "-"};
        ns2_export_write(blank, &eo, fp);
    } else { /* not exportable: the file's bytes and the overrides in order */
        fprintf(fp, "scenario fnv1a64:%016" PRIx64 " duration %" PRId64 "\n", sc->hash,
                (int64_t)sc->duration);
    }
    if (engine == SW_MODEL)
        for (int i = 0; i < sc->nmodel; i++)
            fprintf(fp, "model.%s=%s\n", sc->model[i].key, sc->model[i].value);
    ana_text(fp, &s->ana);
    free(blank);
    if (fclose(fp) != 0) {
        free(text);
        return -1;
    }
    *h = fnv(1469598103934665603ULL, text, n);
    free(text);
    return 0;
}

/* Which setting of the spec made run r's scenario fail: the first axis whose value, alone on
 * the base, fails too; else the ensemble or the fixed sets. */
static void blame(const struct sw_plan *p, const struct sw_run *r, const char *why, char *err,
                  size_t len)
{
    const struct sw_spec *s = p->spec;
    for (int a = 0; a < s->naxes; a++) {
        const char *v = s->axes[a].text[sw_point_index(p, r->point, a)];
        if (strstr(why, s->axes[a].key) || s->naxes == 1) {
            snprintf(err, len, "%s:%d: axes[%d] (%s): value '%s': %s", s->file, s->axes[a].line, a,
                     s->axes[a].key, v, why);
            return;
        }
    }
    if (s->naxes) {
        snprintf(err, len, "%s:%d: axes: point %zu: %s", s->file, s->axes[0].line, r->point, why);
    } else if (s->ens_line) {
        snprintf(err, len, "%s:%d: ensemble: member %d: %s", s->file, s->ens_line, r->member, why);
    } else {
        snprintf(err, len, "%s: scenario: %s", s->file, why);
    }
}

/* The names of sc's flows beyond the plan's maxflows, copied whole (names have no length
 * limit). 0, or -1 out of memory (the plan stays consistent for sw_plan_free). */
static int more_flows(struct sw_plan *p, const struct scenario *sc)
{
    char **fl = realloc(p->flow, (size_t)sc->nflows * sizeof *fl);
    if (!fl) return -1;
    p->flow = fl;
    for (; p->maxflows < sc->nflows; p->maxflows++)
        if (!(p->flow[p->maxflows] = strdup(sc->flows[p->maxflows].name))) return -1;
    return 0;
}

int sw_plan_build(struct sw_plan *p, const struct sw_spec *s, char *err, size_t len)
{
    return sw_plan_build_cb(p, s, NULL, NULL, err, len);
}

int sw_plan_build_cb(struct sw_plan *p, const struct sw_spec *s,
                     void (*progress)(void *ctx, size_t done, size_t total), void *ctx, char *err,
                     size_t len)
{
    memset(p, 0, sizeof *p);
    p->spec = s;
    p->npoints = 1;
    for (int a = 0; a < s->naxes; a++)
        p->npoints *= (size_t)s->axes[a].n;
    if (s->engines & SW_PACKET) p->engine[p->nengines++] = SW_PACKET;
    if (s->engines & SW_MODEL) p->engine[p->nengines++] = SW_MODEL;
    p->members = s->ens_size;
    p->nruns = p->npoints * (size_t)p->nengines * (size_t)p->members;
    p->runs = calloc(p->nruns, sizeof *p->runs);
    enum { BUFLEN = SW_SETS_BYTES };
    struct scenario *sc = calloc(1, sizeof *sc); /* zeroed: scenario_free before each load */
    struct model_setup *su = malloc(sizeof *su);
    char *buf = malloc(BUFLEN);
    if (!p->runs || !sc || !su || !buf) {
        free(sc);
        free(su);
        free(buf);
        snprintf(err, len, "out of memory planning %zu runs", p->nruns);
        return -1;
    }
    int rc = base_of(s, sc, p, err, len);
    uint64_t ph = fnv_str(1469598103934665603ULL, "tcpchaos sweep plan 1");
    for (int a = 0; a < s->naxes && rc == 0; a++) {
        ph = fnv_str(ph, s->axes[a].key);
        for (int i = 0; i < s->axes[a].n; i++)
            ph = fnv_str(ph, s->axes[a].text[i]);
    }
    const char *sets[SW_MAX_SETS + SW_MAX_AXES + 24];
    for (size_t k = 0; k < p->nruns && rc == 0; k++) {
        struct sw_run *r = &p->runs[k];
        r->member = (int)(k % (size_t)p->members);
        r->engine = p->engine[(k / (size_t)p->members) % (size_t)p->nengines];
        r->point = k / ((size_t)p->members * (size_t)p->nengines);
        int n = sw_run_sets(p, r, sets, (int)(sizeof sets / sizeof *sets), buf, BUFLEN);
        char why[1024];
        if (n < 0) {
            snprintf(err, len, "%s: run %zu: too many overrides", s->file, k);
            rc = -1;
            break;
        }
        char file[1100];
        scenario_free(sc); /* the previous run's */
        if (scenario_load(sc, sw_run_scenario(p, r, file, sizeof file), sets, n, why, sizeof why)) {
            blame(p, r, why, err, len);
            rc = -1;
            break;
        }
        if (r->engine == SW_MODEL) {
            struct model_params mp;
            if (model_params_parse(&mp, sc, why, sizeof why) != 0 ||
                model_setup(su, sc, &mp, why, sizeof why) != 0) {
                blame(p, r, why, err, len);
                rc = -1;
                break;
            }
            model_setup_free(su);
        }
        if (sc->nflows > p->maxflows && more_flows(p, sc)) {
            snprintf(err, len, "out of memory");
            rc = -1;
            break;
        }
        if (address(s, sc, r->engine, &r->hash) != 0) {
            snprintf(err, len, "out of memory hashing run %zu", k);
            rc = -1;
            break;
        }
        snprintf(r->id, sizeof r->id, "%016" PRIx64, r->hash);
        ph = fnv_str(ph, r->id);
        if (progress) progress(ctx, k + 1, p->nruns);
    }
    scenario_free(sc);
    free(sc);
    free(su);
    free(buf);
    p->hash = ph;
    snprintf(p->id, sizeof p->id, "%016" PRIx64, ph);
    if (rc) sw_plan_free(p);
    return rc;
}

void sw_plan_free(struct sw_plan *p)
{
    free(p->runs);
    for (int i = 0; p->flow && i < p->maxflows; i++)
        free(p->flow[i]);
    free(p->flow);
    p->maxflows = 0;
    p->runs = NULL;
    p->flow = NULL;
    p->nruns = 0;
}

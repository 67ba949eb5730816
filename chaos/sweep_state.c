/* sweep_state.c: DIR/sweep.json, the plan in full (sweep.h), written atomically; read back
 * within the spec's bounds (a merge reads directories it did not write). */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/jsonin.h"
#include "chaos/sweep.h"
#include "net/scenario.h"
#include "version.h"

int sw_state_write(const struct sw_plan *p, const struct sw_shard *sh, const char *dir, char *err,
                   size_t len)
{
    const struct sw_spec *s = p->spec;
    json_t *o = json_object(), *runs = json_array(), *flows = json_array();
    json_object_set_new(o, "program", json_string("tcpchaos"));
    json_object_set_new(o, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(o, "kind", json_string("sweep"));
    json_object_set_new(o, "plan", json_string(p->id));
    json_object_set_new(o, "spec", json_string(s->file));
    json_object_set_new(o, "scenario", json_string(s->scenario));
    json_object_set_new(
        o, "shard",
        json_pack("{s:i,s:i}", "index", sh->n > 1 ? sh->i : 0, "count", sh->n > 1 ? sh->n : 1));
    sw_json_plan(o, p, 1);
    for (int i = 0; i < p->maxflows; i++)
        json_array_append_new(flows, json_string(p->flow[i]));
    json_object_set_new(o, "flows", flows);
    for (size_t k = 0; k < p->nruns; k++) /* point, engine, member follow from the order */
        json_array_append_new(runs, json_string(p->runs[k].id));
    json_object_set_new(o, "runs", runs);
    char path[4300], tmp[4400];
    snprintf(path, sizeof path, "%s/sweep.json", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    int rc = json_dump_file(o, tmp, JSON_INDENT(1) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(o);
    if (rc == 0 && rename(tmp, path) == 0) return 0;
    remove(tmp);
    snprintf(err, len, "cannot write %s", path);
    return -1;
}

static const char *jstr(json_t *j)
{
    const char *s = json_string_value(j);
    return s ? s : "";
}

static int bad(char *err, size_t len, const char *path, const char *what)
{
    snprintf(err, len, "%s: %s", path, what);
    return -1;
}

int sw_state_read(const char *dir, struct sw_spec *s, struct sw_plan *p, struct sw_shard *sh,
                  char *err, size_t len)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/sweep.json", dir);
    memset(s, 0, sizeof *s);
    memset(p, 0, sizeof *p);
    if (access(path, F_OK) != 0) return 1;
    int missing;
    json_t *o = jsonin_load_max(path, (size_t)SW_STATE_MAX_BYTES, &missing, err, len), *x;
    if (!o) return -1;
    int rc = -1;
    const char *kind = jstr(json_object_get(o, "kind"));
    const char *id = json_string_value(json_object_get(o, "plan"));
    json_t *axes = json_object_get(o, "axes"), *eng = json_object_get(o, "engines"),
           *runs = json_object_get(o, "runs"), *flows = json_object_get(o, "flows");
    if (!kind || strcmp(kind, "sweep") || !id || strlen(id) != 16 || !json_is_array(axes) ||
        !json_is_array(eng) || !json_is_array(runs) || !json_is_array(flows)) {
        bad(err, len, path, "not a sweep's state (kind, plan, axes, engines, runs, flows)");
        goto out;
    }
    snprintf(p->id, sizeof p->id, "%s", id);
    p->hash = strtoull(id, NULL, 16);
    snprintf(s->file, sizeof s->file, "%s", jstr(json_object_get(o, "spec")));
    snprintf(s->scenario, sizeof s->scenario, "%s", jstr(json_object_get(o, "scenario")));
    json_t *shj = json_object_get(o, "shard");
    json_int_t shi = json_integer_value(json_object_get(shj, "index")),
               shn = json_integer_value(json_object_get(shj, "count"));
    if (shn < 1 || shn > SW_MAX_SHARDS || shi < 0 || shi >= shn) {
        bad(err, len, path, "shard: bad index or count");
        goto out;
    }
    sh->i = (int)shi;
    sh->n = (int)shn;
    size_t i;
    p->npoints = 1;
    if (json_array_size(axes) > SW_MAX_AXES) {
        bad(err, len, path, "axes: more than 8");
        goto out;
    }
    json_array_foreach(axes, i, x)
    {
        struct sw_axis *a = &s->axes[s->naxes++];
        const char *key = jstr(json_object_get(x, "key"));
        json_t *v = json_object_get(x, "values"), *nv = json_object_get(x, "numbers");
        size_t n = json_array_size(v);
        /* npoints stays <= SW_MAX_POINTS: no product overflows */
        if (!*key || strlen(key) >= sizeof a->key || !n || json_array_size(nv) != n ||
            n > SW_MAX_POINTS / p->npoints) {
            bad(err, len, path, "axes: bad entry");
            goto out;
        }
        snprintf(a->key, sizeof a->key, "%s", key);
        a->n = (int)n;
        a->text = calloc(n, sizeof *a->text);
        a->num = calloc(n, sizeof *a->num);
        if (!a->text || !a->num) {
            bad(err, len, path, "out of memory");
            goto out;
        }
        for (size_t k = 0; k < n; k++) {
            const char *t = json_string_value(json_array_get(v, k));
            if (!t || strlen(t) >= sizeof a->text[k]) {
                bad(err, len, path, "axes: values: expected strings under 64 bytes");
                goto out;
            }
            snprintf(a->text[k], sizeof a->text[k], "%s", t);
            json_t *nk = json_array_get(nv, k);
            a->num[k] = json_is_number(nk) ? json_number_value(nk) : NAN;
        }
        p->npoints *= n;
    }
    json_array_foreach(eng, i, x)
    {
        const char *e = json_string_value(x);
        int v = e && !strcmp(e, "packet") ? SW_PACKET : e && !strcmp(e, "model") ? SW_MODEL : 0;
        if (!v || p->nengines == 2) {
            bad(err, len, path, "engines: expected packet and/or model");
            goto out;
        }
        p->engine[p->nengines++] = v;
        s->engines |= v;
    }
    json_int_t members = json_integer_value(json_object_get(o, "members"));
    if (members < 1 || members > SW_MAX_ENS) {
        bad(err, len, path, "members: expected 1..1024");
        goto out;
    }
    p->members = (int)members;
    s->ens_size = p->members;
    p->nruns = json_array_size(runs);
    if (json_array_size(flows) > SW_MAX_FLOWS) {
        bad(err, len, path, "flows: more than a scenario has");
        goto out;
    }
    if (!p->nengines || p->nruns != p->npoints * (size_t)p->nengines * (size_t)p->members) {
        bad(err, len, path, "runs: not one per point, engine and member");
        goto out;
    }
    p->runs = calloc(p->nruns, sizeof *p->runs);
    p->flow = calloc(json_array_size(flows) + 1, sizeof *p->flow);
    if (!p->runs || !p->flow) {
        bad(err, len, path, "out of memory");
        goto out;
    }
    json_array_foreach(flows, i, x)
    {
        if (!(p->flow[i] = strdup(jstr(x)))) {
            bad(err, len, path, "out of memory");
            goto out;
        }
        p->maxflows++;
    }
    json_array_foreach(runs, i, x)
    {
        struct sw_run *r = &p->runs[i];
        const char *rid = json_string_value(x);
        if (!rid || strlen(rid) != 16 || strspn(rid, "0123456789abcdef") != 16) {
            bad(err, len, path, "runs: expected 16 hex digits");
            goto out;
        }
        snprintf(r->id, sizeof r->id, "%s", rid);
        r->hash = strtoull(rid, NULL, 16);
        r->member = (int)(i % (size_t)p->members);
        r->engine = p->engine[(i / (size_t)p->members) % (size_t)p->nengines];
        r->point = i / ((size_t)p->members * (size_t)p->nengines);
    }
    p->spec = s;
    rc = 0;
out:
    json_decref(o);
    if (rc) {
        sw_plan_free(p);
        sw_spec_free(s);
    }
    return rc;
}

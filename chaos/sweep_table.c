/* sweep_table.c: results.csv and results.json of a sweep, built only from the plan and the
 * run directories (never from how, where or in what order they ran), so that a resumed sweep,
 * a rerun and a merge of shards write the same bytes. Fields of summary.json and
 * analysis.json are read by name; fields added to them later are ignored. */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/sweep.h"
#include "core/outdir.h"
#include "version.h"

enum { Q_K0, Q_K1, Q_K2, Q_D0, Q_D2, NQ };
static const char *const qname[NQ] = {"K0", "K1", "K2", "D0", "D2"};
enum { F_SHARE, F_LOSS, F_TIMEOUTS, NF };
static const char *const fname[NF] = {"share", "loss_rate", "timeouts"};

struct rec {
    int status; /* 0 missing, 1 ok, 2 failed */
    char error[512];
    int nflows, winner; /* winner: 1-based, 0 unknown */
    double *f;          /* nflows x NF */
    double q[NQ], se[NQ];
};

static double jnum(json_t *j)
{
    return json_is_number(j) ? json_number_value(j) : NAN;
}

static void read_ok(struct rec *r, const char *run)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/summary.json", run);
    json_t *s = json_load_file(path, 0, NULL), *fl = json_object_get(s, "flows"), *x;
    r->nflows = (int)json_array_size(fl);
    r->f = calloc((size_t)(r->nflows ? r->nflows : 1) * NF, sizeof *r->f);
    r->winner = (int)json_integer_value(json_object_get(s, "winner"));
    size_t i;
    json_array_foreach(fl, i, x)
    {
        if (!r->f) break;
        r->f[i * NF + F_SHARE] = jnum(json_object_get(x, "throughput_share"));
        r->f[i * NF + F_LOSS] = jnum(json_object_get(x, "loss_rate"));
        r->f[i * NF + F_TIMEOUTS] = jnum(json_object_get(x, "timeouts"));
    }
    json_decref(s);
    for (int k = 0; k < NQ; k++)
        r->q[k] = r->se[k] = NAN;
    snprintf(path, sizeof path, "%s/analysis/analysis.json", run);
    json_t *a = json_load_file(path, 0, NULL), *t;
    t = json_object_get(a, "topological_entropy");
    r->q[Q_K0] = jnum(json_object_get(t, "K0"));
    r->se[Q_K0] = jnum(json_object_get(t, "se"));
    json_array_foreach(json_object_get(a, "renyi"), i, x)
    {
        double q = jnum(json_object_get(x, "q"));
        int k = q == 1.0 ? Q_K1 : q == 2.0 ? Q_K2 : -1;
        if (k < 0) continue;
        r->q[k] = jnum(json_object_get(x, "Kq"));
        r->se[k] = jnum(json_object_get(x, "se"));
    }
    json_t *d = json_object_get(a, "dimensions");
    r->q[Q_D0] = jnum(json_object_get(json_object_get(d, "D0"), "D0"));
    r->se[Q_D0] = jnum(json_object_get(json_object_get(d, "D0"), "se"));
    r->q[Q_D2] = jnum(json_object_get(json_object_get(d, "D2"), "D2"));
    r->se[Q_D2] = jnum(json_object_get(json_object_get(d, "D2"), "se"));
    json_decref(a);
}

/* The run's record: the first directory holding it successfully, else a failure. */
static void read_rec(struct rec *r, const char *id, const char *const *dirs, int n)
{
    memset(r, 0, sizeof *r);
    for (int pass = 0; pass < 2 && r->status != 1; pass++)
        for (int d = 0; d < n && r->status != 1; d++) {
            char run[4200], path[4300];
            snprintf(run, sizeof run, "%.4096s/runs/%.16s", dirs[d], id);
            snprintf(path, sizeof path, "%s/run.json", run);
            json_t *o = json_load_file(path, 0, NULL);
            const char *st = json_string_value(json_object_get(o, "status"));
            if (st && !strcmp(st, "ok") && pass == 0) {
                r->status = 1;
                read_ok(r, run);
            } else if (st && !strcmp(st, "failed") && pass == 1 && r->status == 0) {
                r->status = 2;
                const char *e = json_string_value(json_object_get(o, "error"));
                snprintf(r->error, sizeof r->error, "%s", e ? e : "failed");
            }
            json_decref(o);
        }
}

/* mean and population sd of the finite values */
struct acc {
    int n;
    double s, s2;
};
static void add(struct acc *a, double v)
{
    if (!isfinite(v)) return;
    a->n++;
    a->s += v;
    a->s2 += v * v;
}
static double mean(const struct acc *a)
{
    return a->n ? a->s / a->n : NAN;
}
static double sd(const struct acc *a)
{
    if (a->n < 2) return NAN;
    double m = a->s / a->n, v = a->s2 / a->n - m * m;
    return v > 0 ? sqrt(v) : 0;
}

/* One point on one engine over its ensemble. */
struct row {
    int members, ok, failed, missing, winner, winner_runs, nflows;
    const char *error;
    struct acc q[NQ], se[NQ], wshare, *f; /* f: maxflows x NF */
};

static void row_build(struct row *w, const struct sw_plan *p, const struct rec *recs, size_t first)
{
    memset(w, 0, sizeof *w);
    w->f = calloc((size_t)(p->maxflows ? p->maxflows : 1) * NF, sizeof *w->f);
    w->members = p->members;
    int *votes = calloc((size_t)p->maxflows + 1, sizeof *votes);
    for (int m = 0; m < p->members; m++) {
        const struct rec *r = &recs[first + (size_t)m];
        if (r->status == 0) w->missing++;
        if (r->status == 2) {
            w->failed++;
            if (!w->error) w->error = r->error;
        }
        if (r->status != 1) continue;
        w->ok++;
        if (r->nflows > w->nflows) w->nflows = r->nflows;
        if (votes && r->winner >= 1 && r->winner <= p->maxflows) votes[r->winner]++;
        for (int k = 0; k < NQ; k++) {
            add(&w->q[k], r->q[k]);
            add(&w->se[k], r->se[k]);
        }
        for (int i = 0; i < r->nflows && i < p->maxflows && w->f; i++)
            for (int k = 0; k < NF; k++)
                add(&w->f[i * NF + k], r->f[i * NF + k]);
    }
    for (int i = 1; votes && i <= p->maxflows; i++) /* the most frequent; ties: lowest index */
        if (votes[i] > w->winner_runs) {
            w->winner_runs = votes[i];
            w->winner = i;
        }
    for (int m = 0; m < p->members && w->winner; m++) {
        const struct rec *r = &recs[first + (size_t)m];
        if (r->status == 1 && w->winner <= r->nflows) add(&w->wshare, r->f[(w->winner - 1) * NF]);
    }
    free(votes);
}

static double rel(const struct acc *m, const struct acc *pk)
{
    double a = mean(m), b = mean(pk);
    return isfinite(a) && isfinite(b) && b != 0 ? (a - b) / fabs(b) : NAN;
}

/* ---- CSV ---- */

static void cnum(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, ",%.10g", v);
    else
        fputc(',', fp);
}

static void cstr(FILE *fp, const char *s)
{
    fputc(',', fp);
    if (!s || !*s) return;
    fputc('"', fp);
    for (; *s; s++) {
        if (*s == '"') fputc('"', fp);
        fputc(*s == '\n' ? ' ' : *s, fp);
    }
    fputc('"', fp);
}

/* ",PREFIXNAMESUFFIX" as one RFC 4180 field: quoted, quotes doubled, when it holds a comma,
 * a quote, CR or LF (a flow name may, from a merge's sweep.json; libconfig strings may hold
 * newlines), else bare, or always quoted when quote is set (the winner column). */
static void cname(FILE *fp, const char *prefix, const char *name, const char *suffix, int quote)
{
    quote |= strpbrk(name, ",\"\r\n") != NULL;
    fputc(',', fp);
    if (quote) fputc('"', fp);
    fputs(prefix, fp);
    for (const char *c = name; *c; c++) {
        if (*c == '"') fputc('"', fp);
        fputc(*c, fp);
    }
    fputs(suffix, fp);
    if (quote) fputc('"', fp);
}

static void csv_header(FILE *fp, const struct sw_plan *p)
{
    const struct sw_spec *s = p->spec;
    fputs("point", fp);
    for (int a = 0; a < s->naxes; a++)
        cstr(fp, s->axes[a].key);
    fputs(",engine,members,ok,failed,missing,winner,winner_runs,winner_share,winner_share_sd", fp);
    for (int k = 0; k < NQ; k++)
        fprintf(fp, ",%s,%s_se,%s_sd", qname[k], qname[k], qname[k]);
    for (int i = 0; i < p->maxflows; i++)
        for (int k = 0; k < NF; k++) {
            char pre[32];
            snprintf(pre, sizeof pre, "%s_", fname[k]);
            cname(fp, pre, p->flow[i], "", 0);
            cname(fp, pre, p->flow[i], "_sd", 0);
        }
    if (p->nengines == 2) {
        for (int k = 0; k < NQ; k++)
            fprintf(fp, ",rel_%s", qname[k]);
        fputs(",d_winner_share,same_winner", fp);
    }
    fputs(",error\n", fp);
}

static void csv_row(FILE *fp, const struct sw_plan *p, size_t pt, int engine, const struct row *w,
                    const struct row *pk)
{
    const struct sw_spec *s = p->spec;
    fprintf(fp, "%zu", pt);
    for (int a = 0; a < s->naxes; a++)
        cstr(fp, s->axes[a].text[sw_point_index(p, pt, a)]);
    fprintf(fp, ",%s,%d,%d,%d,%d", sw_engine_names[engine], w->members, w->ok, w->failed,
            w->missing);
    if (w->winner)
        cname(fp, "", p->flow[w->winner - 1], "", 1);
    else
        fputc(',', fp);
    fprintf(fp, ",%d", w->winner_runs);
    cnum(fp, mean(&w->wshare));
    cnum(fp, sd(&w->wshare));
    for (int k = 0; k < NQ; k++) {
        cnum(fp, mean(&w->q[k]));
        cnum(fp, mean(&w->se[k]));
        cnum(fp, sd(&w->q[k]));
    }
    for (int i = 0; i < p->maxflows; i++)
        for (int k = 0; k < NF; k++) {
            cnum(fp, mean(&w->f[i * NF + k]));
            cnum(fp, sd(&w->f[i * NF + k]));
        }
    if (p->nengines == 2) {
        for (int k = 0; k < NQ; k++)
            cnum(fp, pk ? rel(&w->q[k], &pk->q[k]) : NAN);
        cnum(fp, pk ? mean(&w->wshare) - mean(&pk->wshare) : NAN);
        if (pk && w->winner && pk->winner)
            fprintf(fp, ",%d", w->winner == pk->winner);
        else
            fputc(',', fp);
    }
    cstr(fp, w->error);
    fputc('\n', fp);
}

/* ---- JSON ---- */

static json_t *jreal(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

static json_t *jstat(const struct acc *a, const struct acc *se)
{
    json_t *o = json_object();
    json_object_set_new(o, "mean", jreal(mean(a)));
    json_object_set_new(o, "sd", jreal(sd(a)));
    if (se) json_object_set_new(o, "se", jreal(mean(se)));
    return o;
}

static json_t *jrun(const struct sw_plan *p, const struct sw_run *r, const struct rec *c)
{
    json_t *o = json_object();
    json_object_set_new(o, "member", json_integer(r->member));
    json_object_set_new(o, "run", json_string(r->id));
    json_object_set_new(o, "status",
                        json_string(c->status == 1   ? "ok"
                                    : c->status == 2 ? "failed"
                                                     : "missing"));
    if (c->status == 2) json_object_set_new(o, "error", json_string(c->error));
    if (c->status != 1) return o;
    json_object_set_new(o, "winner",
                        c->winner >= 1 && c->winner <= p->maxflows
                            ? json_string(p->flow[c->winner - 1])
                            : json_null());
    for (int k = 0; k < NQ; k++)
        json_object_set_new(o, qname[k], jreal(c->q[k]));
    json_t *f = json_array();
    for (int i = 0; i < c->nflows; i++) {
        json_t *x = json_object();
        for (int k = 0; k < NF; k++)
            json_object_set_new(x, fname[k], jreal(c->f[i * NF + k]));
        json_array_append_new(f, x);
    }
    json_object_set_new(o, "flows", f);
    return o;
}

static json_t *jrow(const struct sw_plan *p, const struct row *w, const struct row *pk)
{
    json_t *o = json_object();
    json_object_set_new(o, "members", json_integer(w->members));
    json_object_set_new(o, "ok", json_integer(w->ok));
    json_object_set_new(o, "failed", json_integer(w->failed));
    json_object_set_new(o, "missing", json_integer(w->missing));
    if (w->error) json_object_set_new(o, "error", json_string(w->error));
    json_object_set_new(o, "winner", w->winner ? json_string(p->flow[w->winner - 1]) : json_null());
    json_object_set_new(o, "winner_runs", json_integer(w->winner_runs));
    json_object_set_new(o, "winner_share", jstat(&w->wshare, NULL));
    for (int k = 0; k < NQ; k++)
        json_object_set_new(o, qname[k], jstat(&w->q[k], &w->se[k]));
    json_t *f = json_array();
    for (int i = 0; i < w->nflows && i < p->maxflows; i++) {
        json_t *x = json_object();
        json_object_set_new(x, "name", json_string(p->flow[i]));
        for (int k = 0; k < NF; k++)
            json_object_set_new(x, fname[k], jstat(&w->f[i * NF + k], NULL));
        json_array_append_new(f, x);
    }
    json_object_set_new(o, "flows", f);
    if (pk) {
        json_t *v = json_object();
        for (int k = 0; k < NQ; k++) {
            char key[16];
            snprintf(key, sizeof key, "rel_%s", qname[k]);
            json_object_set_new(v, key, jreal(rel(&w->q[k], &pk->q[k])));
        }
        json_object_set_new(v, "d_winner_share", jreal(mean(&w->wshare) - mean(&pk->wshare)));
        json_object_set_new(v, "same_winner",
                            w->winner && pk->winner ? json_boolean(w->winner == pk->winner)
                                                    : json_null());
        json_object_set_new(o, "vs_packet", v);
    }
    return o;
}

static json_t *jhead(const struct sw_plan *p)
{
    json_t *o = json_object();
    json_object_set_new(o, "program", json_string("tcpchaos"));
    json_object_set_new(o, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(o, "plan", json_string(p->id));
    sw_json_plan(o, p, 0);
    return o;
}

int sw_table_write(const struct sw_plan *p, const char *out, const char *const *dirs, int n,
                   const struct sw_shard *sh, struct sw_totals *total, char *err, size_t len)
{
    err[0] = '\0';
    struct rec *recs = calloc(p->nruns ? p->nruns : 1, sizeof *recs);
    size_t per = (size_t)p->members;
    if (!recs) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    for (size_t k = 0; k < p->nruns; k++)
        if (sw_in_shard(sh, p->runs[k].point)) read_rec(&recs[k], p->runs[k].id, dirs, n);
    char path[4300];
    struct afile csv, js;
    snprintf(path, sizeof path, "%s/results.csv", out);
    if (af_open(&csv, path, "point,") != 0) {
        snprintf(err, len, "%s", csv.why[0] ? csv.why : "cannot write results.csv");
        free(recs);
        return -1;
    }
    csv_header(csv.fp, p);
    json_t *root = jhead(p), *points = json_array();
    size_t tot[4] = {0}; /* points, ok, failed, missing runs */
    for (size_t pt = 0; pt < p->npoints; pt++) {
        if (!sw_in_shard(sh, pt)) continue;
        tot[0]++;
        json_t *jp = json_object(), *vals = json_object(), *je = json_object();
        json_object_set_new(jp, "point", json_integer((json_int_t)pt));
        for (int a = 0; a < p->spec->naxes; a++) {
            const struct sw_axis *ax = &p->spec->axes[a];
            int i = sw_point_index(p, pt, a);
            json_object_set_new(vals, ax->key,
                                isfinite(ax->num[i]) && strcmp(ax->text[i], "true") &&
                                        strcmp(ax->text[i], "false")
                                    ? json_real(ax->num[i])
                                    : json_string(ax->text[i]));
        }
        json_object_set_new(jp, "values", vals);
        struct row rows[2];
        for (int e = 0; e < p->nengines; e++) {
            size_t first = (pt * (size_t)p->nengines + (size_t)e) * per;
            row_build(&rows[e], p, recs, first);
            const struct row *pk = e == 1 ? &rows[0] : NULL;
            csv_row(csv.fp, p, pt, p->engine[e], &rows[e], pk);
            json_t *jr = jrow(p, &rows[e], pk), *runs = json_array();
            for (size_t m = 0; m < per; m++)
                json_array_append_new(runs, jrun(p, &p->runs[first + m], &recs[first + m]));
            json_object_set_new(jr, "runs", runs);
            json_object_set_new(je, sw_engine_names[p->engine[e]], jr);
            tot[1] += (size_t)rows[e].ok;
            tot[2] += (size_t)rows[e].failed;
            tot[3] += (size_t)rows[e].missing;
        }
        for (int e = 0; e < p->nengines; e++)
            free(rows[e].f);
        json_object_set_new(jp, "engines", je);
        json_array_append_new(points, jp);
    }
    json_object_set_new(root, "points", points);
    json_object_set_new(root, "totals",
                        json_pack("{s:I,s:I,s:I,s:I}", "points", (json_int_t)tot[0], "ok",
                                  (json_int_t)tot[1], "failed", (json_int_t)tot[2], "missing",
                                  (json_int_t)tot[3]));
    if (total) *total = (struct sw_totals){tot[0], tot[1], tot[2], tot[3]};
    int rc = af_close(&csv, 1);
    snprintf(path, sizeof path, "%s/results.json", out);
    if (rc == 0 && af_open(&js, path, "{") == 0) {
        rc =
            json_dumpf(root, js.fp, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
        fputc('\n', js.fp);
        rc = af_close(&js, rc == 0) == 0 ? 0 : -1;
    } else if (rc == 0) {
        snprintf(err, len, "%s", js.why[0] ? js.why : "cannot write results.json");
        rc = -1;
    }
    if (rc && !err[0]) snprintf(err, len, "%s: cannot write the results", out);
    json_decref(root);
    for (size_t k = 0; k < p->nruns; k++)
        free(recs[k].f);
    free(recs);
    return rc;
}

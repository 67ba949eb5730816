/* rundir.c: run-directory reader for comparisons (`tcpchaos compare`, tc_compare). */
#include "analysis/rundir.h"

#include "analysis/jsonin.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

const char *const rundir_ana_names[RD_NANA] = {"K0", "K1", "K2", "D0", "D2"};

static int fail(char *err, int errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, (size_t)errlen, fmt, ap);
    va_end(ap);
    return -1;
}

/* header: time,flow,seqno,node,link,w1..wN */
static int header(struct rundir *r, char *line, const char *path, char *err, int errlen)
{
    static const char *want[] = {"time", "flow", "seqno", "node", "link"};
    char *save = NULL;
    int i = 0;
    for (char *tok = strtok_r(line, ",\r\n", &save); tok; tok = strtok_r(NULL, ",\r\n", &save)) {
        if (i < 5 && strcmp(tok, want[i]))
            return fail(err, errlen, "%s:1: header: column %d is '%s', expected '%s'", path, i + 1,
                        tok, want[i]);
        if (i >= 5 && (tok[0] != 'w' || atoi(tok + 1) != i - 4))
            return fail(err, errlen, "%s:1: header: column %d is '%s', expected 'w%d'", path, i + 1,
                        tok, i - 4);
        i++;
    }
    if (i < 5 || i - 5 > SC_MAX_FLOWS)
        return fail(err, errlen, "%s:1: header: %d columns", path, i);
    r->nflows = i - 5;
    return 0;
}

static int row(struct rundir *r, char *line, long ln, const char *path, char *err, int errlen)
{
    char *f[5 + SC_MAX_FLOWS + 1], *p = line;
    int n = 0;
    while (n < 5 + SC_MAX_FLOWS + 1) {
        f[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    p[strcspn(p, "\r\n")] = '\0';
    if (n != 5 + r->nflows)
        return fail(err, errlen, "%s:%ld: row: %d columns, expected %d", path, ln, n,
                    5 + r->nflows);
    struct rundir_loss *l = &r->loss[r->nloss];
    char *end;
    l->time = strtod(f[0], &end);
    if (end == f[0] || *end) return fail(err, errlen, "%s:%ld: time: '%s'", path, ln, f[0]);
    l->flow = (int)strtol(f[1], &end, 10);
    if (end == f[1] || *end || l->flow < 1 || l->flow > r->nflows)
        return fail(err, errlen, "%s:%ld: flow: '%s'", path, ln, f[1]);
    l->seqno = strtol(f[2], &end, 10);
    if (end == f[2] || *end) return fail(err, errlen, "%s:%ld: seqno: '%s'", path, ln, f[2]);
    for (int k = 0; k < r->nflows; k++) {
        double *w = &r->w[r->nloss * r->nflows + k];
        *w = strtod(f[5 + k], &end);
        if (end == f[5 + k] || *end)
            return fail(err, errlen, "%s:%ld: w%d: '%s'", path, ln, k + 1, f[5 + k]);
    }
    r->nloss++;
    return 0;
}

static int load_losses(struct rundir *r, char *err, int errlen)
{
    char path[4200], line[8192];
    snprintf(path, sizeof path, "%s/losses.csv", r->path);
    FILE *fp = fopen(path, "r");
    if (!fp) return fail(err, errlen, "%s: %s", path, strerror(errno));
    int rc = fgets(line, sizeof line, fp) ? header(r, line, path, err, errlen)
                                          : fail(err, errlen, "%s:1: empty file", path);
    long cap = 0, ln = 1;
    while (rc == 0 && fgets(line, sizeof line, fp)) {
        ln++;
        if (!strchr(line, '\n') && !feof(fp)) {
            rc = fail(err, errlen, "%s:%ld: line longer than %zu bytes", path, ln, sizeof line - 2);
            break;
        }
        if (r->nloss == cap) {
            cap = cap ? 2 * cap : 4096;
            void *a = realloc(r->loss, sizeof *r->loss * (size_t)cap);
            if (a) r->loss = a;
            void *b = realloc(r->w, sizeof *r->w * (size_t)cap * (size_t)(r->nflows + 1));
            if (b) r->w = b;
            if (!a || !b) {
                rc = fail(err, errlen, "out of memory");
                break;
            }
        }
        rc = row(r, line, ln, path, err, errlen);
    }
    fclose(fp);
    return rc;
}

static void val(struct rundir_val *v, json_t *j)
{
    v->have = json_is_number(j);
    v->v = v->have ? json_number_value(j) : NAN;
}

/* DIR/name, parsed; NULL when absent or malformed (the comparison shows n/a then) */
static json_t *load_json(const struct rundir *r, const char *name)
{
    char path[4200], e[64];
    int missing;
    snprintf(path, sizeof path, "%s/%s", r->path, name);
    return jsonin_load(path, &missing, e, sizeof e);
}

static void load_summary(struct rundir *r)
{
    json_t *o = load_json(r, "summary.json"), *fl;
    if (!o) return;
    const char *eng = json_string_value(json_object_get(o, "engine"));
    snprintf(r->engine, sizeof r->engine, "%s", eng ? eng : "?");
    size_t i;
    json_t *f;
    fl = json_object_get(o, "flows");
    json_array_foreach(fl, i, f)
    {
        if (i >= SC_MAX_FLOWS) break;
        struct rundir_flow *rf = &r->flow[i];
        const char *nm = json_string_value(json_object_get(f, "name"));
        snprintf(rf->name, sizeof rf->name, "%s", nm ? nm : "");
        val(&rf->share, json_object_get(f, "throughput_share"));
        val(&rf->loss_rate, json_object_get(f, "loss_rate"));
        val(&rf->timeouts, json_object_get(f, "timeouts"));
        val(&rf->drops, json_object_get(f, "drops"));
    }
    json_decref(o);
}

static void val_se(struct rundir *r, int i, json_t *obj, const char *key)
{
    val(&r->ana[i], json_object_get(obj, key));
    val(&r->ana_err[i], json_object_get(obj, "se"));
}

/* analysis/analysis.json of `tcpchaos analyze`: K0 = topological_entropy.K0, K1 and K2 = the
 * renyi entry with q = 1, 2 (Kq), D0 and D2 = dimensions.D0.D0 and dimensions.D2.D2; each with
 * its fit's standard error "se". */
static void load_analysis(struct rundir *r)
{
    json_t *o = load_json(r, "analysis/analysis.json"), *x;
    if (!o) return;
    val_se(r, RD_K0, json_object_get(o, "topological_entropy"), "K0");
    size_t i;
    json_array_foreach(json_object_get(o, "renyi"), i, x)
    {
        double q = json_number_value(json_object_get(x, "q"));
        if (q == 1.0 || q == 2.0) val_se(r, q == 1.0 ? RD_K1 : RD_K2, x, "Kq");
    }
    json_t *dims = json_object_get(o, "dimensions");
    val_se(r, RD_D0, json_object_get(dims, "D0"), "D0");
    val_se(r, RD_D2, json_object_get(dims, "D2"), "D2");
    json_decref(o);
}

int rundir_load(struct rundir *r, const char *dir, char *err, int errlen)
{
    memset(r, 0, sizeof *r);
    snprintf(r->path, sizeof r->path, "%s", dir);
    snprintf(r->engine, sizeof r->engine, "?");
    if (load_losses(r, err, errlen)) {
        rundir_free(r);
        return -1;
    }
    load_summary(r);
    load_analysis(r);
    return 0;
}

void rundir_free(struct rundir *r)
{
    free(r->loss);
    free(r->w);
    r->loss = NULL;
    r->w = NULL;
}

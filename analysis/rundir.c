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

/* header: time,flow,seqno,node,link then w1..wN (wide) or cwnd (narrow, docs/formats.md) */
static int header(struct rundir *r, char *line, const char *path, char *err, int errlen)
{
    r->wide = 1;
    static const char *want[] = {"time", "flow", "seqno", "node", "link"};
    char *save = NULL;
    int i = 0;
    for (char *tok = strtok_r(line, ",\r\n", &save); tok; tok = strtok_r(NULL, ",\r\n", &save)) {
        if (i < 5 && strcmp(tok, want[i]))
            return fail(err, errlen, "%s:1: header: column %d is '%s', expected '%s'", path, i + 1,
                        tok, want[i]);
        if (i == 5 && !strcmp(tok, "cwnd"))
            r->wide = 0;
        else if (i >= 5 && (!r->wide || tok[0] != 'w' || atoi(tok + 1) != i - 4))
            return fail(err, errlen, "%s:1: header: column %d is '%s', expected %s", path, i + 1,
                        tok, r->wide ? "w1..wN or cwnd" : "nothing after cwnd");
        i++;
    }
    if (i < 6) return fail(err, errlen, "%s:1: header: %d columns", path, i);
    r->nflows = r->wide ? i - 5 : 0; /* narrow: the largest flow seen, or summary.json's count */
    return 0;
}

static int row(struct rundir *r, char *line, long ln, const char *path, char **f, char *err,
               int errlen)
{
    char *p = line;
    int n = 0, want = 5 + (r->wide ? r->nflows : 1);
    while (n < want + 1) {
        f[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    p[strcspn(p, "\r\n")] = '\0';
    if (n != want)
        return fail(err, errlen, "%s:%ld: row: %d columns, expected %d", path, ln, n, want);
    struct rundir_loss *l = &r->loss[r->nloss];
    char *end;
    l->time = strtod(f[0], &end);
    if (end == f[0] || *end) return fail(err, errlen, "%s:%ld: time: '%s'", path, ln, f[0]);
    long fl = strtol(f[1], &end, 10);
    if (end == f[1] || *end || fl < 1 || (r->wide && fl > r->nflows) || fl > 0x3fffffff)
        return fail(err, errlen, "%s:%ld: flow: '%s'", path, ln, f[1]);
    l->flow = (int)fl;
    if (!r->wide && l->flow > r->nflows) r->nflows = l->flow;
    l->seqno = strtol(f[2], &end, 10);
    if (end == f[2] || *end) return fail(err, errlen, "%s:%ld: seqno: '%s'", path, ln, f[2]);
    for (int k = 0; r->wide && k < r->nflows; k++) {
        double *w = &r->w[r->nloss * r->nflows + k];
        *w = strtod(f[5 + k], &end);
        if (end == f[5 + k] || *end)
            return fail(err, errlen, "%s:%ld: w%d: '%s'", path, ln, k + 1, f[5 + k]);
    }
    const char *wl = f[r->wide ? 4 + l->flow : 5];
    r->wl[r->nloss] = strtod(wl, &end);
    if (end == wl || *end) return fail(err, errlen, "%s:%ld: cwnd: '%s'", path, ln, wl);
    r->nloss++;
    return 0;
}

/* The longest line a valid losses.csv can have: its fields are numbers and short names, so a
 * longer line is a defect (and a hostile file never makes the reader allocate without bound). */
#define RD_MAX_HEADER ((size_t)1 << 23) /* w1..wN for a million flows */
#define RD_MAX_FIELD 64

/* Line 1 as fgets(line, RD_MAX_HEADER, fp) reads it (through '\n', at most RD_MAX_HEADER - 1
 * bytes), into a buffer that grows only as far as the header does: an 8 MB buffer for every file
 * costs more than the read under ASan. *cap: the buffer's size. 1: nothing read; -1: no memory. */
static int read_header(FILE *fp, char **line, size_t *cap)
{
    size_t n = 0;
    int c = 0;
    *cap = 4096;
    if (!(*line = malloc(*cap))) return -1;
    while (n < RD_MAX_HEADER - 1 && c != '\n' && (c = getc(fp)) != EOF) {
        if (n + 1 == *cap) {
            char *l2 = realloc(*line, *cap *= 2);
            if (!l2) return -1;
            *line = l2;
        }
        (*line)[n++] = (char)c;
    }
    (*line)[n] = '\0';
    return n ? 0 : 1;
}

static int load_losses(struct rundir *r, char *err, int errlen)
{
    char path[4200], **f = NULL;
    snprintf(path, sizeof path, "%s/losses.csv", r->path);
    FILE *fp = fopen(path, "r");
    if (!fp) return fail(err, errlen, "%s: %s", path, strerror(errno));
    size_t cap_line;
    char *line = NULL;
    int rc = 0;
    int got = read_header(fp, &line, &cap_line);
    if (got < 0)
        rc = fail(err, errlen, "out of memory");
    else if (got > 0)
        rc = fail(err, errlen, "%s:1: empty file", path);
    else if (!strchr(line, '\n') && !feof(fp))
        rc = fail(err, errlen, "%s:1: line longer than %zu bytes", path, RD_MAX_HEADER - 2);
    else
        rc = header(r, line, path, err, errlen);
    if (rc == 0) {
        cap_line = (size_t)(6 + (r->wide ? r->nflows : 1)) * RD_MAX_FIELD + 2;
        char *l2 = realloc(line, cap_line);
        if (l2) line = l2;
        if (!l2 || !(f = malloc(sizeof *f * ((size_t)r->nflows + 7))))
            rc = fail(err, errlen, "out of memory");
    }
    long cap = 0, ln = 1;
    while (rc == 0 && fgets(line, (int)cap_line, fp)) {
        ln++;
        if (!strchr(line, '\n') && !feof(fp)) {
            rc = fail(err, errlen, "%s:%ld: line longer than %zu bytes", path, ln, cap_line - 2);
            break;
        }
        if (r->nloss == cap) {
            cap = cap ? 2 * cap : 256; /* small first: the window rows are nflows wide */
            void *a = realloc(r->loss, sizeof *r->loss * (size_t)cap);
            if (a) r->loss = a;
            void *b =
                r->wide ? realloc(r->w, sizeof *r->w * (size_t)cap * (size_t)(r->nflows + 1)) : r;
            if (b && r->wide) r->w = b;
            void *c = realloc(r->wl, sizeof *r->wl * (size_t)cap);
            if (c) r->wl = c;
            if (!a || !b || !c) {
                rc = fail(err, errlen, "out of memory");
                break;
            }
        }
        rc = row(r, line, ln, path, f, err, errlen);
    }
    free(line);
    free(f);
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
    size_t n = json_array_size(fl);
    if (!r->wide && (size_t)r->nflows < n && n < 0x3fffffff) r->nflows = (int)n;
    struct rundir_flow *nf = realloc(r->flow, sizeof *nf * ((size_t)r->nflows + 1));
    if (!nf) {
        json_decref(o);
        return;
    }
    r->flow = nf;
    memset(r->flow, 0, sizeof *nf * ((size_t)r->nflows + 1));
    json_array_foreach(fl, i, f)
    {
        if (i >= (size_t)r->nflows) break;
        struct rundir_flow *rf = &r->flow[i];
        const char *nm = json_string_value(json_object_get(f, "name"));
        rf->name = strdup(nm ? nm : "");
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
    if (!r->flow && !(r->flow = calloc((size_t)r->nflows + 1, sizeof *r->flow))) {
        rundir_free(r);
        return fail(err, errlen, "out of memory");
    }
    r->ndrop = calloc((size_t)r->nflows + 1, sizeof *r->ndrop);
    r->wsum = calloc((size_t)r->nflows + 1, sizeof *r->wsum);
    if (!r->ndrop || !r->wsum) {
        rundir_free(r);
        return fail(err, errlen, "out of memory");
    }
    for (long i = 0; i < r->nloss; i++) /* one pass, not one per flow */
        if (r->loss[i].flow <= r->nflows)
            r->ndrop[r->loss[i].flow - 1]++, r->wsum[r->loss[i].flow - 1] += r->wl[i];
    load_analysis(r);
    return 0;
}

void rundir_free(struct rundir *r)
{
    if (r->flow)
        for (int k = 0; k < r->nflows; k++)
            free(r->flow[k].name);
    free(r->flow);
    free(r->ndrop);
    free(r->wsum);
    r->ndrop = NULL;
    r->wsum = NULL;
    free(r->loss);
    free(r->w);
    free(r->wl);
    r->flow = NULL;
    r->loss = NULL;
    r->w = NULL;
    r->wl = NULL;
}

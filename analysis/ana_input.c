/* ana_input.c: strict readers for losses.csv and summary.json. Any defect is reported with the
 * file, line and field so that a user can find it; nothing is guessed. */
#include "analysis/ana.h"
#include "analysis/jsonin.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const fixed_cols[] = {"time", "flow", "seqno", "node", "link"};
enum { NFIXED = 5 };

static char *slurp(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
        n += got;
        if (n == cap) {
            char *nb = realloc(buf, 2 * cap + 1);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
    }
    int bad = ferror(fp);
    fclose(fp);
    if (!buf || bad) {
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

/* Splits the line in place at commas; returns the number of fields (at most max). */
static int split(char *line, char **f, int max)
{
    int k = 0;
    f[k++] = line;
    for (char *p = line; *p; p++)
        if (*p == ',') {
            *p = '\0';
            if (k == max) return max + 1;
            f[k++] = p + 1;
        }
    return k;
}

/* The header's fields: NFIXED fixed ones, then "cwnd" (narrow) or w1..wN (wide), any N. */
static int parse_header(char *line, const char *path, int *nflows, char *err, size_t errlen)
{
    size_t commas = 0;
    for (const char *p = line; *p; p++)
        commas += *p == ',';
    if (commas >= (size_t)SYM_MAX_L) {
        snprintf(err, errlen, "%s:1: header: more than %d columns", path, SYM_MAX_L);
        return -1;
    }
    int max = (int)commas + 1;
    char **f = malloc((size_t)(max + 1) * sizeof *f);
    if (!f) {
        snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    int k = split(line, f, max), rc = -1;
    for (int i = 0; i < NFIXED; i++)
        if (i >= k || strcmp(f[i], fixed_cols[i])) {
            snprintf(err, errlen, "%s:1: header: column %d must be '%s' (docs/formats.md)", path,
                     i + 1, fixed_cols[i]);
            goto out;
        }
    if (k == NFIXED + 1 && !strcmp(f[NFIXED], "cwnd")) { /* narrow layout (docs/formats.md) */
        *nflows = 0;                                     /* the largest flow the rows name */
        rc = 0;
        goto out;
    }
    for (int i = NFIXED; i < k; i++) {
        char want[16];
        snprintf(want, sizeof want, "w%d", i - NFIXED + 1);
        if (strcmp(f[i], want)) {
            snprintf(err, errlen, "%s:1: header: column %d must be '%s'", path, i + 1, want);
            goto out;
        }
    }
    if (k == NFIXED) {
        snprintf(err, errlen, "%s:1: header: no window columns w1..wN", path);
        goto out;
    }
    *nflows = k - NFIXED;
    rc = 0;
out:
    free(f);
    return rc;
}

static int num(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*v) ? 0 : -1;
}

static int parse_row(char **f, int k, struct ana_input *in, size_t row, const char *path,
                     size_t line, char *err, size_t errlen)
{
    int narrow = !in->w, N = narrow ? SYM_MAX_L : in->nflows;
    if (k != NFIXED + (narrow ? 1 : N)) {
        snprintf(err, errlen, "%s:%zu: expected %d fields, found %d", path, line,
                 NFIXED + (narrow ? 1 : N), k);
        return -1;
    }
    double t, fl, seq;
    int idx = -1;
    const char *why = "missing or not a valid number";
    if (num(f[0], &t) != 0 || t < 0)
        idx = 0;
    else if (row > 0 && t < in->time[row - 1])
        idx = 0, why = "earlier than the previous row";
    else if (num(f[1], &fl) != 0 || fl != floor(fl) || fl < 1 || fl > N)
        idx = 1, why = "not a flow index 1..N";
    else if (num(f[2], &seq) != 0 || seq != floor(seq) || seq < 0)
        idx = 2;
    else if (!*f[3])
        idx = 3, why = "empty";
    else if (!*f[4])
        idx = 4, why = "empty";
    if (idx >= 0) {
        snprintf(err, errlen, "%s:%zu: field '%s': %s ('%s')", path, line, fixed_cols[idx], why,
                 f[idx]);
        return -1;
    }
    in->time[row] = t;
    in->sym[row] = (uint32_t)(fl - 1);
    if (narrow && fl > in->nflows) in->nflows = (int)fl;
    for (int i = 0; !narrow && i < N; i++) {
        double w;
        if (num(f[NFIXED + i], &w) != 0 || w < 0) {
            snprintf(err, errlen, "%s:%zu: field 'w%d': not a non-negative number ('%s')", path,
                     line, i + 1, f[NFIXED + i]);
            return -1;
        }
        in->w[row * (size_t)N + (size_t)i] = w;
    }
    return 0;
}

int ana_read_losses(const char *path, struct ana_input *in, char *err, size_t errlen)
{
    size_t len;
    char *buf = slurp(path, &len);
    if (!buf) {
        snprintf(err, errlen, "%s: cannot read: %s", path, strerror(errno ? errno : EIO));
        return -1;
    }
    size_t lines = 0;
    for (size_t i = 0; i < len; i++)
        lines += buf[i] == '\n';
    if (len && buf[len - 1] != '\n') lines++;
    int rc = -1;
    char *save = buf, *line, **fields = NULL; /* a row's: NFIXED + N (wide) or + 1 (narrow) */
    size_t lineno = 0, row = 0;
    int width = 0;
    while ((line = strsep(&save, "\n")) != NULL) {
        lineno++;
        size_t l = strlen(line);
        if (l && line[l - 1] == '\r') line[--l] = '\0';
        if (lineno == 1) {
            if (parse_header(line, path, &in->nflows, err, errlen) != 0) goto out;
            /* a row holds 5 + N non-empty fields, so at least 2 (5 + N) bytes: memory stays
             * linear in the file's size whatever the header claims (empty lines are errors) */
            size_t most = len / (2 * (size_t)(NFIXED + in->nflows)) + 1;
            if (lines > most) lines = most;
            in->time = malloc((lines + 1) * sizeof *in->time);
            in->sym = malloc((lines + 1) * sizeof *in->sym);
            width = NFIXED + (in->nflows ? in->nflows : 1);
            fields = malloc((size_t)(width + 1) * sizeof *fields);
            in->w = in->nflows ? malloc((lines + 1) * (size_t)in->nflows * sizeof *in->w) : NULL;
            if (!in->time || !in->sym || !fields || (in->nflows && !in->w)) {
                snprintf(err, errlen, "%s: out of memory", path);
                goto out;
            }
            continue;
        }
        if (!save && l == 0) break; /* the final newline */
        if (row > lines) {
            snprintf(err, errlen, "%s:%zu: more rows than the file can hold", path, lineno);
            goto out;
        }
        int k = split(line, fields, width);
        if (parse_row(fields, k, in, row, path, lineno, err, errlen) != 0) goto out;
        row++;
    }
    if (lineno == 0 || (lineno == 1 && len == 0)) {
        snprintf(err, errlen, "%s:1: empty file (no header)", path);
        goto out;
    }
    in->n = row;
    rc = 0;
out:
    free(fields);
    free(buf);
    return rc;
}

int ana_read_summary(const char *path, struct ana_input *in, char *err, size_t errlen)
{
    int missing;
    json_t *root = jsonin_load(path, &missing, err, errlen);
    if (!root) return missing ? 1 : -1;
    int rc = -1;
    if (!json_is_object(root)) {
        snprintf(err, errlen, "%s:1: not a JSON object", path);
        goto out;
    }
    const char *s = json_string_value(json_object_get(root, "engine"));
    snprintf(in->engine, sizeof in->engine, "%s", s ? s : "");
    s = json_string_value(json_object_get(json_object_get(root, "scenario"), "name"));
    snprintf(in->scenario, sizeof in->scenario, "%s", s ? s : "");
    json_t *ls = json_object_get(root, "loss_surface");
    if (ls && !json_is_null(ls)) {
        json_t *q = json_is_object(ls) ? json_object_get(ls, "Q") : NULL;
        if (!json_is_number(q) || !(json_number_value(q) > 0)) {
            snprintf(err, errlen, "%s: field 'loss_surface.Q': missing or not a positive number",
                     path);
            goto out;
        }
        in->has_Q = 1;
        in->Q = json_number_value(q);
    }
    rc = 0;
out:
    json_decref(root);
    return rc;
}

int ana_read_dir(const char *dir, struct ana_input *in, int *no_summary, char *err, size_t errlen)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/losses.csv", dir);
    if (ana_read_losses(path, in, err, errlen) != 0) return -1;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rc = ana_read_summary(path, in, err, errlen);
    if (rc < 0) return -1;
    *no_summary = rc > 0;
    return 0;
}

size_t ana_input_count_from(const struct ana_input *in, double skip)
{
    size_t used = 0;
    for (size_t i = 0; i < in->n; i++)
        used += in->time[i] >= skip;
    return used;
}

void ana_input_free(struct ana_input *in)
{
    free(in->time);
    free(in->sym);
    free(in->w);
    memset(in, 0, sizeof *in);
}

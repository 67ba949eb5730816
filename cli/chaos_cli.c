/* chaos_cli.c: shared command-line pieces of the chaos commands (chaos_cli.h). */
#include "cli/chaos_cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "core/trace.h"

void cc_init(struct cc_common *o, const char *cmd)
{
    memset(o, 0, sizeof *o);
    o->cmd = cmd;
    o->render = 1;
}

int cc_option(struct cc_common *o, int c, const char *arg)
{
    long n;
    switch (c) {
    case CC_OUT:
        o->out = arg;
        return 1;
    case CC_SET:
    case CC_DURATION:
        if (o->nsets == CC_MAX_SETS) {
            fprintf(stderr, "tcpchaos %s: too many --set (max %d)\n", o->cmd, CC_MAX_SETS);
            return -1;
        }
        if (c == CC_DURATION) {
            snprintf(o->durset, sizeof o->durset, "duration=%s", arg);
            o->sets[o->nsets++] = o->durset;
        } else {
            o->sets[o->nsets++] = arg;
        }
        return 1;
    case CC_WORKERS:
        if (cc_long(o, "workers", arg, 1, 1024, &n) != 0) return -1;
        o->workers = (int)n;
        return 1;
    case CC_NORENDER:
        o->render = 0;
        return 1;
    case CC_MODEL:
        o->model = 1;
        return 1;
    case CC_QUIET:
        o->quiet = 1;
        return 1;
    default:
        return 0;
    }
}

int cc_load(struct cc_common *o, const char *file, struct scenario *sc)
{
    char err[1024];
    if (scenario_load(sc, file, o->sets, o->nsets, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, err);
        return EXIT_BADINPUT;
    }
    return 0;
}

int cc_engine(const struct cc_common *o, const struct scenario *sc, struct chaos_engine *e)
{
    char err[1200];
    int rc = chaos_eng_open(e, sc, o->model, err, sizeof err);
    if (rc == 0) return 0;
    fprintf(stderr, "tcpchaos %s: %s: %s\n", o->cmd, sc->name, err);
    return rc == -1 ? EXIT_BADINPUT : EXIT_FAIL;
}

const char *cc_outdir(struct cc_common *o, const struct scenario *sc, char *buf, size_t len)
{
    if (o->out) return o->out;
    if (mkdir("runs", 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "tcpchaos %s: cannot create runs/: %s\n", o->cmd, strerror(errno));
        return NULL;
    }
    snprintf(buf, len, "runs/%s-%s", sc->name, o->cmd);
    return buf;
}

int cc_double(const struct cc_common *o, const char *opt, const char *s, double lo, double hi,
              double *v)
{
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end || errno || !isfinite(x) || x < lo || x > hi) {
        fprintf(stderr, "tcpchaos %s: --%s: expected a number in [%g, %g], got '%s'\n", o->cmd, opt,
                lo, hi, s);
        return -1;
    }
    *v = x;
    return 0;
}

int cc_long(const struct cc_common *o, const char *opt, const char *s, long lo, long hi, long *v)
{
    char *end;
    errno = 0;
    long x = strtol(s, &end, 10);
    if (end == s || *end || errno || x < lo || x > hi) {
        fprintf(stderr, "tcpchaos %s: --%s: expected an integer in [%ld, %ld], got '%s'\n", o->cmd,
                opt, lo, hi, s);
        return -1;
    }
    *v = x;
    return 0;
}

int cc_time(const struct cc_common *o, const char *opt, const char *s, tc_time *v)
{
    if (tc_parse_time(s, v) != 0 || *v < 0) {
        fprintf(stderr, "tcpchaos %s: --%s: expected a time (e.g. 120, 1.5s, 200ms), got '%s'\n",
                o->cmd, opt, s);
        return -1;
    }
    if (*v > TC_TIME_INPUT_MAX) { /* core/time.h: sums of bounded times cannot overflow */
        fprintf(stderr, "tcpchaos %s: --%s: must be at most %g s (the time limit), got '%s'\n",
                o->cmd, opt, TC_TIME_INPUT_MAX_S, s);
        return -1;
    }
    return 0;
}

int cc_write_losses(const char *path, const struct scenario *sc, const struct chaos_rec *r,
                    size_t from, size_t to)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    struct tracer tr = {.sc = sc, .losses = fp};
    trace_headers(&tr);
    for (size_t i = from; i < to && i < r->n; i++) {
        int d = r->dir[i];
        const struct sc_link *l = &sc->links[d / 2];
        int a = d % 2 ? l->b : l->a, b = d % 2 ? l->a : l->b;
        char link[2 * SC_NAME_MAX + 2];
        snprintf(link, sizeof link, "%s-%s", sc->nodes[a].name, sc->nodes[b].name);
        trace_loss(&tr, r->t[i], r->flow[i], r->seqno[i], sc->nodes[a].name, link,
                   r->w + i * (size_t)r->nflows);
    }
    int bad = tr.failed || ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

void cc_json_num(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, "%.10g", v);
    else
        fputs("null", fp);
}

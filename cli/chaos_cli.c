/* chaos_cli.c: shared command-line pieces of the chaos commands (chaos_cli.h). */
#include "cli/chaos_cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"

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

/* TCPCHAOS_CANCEL_AFTER=N (tests): cancel once N results have arrived, as Ctrl-C would but at
 * a known point, so a test can check that what finished is kept. */
static void count_done(void *ctx, size_t done, size_t total)
{
    (void)total;
    ((struct cc_common *)ctx)->arrived = done;
}
static int cancel_now(void *ctx)
{
    const struct cc_common *o = ctx;
    return o->arrived >= o->cancel_after;
}

void cc_ctl(struct cc_common *o, struct exp_ctl *ctl)
{
    memset(ctl, 0, sizeof *ctl);
    const char *n = getenv("TCPCHAOS_CANCEL_AFTER");
    if (n && *n) {
        o->cancel_after = (size_t)strtoul(n, NULL, 10);
        ctl->progress = count_done;
        ctl->cancel = cancel_now;
        ctl->ctx = o;
    }
    ctl->model = o->model;
    ctl->workers = o->workers;
    ctl->bar = isatty(2) && !o->quiet;
    ctl->signals = 1;
}

int cc_status(const struct cc_common *o, int rc, const char *err)
{
    if (rc == EXP_OK) return 0;
    fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, err);
    return rc == EXP_BADINPUT ? EXIT_BADINPUT : EXIT_FAIL;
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

int cc_out_begin(const struct cc_common *o, const char *dir, struct outdir *od)
{
    return outdir_begin(od, dir) == 0 ? 0 : outdir_report(od, o->cmd);
}

int cc_out_end(const struct cc_common *o, struct outdir *od, int bad, const char *dir,
               const char *notice)
{
    if (bad || outdir_commit(od) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(od, o->cmd);
        if (bad) fprintf(stderr, "tcpchaos %s: writing %s failed\n", o->cmd, dir);
        outdir_abort(od);
        return rc;
    }
    if (notice[0] && o->render) fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, notice);
    return 0;
}

/* chaos_cli_opts.c: the options every chaos command shares, and its checked numbers
 * (chaos_cli.h). */
#include <stdio.h>
#include <string.h>

#include "cli/chaos_cli.h"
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

int cc_double(const struct cc_common *o, const char *opt, const char *s, double lo, double hi,
              double *v)
{
    double x;
    if (cli_double(s, &x) != 0 || x < lo || x > hi) {
        fprintf(stderr, "tcpchaos %s: --%s: expected a number in [%g, %g], got '%s'\n", o->cmd, opt,
                lo, hi, s);
        return -1;
    }
    *v = x;
    return 0;
}

int cc_long(const struct cc_common *o, const char *opt, const char *s, long lo, long hi, long *v)
{
    long x;
    if (cli_long(s, lo, hi, &x) != 0) {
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

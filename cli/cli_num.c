/* cli_num.c: numbers from the command line, checked whole (no trailing text, no overflow, finite);
 * the commands print their own messages. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"

int cli_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end || errno || !isfinite(x)) return -1;
    *v = x;
    return 0;
}

int cli_long(const char *s, long lo, long hi, long *v)
{
    char *end;
    errno = 0;
    long x = strtol(s, &end, 10);
    if (end == s || *end || errno || x < lo || x > hi) return -1;
    *v = x;
    return 0;
}

int cli_int(const char *s, int lo, int hi, int *v)
{
    long x;
    if (cli_long(s, lo, hi, &x) != 0) return -1;
    *v = (int)x;
    return 0;
}

int cli_range(const char *s, double *a, double *b)
{
    char buf[128];
    snprintf(buf, sizeof buf, "%s", s);
    char *colon = strchr(buf, ':');
    if (!colon) return -1;
    *colon = '\0';
    return cli_double(buf, a) || cli_double(colon + 1, b) || !(*a < *b) ? -1 : 0;
}

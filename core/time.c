/* time.c: parsing of user-facing times and rates into integer nanoseconds and bits/s. */
#include "core/time.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

tc_time tc_from_s(double s)
{
    return (tc_time)llround(s * 1e9);
}

/* Number followed by an optional unit; returns -1 on trailing garbage or no digits. */
static int split_number(const char *s, double *v, const char **unit)
{
    char *end;
    while (*s == ' ')
        s++;
    *v = strtod(s, &end);
    if (end == s || !isfinite(*v)) return -1;
    while (*end == ' ')
        end++;
    *unit = end;
    return 0;
}

int tc_parse_time(const char *s, tc_time *out)
{
    double v;
    const char *u;
    if (split_number(s, &v, &u) != 0 || v < 0) return -1;
    double scale;
    if (*u == '\0' || !strcmp(u, "s"))
        scale = 1e9;
    else if (!strcmp(u, "ms"))
        scale = 1e6;
    else if (!strcmp(u, "us"))
        scale = 1e3;
    else if (!strcmp(u, "ns"))
        scale = 1;
    else
        return -1;
    double ns = v * scale;
    /* beyond int64: TC_NEVER, which every caller refuses as past the time limit (time.h) */
    *out = ns > 9.2e18 ? TC_NEVER : (tc_time)llround(ns);
    return 0;
}

int tc_parse_rate(const char *s, int64_t *bps)
{
    double v;
    const char *u;
    if (split_number(s, &v, &u) != 0 || v <= 0) return -1;
    double scale = 1;
    /* ns-2's bw_parse: k/K = 1e3, m/M = 1e6, g/G = 1e9; then 'b', "bps" or nothing. */
    switch (*u) {
    case 'k':
    case 'K':
        scale = 1e3;
        u++;
        break;
    case 'm':
    case 'M':
        scale = 1e6;
        u++;
        break;
    case 'g':
    case 'G':
        scale = 1e9;
        u++;
        break;
    default:
        break;
    }
    /* ns-2's bw_parse: an upper-case B means bytes ("1MB" = 8 Mb/s); b, bps or nothing bits */
    if (!strcmp(u, "B") || !strcmp(u, "Bps"))
        scale *= 8;
    else if (*u && strcmp(u, "b") && strcmp(u, "bps"))
        return -1;
    double r = v * scale;
    if (r < 1 || r > 9.2e18) return -1;
    *bps = (int64_t)llround(r);
    return 0;
}

tc_time tc_txtime(int bytes, int64_t bps)
{
    /* 8 * bytes * 1e9 / bps, rounded to nearest; exact for the paper's rates. */
    __int128 num = (__int128)bytes * 8 * 1000000000;
    return (tc_time)((num + bps / 2) / bps);
}

/* scenario_group.c: flow and link groups (docs/scenarios.md "Groups"). A list entry with a
 * `count` stands for that many entries: in member k (0-based, numbered first + k, `first`
 * defaulting to 1) every '#' in a string becomes the number and every two-element list
 * [a, b] becomes the value spread evenly from a (first member) to b (last member):
 *
 *   { count = 300; name = "f#"; from = "s#"; to = "d#"; start = ["0s", "5s"]; }
 *
 * Times and rates are spread in integer ns and bit/s (floor division), so the values are exact
 * and export-ns2 writes the same numbers. Nothing is allocated per member here: the parser
 * builds one member at a time in a scratch tree and reads it as a plain entry. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "net/scenario_impl.h"

enum rkind { RK_TIME, RK_RATE, RK_NUM };

static enum rkind kind_of(const char *key)
{
    static const char *const times[] = {"start", "stop", "delay", "reverse_delay", NULL};
    for (const char *const *t = times; *t; t++)
        if (!strcmp(*t, key)) return RK_TIME;
    if (!strcmp(key, "rate") || !strcmp(key, "reverse_rate")) return RK_RATE;
    return RK_NUM;
}

int sg_is_group(const config_setting_t *g)
{
    return config_setting_get_member(g, "count") != NULL;
}

/* One end of a range, as an integer (times: ns; rates: bit/s; integers) or a double. */
static int end_value(const config_setting_t *e, enum rkind kind, int64_t *iv, double *dv,
                     int *is_int)
{
    int t = config_setting_type(e);
    *is_int = 1;
    if (kind != RK_NUM && t == CONFIG_TYPE_STRING) {
        const char *v = config_setting_get_string(e);
        return kind == RK_TIME ? tc_parse_time(v, iv) : tc_parse_rate(v, iv);
    }
    if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64) {
        int64_t v = config_setting_get_int64(e);
        if (kind == RK_TIME) {
            if (v < 0 || v > 9200000000LL) return -1;
            v *= TC_S;
        }
        *iv = v;
        *dv = (double)v;
        return 0;
    }
    if (t == CONFIG_TYPE_FLOAT) {
        double v = config_setting_get_float(e);
        if (kind == RK_TIME) {
            if (!(v >= 0 && v <= 9.2e9)) return -1;
            *iv = tc_from_s(v);
            return 0;
        }
        if (kind == RK_RATE) {
            if (!(v >= 1 && v < 9e18)) return -1;
            *iv = (int64_t)(v + 0.5);
            return 0;
        }
        *is_int = 0;
        *dv = v;
        return 0;
    }
    return -1;
}

struct range {
    int is_int;
    int64_t lo, hi;
    double dlo, dhi;
};

static int range_of(struct sc_ctx *c, const config_setting_t *s, const char *field, struct range *r)
{
    if (config_setting_length(s) != 2)
        return sc_fail(c, s, field, "a range is [first, last] (two values), got %d",
                       config_setting_length(s));
    enum rkind kind = kind_of(config_setting_name(s));
    int i0, i1;
    if (end_value(config_setting_get_elem(s, 0), kind, &r->lo, &r->dlo, &i0) ||
        end_value(config_setting_get_elem(s, 1), kind, &r->hi, &r->dhi, &i1))
        return sc_fail(c, s, field, "range ends must be %s",
                       kind == RK_TIME   ? "times (seconds, or strings like \"10ms\")"
                       : kind == RK_RATE ? "rates (bits/s, or strings like \"10Mb\")"
                                         : "numbers");
    r->is_int = i0 && i1;
    if (!r->is_int) {
        if (i0) r->dlo = (double)r->lo;
        if (i1) r->dhi = (double)r->hi;
    }
    if (r->is_int ? r->lo > r->hi : !(r->dlo <= r->dhi))
        return sc_fail(c, s, field, "empty range (the first value is above the last)");
    return 0;
}

/* Check every range below g (recursing into tcp = {...}). */
static int check_ranges(struct sc_ctx *c, const config_setting_t *g, const char *where)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        char f[400];
        snprintf(f, sizeof f, "%s.%s", where, config_setting_name(s));
        struct range r;
        if (config_setting_is_group(s)) {
            if (check_ranges(c, s, f)) return -1;
        } else if (config_setting_is_aggregate(s) && range_of(c, s, f, &r)) {
            return -1;
        }
    }
    return 0;
}

static int has_hash(const config_setting_t *g, const char *key)
{
    const char *v;
    return config_setting_lookup_string(g, key, &v) && strchr(v, '#');
}

long sg_count(struct sc_ctx *c, const config_setting_t *g, const char *where)
{
    char f[400];
    const config_setting_t *s = config_setting_get_member(g, "count");
    snprintf(f, sizeof f, "%s.count", where);
    int t = config_setting_type(s);
    if (t != CONFIG_TYPE_INT && t != CONFIG_TYPE_INT64)
        return sc_fail(c, s, f, "must be an integer (the number of members)");
    long long n = config_setting_get_int64(s);
    if (n <= 0) return sc_fail(c, s, f, "must be at least 1, got %lld", n);
    if (n > 0x3fffffff) return sc_fail(c, s, f, "must be below 2^30, got %lld", n);
    const config_setting_t *fs = config_setting_get_member(g, "first");
    if (fs) {
        snprintf(f, sizeof f, "%s.first", where);
        t = config_setting_type(fs);
        if ((t != CONFIG_TYPE_INT && t != CONFIG_TYPE_INT64) || config_setting_get_int64(fs) < 0 ||
            config_setting_get_int64(fs) > 0x3fffffff)
            return sc_fail(c, fs, f, "must be an integer in 0..2^30 (the first member's number)");
    }
    if (check_ranges(c, g, where)) return -1;
    /* members that would all have the same name */
    int links = config_setting_get_member(g, "rate") || config_setting_get_member(g, "delay");
    if (n > 1 && links && !has_hash(g, "from") && !has_hash(g, "to")) {
        snprintf(f, sizeof f, "%s.from", where);
        return sc_fail(c, g, f,
                       "name collision: all %lld members would link the same nodes (put '#' in "
                       "from or to)",
                       n);
    }
    if (n > 1 && !links && config_setting_get_member(g, "name") && !has_hash(g, "name")) {
        snprintf(f, sizeof f, "%s.name", where);
        return sc_fail(c, config_setting_get_member(g, "name"), f,
                       "name collision: all %lld members would be named the same (put '#' in it, "
                       "e.g. \"f#\")",
                       n);
    }
    return n;
}

/* "#" is the member number k; "#%N" cycles through 1..N (((k - 1) mod N) + 1), for many flows
 * sharing a few hosts. */
static int put_string(const char *v, long num, config_setting_t *out)
{
    size_t n = strlen(v), k = 0;
    for (const char *p = v; *p; p++)
        k += *p == '#';
    char *buf = malloc(n + 24 * k + 1), *q = buf;
    if (!buf) return -1;
    for (const char *p = v; *p; p++) {
        if (*p != '#') {
            *q++ = *p;
            continue;
        }
        long m = num;
        if (p[1] == '%' && p[2] >= '1' && p[2] <= '9') {
            char *end;
            long mod = strtol(p + 2, &end, 10);
            m = (num - 1) % mod + 1;
            p = end - 1;
        }
        q += sprintf(q, "%ld", m);
    }
    *q = '\0';
    int rc = config_setting_set_string(out, buf) ? 0 : -1;
    free(buf);
    return rc;
}

static int copy_member(struct sc_ctx *c, const config_setting_t *g, const char *where, long k,
                       long n, long num, config_setting_t *out)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *key = config_setting_name(s);
        if (config_setting_parent(g) && config_setting_is_list(config_setting_parent(g)) &&
            (!strcmp(key, "count") || !strcmp(key, "first")))
            continue; /* the group's own keys (only at its top level) */
        /* its field name, formatted only where it is passed on or reported */
        char f[400];
        int t = config_setting_type(s);
        config_setting_t *o = NULL;
        if (config_setting_is_group(s)) {
            snprintf(f, sizeof f, "%s.%s", where, key);
            o = config_setting_add(out, key, CONFIG_TYPE_GROUP);
            if (!o || copy_member(c, s, f, k, n, num, o)) return o ? -1 : sc_fail(c, s, f, "?");
            continue;
        }
        if (config_setting_is_aggregate(s)) {
            struct range r;
            snprintf(f, sizeof f, "%s.%s", where, key);
            if (range_of(c, s, f, &r)) return -1;
            enum rkind kind = kind_of(key);
            if (r.is_int) {
                /* lo + (hi - lo) * k / (n - 1), exactly, in integers */
                __int128 v = r.lo;
                if (n > 1) v += (__int128)(r.hi - r.lo) * k / (n - 1);
                char buf[32];
                if (kind == RK_TIME) {
                    snprintf(buf, sizeof buf, "%lldns", (long long)v);
                    o = config_setting_add(out, key, CONFIG_TYPE_STRING);
                    if (o && !config_setting_set_string(o, buf)) o = NULL;
                } else {
                    o = config_setting_add(out, key, CONFIG_TYPE_INT64);
                    if (o && !config_setting_set_int64(o, (long long)v)) o = NULL;
                }
            } else {
                double v = n > 1 ? r.dlo + (r.dhi - r.dlo) * (double)k / (double)(n - 1) : r.dlo;
                o = config_setting_add(out, key, CONFIG_TYPE_FLOAT);
                if (o && !config_setting_set_float(o, v)) o = NULL;
            }
        } else {
            o = config_setting_add(out, key, t == CONFIG_TYPE_INT ? CONFIG_TYPE_INT64 : t);
            int ok = o != NULL;
            switch (t) {
            case CONFIG_TYPE_STRING:
                ok = ok && put_string(config_setting_get_string(s), num, o) == 0;
                break;
            case CONFIG_TYPE_INT:
            case CONFIG_TYPE_INT64:
                ok = ok && config_setting_set_int64(o, config_setting_get_int64(s));
                break;
            case CONFIG_TYPE_FLOAT:
                ok = ok && config_setting_set_float(o, config_setting_get_float(s));
                break;
            case CONFIG_TYPE_BOOL:
                ok = ok && config_setting_set_bool(o, config_setting_get_bool(s));
                break;
            default:
                ok = 0;
            }
            if (!ok) o = NULL;
        }
        if (!o) {
            snprintf(f, sizeof f, "%s.%s", where, key);
            return sc_fail(c, s, f, "cannot expand this value");
        }
    }
    return 0;
}

int sg_member(struct sc_ctx *c, const config_setting_t *g, const char *where, long k, long n,
              config_setting_t *out)
{
    long first = 1;
    const config_setting_t *fs = config_setting_get_member(g, "first");
    if (fs) first = (long)config_setting_get_int64(fs);
    return copy_member(c, g, where, k, n, first + k, out);
}

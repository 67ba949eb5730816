/* trace.c: the ns-2 trace reader (see trace.h for the line kinds). */
#include "ns2/trace.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

void ns2_trace_init(struct ns2_trace *t)
{
    memset(t, 0, sizeof *t);
    t->duration = -1;
}

void ns2_trace_free(struct ns2_trace *t)
{
    for (int k = 0; k < t->cap_nodes; k++)
        free(t->node[k]);
    for (int k = 0; k < t->cap_flows; k++)
        free(t->flow[k]);
    free(t->node);
    free(t->flow);
    free(t->pkt_size);
    free(t->addr);
    free(t->port);
    free(t->start);
    free(t->syn);
    free(t->fin);
    free(t->drops);
    free(t->w);
    free(t->wm);
    free(t->wl);
    free(t->cw);
    ns2_trace_init(t);
}

#define GROW_ARRAY(a, n, cap)                                                                      \
    do {                                                                                           \
        void *q_ = realloc((a), sizeof *(a) * (size_t)(n));                                        \
        if (!q_) return -1;                                                                        \
        (a) = q_;                                                                                  \
        memset((a) + (cap), 0, sizeof *(a) * (size_t)((n) - (cap)));                               \
    } while (0)

/* Room for flows 1..k (per-flow arrays, new entries at their defaults). */
static int fit_flows(struct ns2_trace *t, long k)
{
    if (k <= t->cap_flows) return 0;
    long n = t->cap_flows ? 2L * t->cap_flows : 16;
    while (n < k)
        n *= 2;
    if (n > 0x3fffffff) return -1;
    GROW_ARRAY(t->flow, n, t->cap_flows);
    GROW_ARRAY(t->pkt_size, n, t->cap_flows);
    GROW_ARRAY(t->addr, n, t->cap_flows);
    GROW_ARRAY(t->port, n, t->cap_flows);
    GROW_ARRAY(t->start, n, t->cap_flows);
    GROW_ARRAY(t->syn, n, t->cap_flows);
    GROW_ARRAY(t->fin, n, t->cap_flows);
    for (long i = t->cap_flows; i < n; i++)
        t->addr[i] = t->port[i] = -1, t->syn[i] = 1;
    t->cap_flows = (int)n;
    return 0;
}

int ns2_trace_fit_flows(struct ns2_trace *t, int n)
{
    if (fit_flows(t, n)) return -1;
    if (n > t->nflows) t->nflows = n;
    return 0;
}

static int fit_nodes(struct ns2_trace *t, long k)
{
    if (k < t->cap_nodes) return 0;
    long n = t->cap_nodes ? 2L * t->cap_nodes : 16;
    while (n <= k)
        n *= 2;
    if (n > 0x3fffffff) return -1;
    GROW_ARRAY(t->node, n, t->cap_nodes);
    t->cap_nodes = (int)n;
    return 0;
}

static int grow(void **p, long *cap, long need, size_t size)
{
    if (need <= *cap) return 0;
    long n = *cap ? *cap * 2 : 1024;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, (size_t)n * size);
    if (!q) return -1;
    *p = q;
    *cap = n;
    return 0;
}

struct rd {
    const char *fname;
    long line;
    char *err;
    int errlen;
};

static int bad(const struct rd *r, const char *field, const char *fmt, ...)
{
    char what[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(r->err, (size_t)r->errlen, "%s:%ld: %s: %s", r->fname, r->line, field, what);
    return -1;
}

static int num(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return (end == s || *end || errno || !isfinite(*v)) ? -1 : 0;
}

static int inum(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return (end == s || *end || errno) ? -1 : 0;
}

/* "node.port" */
static int addr_port(const char *s, long *node, long *port)
{
    char buf[64];
    if (strlen(s) >= sizeof buf) return -1;
    snprintf(buf, sizeof buf, "%s", s);
    char *dot = strchr(buf, '.');
    if (!dot) return -1;
    *dot = '\0';
    return inum(buf, node) || inum(dot + 1, port) ? -1 : 0;
}

static int flow_ok(struct ns2_trace *t, const struct rd *r, long k, const char *field)
{
    if (k < 1 || k > 0x3fffffff) return bad(r, field, "flow %ld out of 1..2^30", k);
    if (fit_flows(t, k)) return bad(r, field, "out of memory for flow %ld", k);
    if (k > t->nflows) t->nflows = (int)k;
    return 0;
}

/* EVENT TIME FROM TO TYPE SIZE FLAGS FID SRC DST SEQNO UID */
static int queue_line(struct ns2_trace *t, const struct rd *r, char **f, int n)
{
    if (n != 12) return bad(r, "queue event", "%d fields, expected 12", n);
    double tm;
    long from, to, size, fid, sa, sp, da, dp, seq, uid;
    if (num(f[1], &tm) || tm < 0) return bad(r, "time", "'%s' is not a time", f[1]);
    if (inum(f[2], &from) || inum(f[3], &to) || from < 0 || to < 0 || from > 0x3fffffff ||
        to > 0x3fffffff)
        return bad(r, "from/to", "'%s %s' are not node ids", f[2], f[3]);
    if (inum(f[5], &size) || size < 0) return bad(r, "size", "'%s' is not a size", f[5]);
    if (inum(f[7], &fid)) return bad(r, "fid", "'%s' is not an integer", f[7]);
    if (addr_port(f[8], &sa, &sp) || addr_port(f[9], &da, &dp))
        return bad(r, "src/dst", "'%s' '%s' are not node.port", f[8], f[9]);
    if (inum(f[10], &seq)) return bad(r, "seqno", "'%s' is not an integer", f[10]);
    if (inum(f[11], &uid)) return bad(r, "uid", "'%s' is not an integer", f[11]);
    if (tm > t->end_time) t->end_time = tm;
    if (flow_ok(t, r, fid, "fid")) return -1;
    if (!strcmp(f[4], "tcp") && t->addr[fid - 1] < 0) /* learn the sender of a plain trace */
        t->addr[fid - 1] = (int)sa, t->port[fid - 1] = (int)sp;
    for (long node = from > to ? from : to; node >= t->nnodes; t->nnodes++)
        ;
    if (f[0][0] != 'd') return 0;
    if (grow((void **)&t->drops, &t->cap_drops, t->ndrops + 1, sizeof *t->drops))
        return bad(r, "memory", "out of memory");
    struct ns2_drop *d = &t->drops[t->ndrops++];
    memset(d, 0, sizeof *d);
    d->time = tm, d->flow = (int)fid, d->seqno = (int)seq, d->from = (int)from, d->to = (int)to;
    d->is_data = !strcmp(f[4], "tcp");
    d->cw_mark = t->ncw;
    return 0;
}

/* TIME SADDR SPORT DADDR DPORT NAME VALUE */
static int var_line(struct ns2_trace *t, const struct rd *r, char **f, int n)
{
    if (n != 7) return bad(r, "variable trace", "%d fields, expected 7", n);
    double tm, v;
    long sa, sp, x;
    if (num(f[0], &tm) || tm < 0) return bad(r, "time", "'%s' is not a time", f[0]);
    if (inum(f[1], &sa) || inum(f[2], &sp) || inum(f[3], &x) || inum(f[4], &x))
        return bad(r, "address", "'%s %s %s %s' are not integers", f[1], f[2], f[3], f[4]);
    int is_cwnd = !strcmp(f[5], "cwnd_"), is_ss = !strcmp(f[5], "ssthresh_");
    if (!is_cwnd && !is_ss) return 0;
    if (num(f[6], &v)) return bad(r, f[5], "'%s' is not a number", f[6]);
    /* ns-2's ssthresh_ is an int (found by tests/fuzz: 1e300 made the conversion undefined) */
    if (is_ss && !(v >= INT_MIN && v <= INT_MAX)) return bad(r, f[5], "'%s' is not an int", f[6]);
    if (sa < INT_MIN || sa > INT_MAX || sp < INT_MIN || sp > INT_MAX)
        return bad(r, "address", "'%s %s' out of range", f[1], f[2]);
    if (grow((void **)&t->cw, &t->cap_cw, t->ncw + 1, sizeof *t->cw))
        return bad(r, "memory", "out of memory");
    struct ns2_cwnd *c = &t->cw[t->ncw++];
    c->time = tm, c->flow = 0, c->file = t->nfiles, c->saddr = (int)sa, c->sport = (int)sp;
    c->cwnd = is_cwnd ? v : NAN;
    c->ssthresh = is_ss ? (int)v : -1;
    if (tm > t->end_time) t->end_time = tm;
    return 0;
}

static int tc_line(struct ns2_trace *t, const struct rd *r, char **f, int n)
{
    long k, a, p;
    double v;
    if (!strcmp(f[0], "tcpchaos-meta")) {
        if (n != 7 || num(f[4], &v) || inum(f[6], &k)) return bad(r, "tcpchaos-meta", "malformed");
        snprintf(t->scenario, sizeof t->scenario, "%s", f[2]);
        t->duration = v;
        return flow_ok(t, r, k, "flows");
    }
    if (!strcmp(f[0], "tcpchaos-node")) {
        if (n != 3 || inum(f[1], &k) || k < 0 || k > 0x3fffffff)
            return bad(r, "tcpchaos-node", "malformed");
        if (fit_nodes(t, k)) return bad(r, "tcpchaos-node", "out of memory");
        free(t->node[k]);
        if (!(t->node[k] = strdup(f[2]))) return bad(r, "tcpchaos-node", "out of memory");
        if (k >= t->nnodes) t->nnodes = (int)k + 1;
        return 0;
    }
    if (!strcmp(f[0], "tcpchaos-flow")) {
        long size, syn = 1;
        double start = 0;
        if ((n != 6 && n != 8) || inum(f[1], &k) || inum(f[3], &size) || inum(f[4], &a) ||
            inum(f[5], &p) || (n == 8 && (num(f[6], &start) || inum(f[7], &syn))))
            return bad(r, "tcpchaos-flow", "malformed");
        if (flow_ok(t, r, k, "flow")) return -1;
        t->start[k - 1] = start, t->syn[k - 1] = (int)syn;
        free(t->flow[k - 1]);
        if (!(t->flow[k - 1] = strdup(f[2]))) return bad(r, "tcpchaos-flow", "out of memory");
        t->pkt_size[k - 1] = (int)size, t->addr[k - 1] = (int)a, t->port[k - 1] = (int)p;
        return 0;
    }
    if (!strcmp(f[0], "tcpchaos-w1")) { /* TIME CWND: the losing flow's window only */
        if (t->ndrops == 0 || t->drops[t->ndrops - 1].w_n)
            return bad(r, "tcpchaos-w1", "not right after a drop line");
        struct ns2_drop *d = &t->drops[t->ndrops - 1];
        if (n != 3 || num(f[1], &v) || fabs(v - d->time) > 0.5e-6 + 1e-9)
            return bad(r, "tcpchaos-w1", "time does not match the drop line's");
        if (grow((void **)&t->w, &t->cap_w, t->nw + 1, sizeof *t->w))
            return bad(r, "memory", "out of memory");
        d->time = v, d->w_off = t->nw, d->w_n = -1;
        if (num(f[2], &t->w[t->nw++]))
            return bad(r, "tcpchaos-w1", "window '%s' is not a number", f[2]);
        t->w_loser = 1;
        return 0;
    }
    if (!strcmp(f[0], "tcpchaos-w")) {
        if (t->ndrops == 0 || t->drops[t->ndrops - 1].w_n)
            return bad(r, "tcpchaos-w", "not right after a drop line");
        struct ns2_drop *d = &t->drops[t->ndrops - 1];
        if (n < 3 || num(f[1], &v) || fabs(v - d->time) > 0.5e-6 + 1e-9)
            return bad(r, "tcpchaos-w", "time does not match the drop line's");
        if (grow((void **)&t->w, &t->cap_w, t->nw + n - 2, sizeof *t->w))
            return bad(r, "memory", "out of memory");
        d->time = v, d->w_off = t->nw, d->w_n = n - 2;
        for (int i = 2; i < n; i++)
            if (num(f[i], &t->w[t->nw++]))
                return bad(r, "tcpchaos-w", "window '%s' is not a number", f[i]);
        return 0;
    }
    if (!strcmp(f[0], "tcpchaos-f")) {
        if (n != 12 || inum(f[1], &k) || flow_ok(t, r, k, "flow"))
            return bad(r, "tcpchaos-f", "malformed");
        struct ns2_final *fi = &t->fin[k - 1];
        long *dst[] = {&fi->ack, &fi->ndatapack, &fi->nrexmitpack, &fi->nrexmit, &fi->ndatabytes};
        static const char *key[] = {"ack_", "ndatapack_", "nrexmitpack_", "nrexmit_",
                                    "ndatabytes_"};
        for (int i = 0; i < 5; i++)
            if (strcmp(f[2 + 2 * i], key[i]) || inum(f[3 + 2 * i], dst[i]))
                return bad(r, "tcpchaos-f", "expected '%s N'", key[i]);
        fi->have = 1;
        return 0;
    }
    if (!strcmp(f[0], "tcpchaos-end")) {
        if (n != 2 || num(f[1], &v)) return bad(r, "tcpchaos-end", "malformed");
        if (t->duration < 0) t->duration = v;
        return 0;
    }
    return bad(r, "line", "unknown tcpchaos line '%s'", f[0]);
}

int ns2_trace_read(struct ns2_trace *t, FILE *fp, const char *fname, char *err, int errlen)
{
    struct rd r = {fname, 0, err, errlen};
    /* lines have no fixed length: a tcpchaos-w line holds every flow's window */
    char *buf = NULL, **f = NULL;
    size_t cap = 0, fcap = 0;
    int rc = 0;
    while (rc == 0 && getline(&buf, &cap, fp) >= 0) {
        r.line++;
        char *save = NULL;
        size_t n = 0;
        for (char *tok = strtok_r(buf, " \t\r\n", &save); tok;
             tok = strtok_r(NULL, " \t\r\n", &save)) {
            if (n == fcap) {
                size_t nc = fcap ? 2 * fcap : 64;
                char **q = realloc(f, nc * sizeof *f);
                if (!q) {
                    rc = bad(&r, "line", "out of memory");
                    break;
                }
                f = q, fcap = nc;
            }
            f[n++] = tok;
        }
        if (rc) break;
        if (n > 0x3fffffff) {
            rc = bad(&r, "line", "too many fields");
            break;
        }
        if (n == 0) continue;
        if (!strncmp(f[0], "tcpchaos-", 9))
            rc = tc_line(t, &r, f, (int)n);
        else if (strlen(f[0]) == 1 && strchr("+-rdh", f[0][0]))
            rc = queue_line(t, &r, f, (int)n);
        else if (n == 7)
            rc = var_line(t, &r, f, (int)n);
        else
            rc = bad(&r, "line", "not an ns-2 queue, variable or tcpchaos line");
    }
    free(buf);
    free(f);
    if (rc == 0 && ferror(fp)) rc = bad(&r, "read", "%s", strerror(errno));
    t->nfiles++;
    return rc;
}

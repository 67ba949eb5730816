/* trace.c: CSV and ns-2-format writers. Numbers are printed so that they read back exactly:
 * times from integer ns with 9 decimals, windows with %.17g. */
#include "engine/trace.h"

#include "engine/numfmt.h"

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The digits of v, backwards from end; returns the first. */
static char *put_u64(char *end, uint64_t v)
{
    do
        *--end = (char)('0' + v % 10);
    while (v /= 10);
    return end;
}

/* v in decimal into buf (room for 20 characters); its length. */
static size_t fmt_i64(char *buf, int64_t v)
{
    char tmp[24], *end = tmp + sizeof tmp, *p = put_u64(end, v < 0 ? 0 - (uint64_t)v : (uint64_t)v);
    if (v < 0) *--p = '-';
    memcpy(buf, p, (size_t)(end - p));
    return (size_t)(end - p);
}

/* printf's %.17g, which reads back exactly. A whole number below 10^15 prints as its digits
 * under %.17g (no exponent below 10^17, no point, no trailing zeros), and most windows at a
 * loss are whole; the others are engine/numfmt.c's, the same bytes without printf. */
static size_t fmt_g17(char *buf, size_t len, double v)
{
    if (v >= 0 && v < 1e15 && !signbit(v) && v == (double)(int64_t)v)
        return fmt_i64(buf, (int64_t)v);
    return numfmt_g(buf, len, v, 17);
}

/* Integer ns as seconds with 9 decimals ("%" PRId64 ".%09" PRId64); its length. */
static size_t fmt_time(char *buf, size_t len, tc_time t)
{
    if (t < 0) {
        int n = snprintf(buf, len, "%" PRId64 ".%09" PRId64, t / TC_S, t % TC_S);
        return n < 0 ? 0 : (size_t)n;
    }
    size_t n = fmt_i64(buf, t / TC_S);
    char frac[9];
    int64_t r = t % TC_S;
    for (int i = 8; i >= 0; i--, r /= 10)
        frac[i] = (char)('0' + r % 10);
    buf[n++] = '.';
    memcpy(buf + n, frac, 9);
    return n + 9;
}

static void put_time(FILE *fp, tc_time t)
{
    char buf[48];
    fwrite(buf, 1, fmt_time(buf, sizeof buf, t), fp);
}

/* ",%.17g" of v */
static void put_g17(FILE *fp, double v)
{
    char buf[40];
    buf[0] = ',';
    fwrite(buf, 1, 1 + fmt_g17(buf + 1, sizeof buf - 1, v), fp);
}

void trace_headers(struct tracer *tr)
{
    tr->wide = trace_wide(tr->sc->nflows, tr->sc->windows);
    fputs("time,flow,seqno,node,link", tr->losses);
    if (tr->wide)
        for (int f = 0; f < tr->sc->nflows; f++)
            fprintf(tr->losses, ",w%d", f + 1);
    else
        fputs(",cwnd", tr->losses);
    fputc('\n', tr->losses);
    if (tr->cwnd && !tr->cwnd_grid) fputs("time,flow,cwnd,ssthresh\n", tr->cwnd);
    if (tr->cwnd && tr->cwnd_grid) {
        fputs("time", tr->cwnd);
        for (int f = 0; f < tr->sc->nflows; f++)
            fprintf(tr->cwnd, ",w%d", f + 1);
        fputc('\n', tr->cwnd);
    }
}

/* A row; w is every window (wide) or NULL, then cwnd is the loser's. */
static void put_loss(struct tracer *tr, tc_time t, int flow, long seqno, const char *from,
                     const char *to, const double *w, double cwnd)
{
    FILE *fp = tr->losses;
    char buf[512];
    size_t n = fmt_time(buf, sizeof buf, t);
    buf[n++] = ',';
    n += fmt_i64(buf + n, flow + 1);
    buf[n++] = ',';
    n += fmt_i64(buf + n, seqno);
    buf[n++] = ',';
    size_t lf = strlen(from), lt = strlen(to), nw = w ? (size_t)tr->sc->nflows : 1;
    if (n + 2 * lf + lt + 3 + 40 * nw < sizeof buf) { /* the whole row, one fwrite */
        memcpy(buf + n, from, lf);
        n += lf;
        buf[n++] = ',';
        memcpy(buf + n, from, lf);
        n += lf;
        buf[n++] = '-';
        memcpy(buf + n, to, lt);
        n += lt;
        for (size_t f = 0; f < nw; f++) {
            buf[n++] = ',';
            n += fmt_g17(buf + n, 39, w ? w[f] : cwnd);
        }
        buf[n++] = '\n';
        if (fwrite(buf, 1, n, fp) != n) tr->failed = 1;
        tr->nlosses++;
        return;
    }
    fwrite(buf, 1, n, fp);
    fputs(from, fp);
    fputc(',', fp);
    fputs(from, fp);
    fputc('-', fp);
    fputs(to, fp);
    if (w)
        for (int f = 0; f < tr->sc->nflows; f++)
            put_g17(fp, w[f]);
    else
        put_g17(fp, cwnd);
    if (fputc('\n', fp) == EOF) tr->failed = 1;
    tr->nlosses++;
}

void trace_loss(struct tracer *tr, tc_time t, int flow, long seqno, const char *from,
                const char *to, const double *w)
{
    put_loss(tr, t, flow, seqno, from, to, tr->wide ? w : NULL, w[flow]);
}

void trace_cwnd_change(struct tracer *tr, tc_time t, int flow, double cwnd, int ssthresh)
{
    put_time(tr->cwnd, t);
    fprintf(tr->cwnd, ",%d", flow + 1);
    put_g17(tr->cwnd, cwnd);
    fprintf(tr->cwnd, ",%d\n", ssthresh);
}

void trace_cwnd_sample(struct tracer *tr, tc_time t, const double *w)
{
    put_time(tr->cwnd, t);
    for (int f = 0; f < tr->sc->nflows; f++)
        put_g17(tr->cwnd, w[f]);
    fputc('\n', tr->cwnd);
}

static void windows(const struct sim *s, double *w)
{
    for (int f = 0; f < s->nflows; f++)
        w[f] = sim_cwnd(s, f);
}

static void on_drop(void *ctx, const struct sim *s, int d, const struct packet *p)
{
    struct tracer *tr = ctx;
    if (p->type != PKT_DATA) return; /* ACK drops are counted per queue, but are not loss events */
    const struct linkdir *l = &s->dirs[d];
    if (tr->wide) windows(s, tr->w); /* only then: a narrow row costs the same at any size */
    put_loss(tr, s->now, p->flow, p->seqno, tr->sc->nodes[l->from].name, tr->sc->nodes[l->to].name,
             tr->wide ? tr->w : NULL, sim_cwnd(s, p->flow));
}

static void on_cwnd(void *ctx, const struct sim *s, int f)
{
    struct tracer *tr = ctx;
    trace_cwnd_change(tr, s->now, f, sim_cwnd(s, f), sim_ssthresh(s, f));
}

static void on_sample(void *ctx, const struct sim *s)
{
    struct tracer *tr = ctx;
    windows(s, tr->w);
    trace_cwnd_sample(tr, s->now, tr->w);
}

/* ns-2 Trace::format, deliberately the same bytes: "op time from to type size flags fid
 * src.port dst.port seqno uid", the time (ns-2's double clock, which we carry alongside the
 * integer one) rounded to the microsecond (BaseTrace::round) and printed %.15g. Ports are numbered
 * per node in attach order, sender then sink for each flow in turn, as `tcpchaos export-ns2`
 * attaches them; fid is the 1-based flow. */
static void on_queue(void *ctx, const struct sim *s, char what, int d, const struct packet *p)
{
    struct tracer *tr = ctx;
    const struct linkdir *l = &s->dirs[d];
    int data = p->type == PKT_DATA;
    int sport = data ? tr->sport[p->flow] : tr->dport[p->flow];
    int dport = data ? tr->dport[p->flow] : tr->sport[p->flow];
    double t = floor(s->now_clk * 1e6 + 0.5) / 1e6; /* ns-2 prints its own clock */
    const char *flags = (p->flags & PKT_F_CONG_ACTION) ? "---A---" : "-------";
    fprintf(tr->ns2, "%c %.15g %d %d %s %d %s %d %d.%d %d.%d %d %" PRId64 "\n", what, t, l->from,
            l->to, data ? "tcp" : "ack", p->size, flags, p->flow + 1, p->src, sport, p->dst, dport,
            p->seqno, p->uid);
}

int trace_attach(struct tracer *tr, struct sim *s)
{
    size_t n = (size_t)tr->sc->nflows + 1;
    int *nagents = calloc((size_t)tr->sc->nnodes + 1, sizeof *nagents);
    tr->sport = calloc(n, sizeof *tr->sport);
    tr->dport = calloc(n, sizeof *tr->dport);
    tr->w = calloc(n, sizeof *tr->w);
    if (!nagents || !tr->sport || !tr->dport || !tr->w) {
        free(nagents);
        trace_release(tr);
        return -1;
    }
    for (int f = 0; f < tr->sc->nflows; f++) {
        tr->sport[f] = nagents[tr->sc->flows[f].src]++;
        tr->dport[f] = nagents[tr->sc->flows[f].dst]++;
    }
    free(nagents);
    s->hooks.ctx = tr;
    s->hooks.drop = on_drop;
    s->hooks.cwnd = (tr->cwnd && !tr->cwnd_grid) ? on_cwnd : NULL;
    s->hooks.sample = (tr->cwnd && tr->cwnd_grid) ? on_sample : NULL;
    s->hooks.queue = tr->ns2 ? on_queue : NULL;
    return 0;
}

void trace_release(struct tracer *tr)
{
    free(tr->sport);
    free(tr->dport);
    free(tr->w);
    tr->sport = tr->dport = NULL;
    tr->w = NULL;
}

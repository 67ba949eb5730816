/* trace.c: CSV and ns-2-format writers. Numbers are printed so that they read back exactly:
 * times from integer ns with 9 decimals, windows with %.17g (engine/numfmt.h). */
#include "engine/trace.h"

#include "engine/numfmt.h"

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void put_time(FILE *fp, tc_time t)
{
    char buf[32];
    fwrite(buf, 1, fmt_time(buf, t), fp);
}

/* ",%.17g" of v */
static void put_g17(FILE *fp, double v)
{
    char buf[FMT_G17_MAX + 1];
    buf[0] = ',';
    fwrite(buf, 1, 1 + fmt_g17(buf + 1, v), fp);
}

/* A row is built in a buffer and written with one fwrite (each stdio call costs about as much
 * as formatting a number); row_put flushes it first when it is full. */
struct row {
    FILE *fp;
    size_t n;
    char buf[1024];
};
static void row_flush(struct row *r)
{
    fwrite(r->buf, 1, r->n, r->fp);
    r->n = 0;
}
static void row_put(struct row *r, const char *s, size_t len)
{
    if (r->n + len > sizeof r->buf) row_flush(r);
    if (len > sizeof r->buf) {
        fwrite(s, 1, len, r->fp);
        return;
    }
    memcpy(r->buf + r->n, s, len);
    r->n += len;
}
static void row_g17(struct row *r, double v)
{
    if (r->n + 1 + FMT_G17_MAX > sizeof r->buf) row_flush(r);
    r->buf[r->n++] = ',';
    r->n += fmt_g17(r->buf + r->n, v);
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
    struct row r;
    r.fp = tr->losses;
    r.n = fmt_time(r.buf, t);
    r.buf[r.n++] = ',';
    r.n += fmt_i64(r.buf + r.n, flow + 1);
    r.buf[r.n++] = ',';
    r.n += fmt_i64(r.buf + r.n, seqno);
    r.buf[r.n++] = ',';
    size_t lf = strlen(from);
    row_put(&r, from, lf);
    row_put(&r, ",", 1);
    row_put(&r, from, lf);
    row_put(&r, "-", 1);
    row_put(&r, to, strlen(to));
    if (w)
        for (int f = 0; f < tr->sc->nflows; f++)
            row_g17(&r, w[f]);
    else
        row_g17(&r, cwnd);
    row_put(&r, "\n", 1);
    row_flush(&r);
    if (ferror(tr->losses)) tr->failed = 1;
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

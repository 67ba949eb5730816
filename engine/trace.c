/* trace.c: CSV and ns-2-format writers. Numbers are printed so that they read back exactly:
 * times from integer ns with 9 decimals, windows with %.17g. */
#include "engine/trace.h"

#include <inttypes.h>
#include <math.h>
#include <string.h>

static void put_time(FILE *fp, tc_time t)
{
    fprintf(fp, "%" PRId64 ".%09" PRId64, t / TC_S, t % TC_S);
}

void trace_headers(struct tracer *tr)
{
    fputs("time,flow,seqno,node,link", tr->losses);
    for (int f = 0; f < tr->sc->nflows; f++)
        fprintf(tr->losses, ",w%d", f + 1);
    fputc('\n', tr->losses);
    if (tr->cwnd && !tr->cwnd_grid) fputs("time,flow,cwnd,ssthresh\n", tr->cwnd);
    if (tr->cwnd && tr->cwnd_grid) {
        fputs("time", tr->cwnd);
        for (int f = 0; f < tr->sc->nflows; f++)
            fprintf(tr->cwnd, ",w%d", f + 1);
        fputc('\n', tr->cwnd);
    }
}

void trace_loss(struct tracer *tr, tc_time t, int flow, long seqno, const char *node,
                const char *link, const double *w)
{
    FILE *fp = tr->losses;
    put_time(fp, t);
    fprintf(fp, ",%d,%ld,%s,%s", flow + 1, seqno, node, link);
    for (int f = 0; f < tr->sc->nflows; f++)
        fprintf(fp, ",%.17g", w[f]);
    if (fputc('\n', fp) == EOF) tr->failed = 1;
    tr->nlosses++;
}

void trace_cwnd_change(struct tracer *tr, tc_time t, int flow, double cwnd, int ssthresh)
{
    put_time(tr->cwnd, t);
    fprintf(tr->cwnd, ",%d,%.17g,%d\n", flow + 1, cwnd, ssthresh);
}

void trace_cwnd_sample(struct tracer *tr, tc_time t, const double *w)
{
    put_time(tr->cwnd, t);
    for (int f = 0; f < tr->sc->nflows; f++)
        fprintf(tr->cwnd, ",%.17g", w[f]);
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
    double w[SC_MAX_FLOWS];
    windows(s, w);
    const struct linkdir *l = &s->dirs[d];
    char link[2 * SC_NAME_MAX + 2];
    snprintf(link, sizeof link, "%s-%s", tr->sc->nodes[l->from].name, tr->sc->nodes[l->to].name);
    trace_loss(tr, s->now, p->flow, p->seqno, tr->sc->nodes[l->from].name, link, w);
}

static void on_cwnd(void *ctx, const struct sim *s, int f)
{
    struct tracer *tr = ctx;
    trace_cwnd_change(tr, s->now, f, sim_cwnd(s, f), sim_ssthresh(s, f));
}

static void on_sample(void *ctx, const struct sim *s)
{
    double w[SC_MAX_FLOWS];
    windows(s, w);
    trace_cwnd_sample(ctx, s->now, w);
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

void trace_attach(struct tracer *tr, struct sim *s)
{
    int nagents[SC_MAX_NODES] = {0};
    for (int f = 0; f < tr->sc->nflows; f++) {
        tr->sport[f] = nagents[tr->sc->flows[f].src]++;
        tr->dport[f] = nagents[tr->sc->flows[f].dst]++;
    }
    s->hooks.ctx = tr;
    s->hooks.drop = on_drop;
    s->hooks.cwnd = (tr->cwnd && !tr->cwnd_grid) ? on_cwnd : NULL;
    s->hooks.sample = (tr->cwnd && tr->cwnd_grid) ? on_sample : NULL;
    s->hooks.queue = tr->ns2 ? on_queue : NULL;
}

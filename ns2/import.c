/* import.c: run-directory files from an ns-2 trace. Fields ns-2 does not give (events, wall
 * time, fast retransmits, mean cwnd, queue occupancy) are null in summary.json. */
#include "core/jstr.h"
#include "ns2/import.h"

#include <jansson.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/trace.h"

#include "version.h"

static const char *node_name(const struct ns2_trace *t, const struct scenario *sc, int id,
                             char *buf, size_t len)
{
    if (id < t->cap_nodes && t->node[id]) return t->node[id];
    if (sc && id < sc->nnodes) return sc->nodes[id].name;
    snprintf(buf, len, "%d", id);
    return buf;
}

static int write_losses(const struct ns2_trace *t, const struct scenario *sc, FILE *fp)
{
    /* the layout tcpchaos run writes for this scenario (core/trace.h); every window only if
     * the trace has them */
    int wide = !t->w_loser && t->wm && trace_wide(t->nflows, sc ? sc->windows : WIN_AUTO);
    fprintf(fp, "time,flow,seqno,node,link");
    if (wide)
        for (int k = 1; k <= t->nflows; k++)
            fprintf(fp, ",w%d", k);
    else
        fputs(",cwnd", fp);
    fputc('\n', fp);
    for (long i = 0; i < t->ndrops; i++) {
        const struct ns2_drop *d = &t->drops[i];
        if (!d->is_data) /* as tcpchaos run: losses.csv lists data-packet losses */
            continue;
        char a[32], b[32];
        const char *from = node_name(t, sc, d->from, a, sizeof a);
        fprintf(fp, "%.9f,%d,%d,%s,%s-%s", d->time, d->flow, d->seqno, from, from,
                node_name(t, sc, d->to, b, sizeof b));
        if (wide)
            for (int k = 0; k < t->nflows; k++)
                fprintf(fp, ",%.17g", ns2_drop_w(t, i, k));
        else
            fprintf(fp, ",%.17g", t->wl[i]);
        fputc('\n', fp);
    }
    return ferror(fp) ? -1 : 0;
}

static int write_cwnd(const struct ns2_trace *t, FILE *fp)
{
    int *ss = malloc(sizeof *ss * (size_t)(t->nflows + 1));
    if (!ss) return -1;
    for (int k = 0; k < t->nflows; k++)
        ss[k] = -1;
    fprintf(fp, "time,flow,cwnd,ssthresh\n");
    for (long i = 0; i < t->ncw; i++) {
        const struct ns2_cwnd *c = &t->cw[i];
        if (c->ssthresh >= 0) ss[c->flow - 1] = c->ssthresh;
        if (!isnan(c->cwnd))
            fprintf(fp, "%.9f,%d,%.17g,%d\n", c->time, c->flow, c->cwnd, ss[c->flow - 1]);
    }
    free(ss);
    return ferror(fp) ? -1 : 0;
}

static json_t *num_or_null(int have, double v)
{
    return have ? json_real(v) : json_null();
}
static json_t *int_or_null(int have, long v)
{
    return have ? json_integer(v) : json_null();
}

/* As `tcpchaos run` (engine/summary.c): acked = ack_ + 1; throughput = data packets acked (less the
 * SYN) x payload over the time since the flow's start; share = throughput / total. ns-2's counts
 * are the sender's (the sink's in-order count may be up to a window ahead). */
static json_t *flows_json(const struct ns2_trace *t, const struct scenario *sc, double dur)
{
    size_t n1 = (size_t)t->nflows + 1;
    long *drops = calloc(n1, sizeof *drops);
    double *thr = calloc(n1, sizeof *thr), tot = 0;
    int all_fin = 1, *size = calloc(n1, sizeof *size);
    json_t *arr = json_array();
    if (!drops || !thr || !size || !arr) {
        free(drops), free(thr), free(size), json_decref(arr);
        return NULL;
    }
    for (long i = 0; i < t->ndrops; i++)
        drops[t->drops[i].flow - 1] += t->drops[i].is_data;
    for (int k = 0; k < t->nflows; k++) {
        const struct ns2_final *f = &t->fin[k];
        size[k] = t->pkt_size[k]           ? t->pkt_size[k]
                  : (sc && k < sc->nflows) ? sc->flows[k].tcp.packetSize_
                                           : 0;
        double start = t->start[k];
        if (!t->pkt_size[k] && sc && k < sc->nflows) start = tc_to_s(sc->flows[k].start);
        long data = f->ack + 1 - t->syn[k];
        if (f->have && size[k] > 0 && dur > start && data > 0)
            thr[k] = 8.0 * (double)data * size[k] / (dur - start);
        all_fin &= f->have && size[k] > 0;
        tot += thr[k];
    }
    for (int k = 0; k < t->nflows; k++) {
        const struct ns2_final *f = &t->fin[k];
        char buf[32];
        const char *nm = buf;
        if (t->flow[k])
            nm = t->flow[k];
        else if (sc && k < sc->nflows)
            nm = sc->flows[k].name;
        else
            snprintf(buf, sizeof buf, "flow%d", k + 1);
        json_t *o = json_object();
        json_object_set_new(o, "flow", json_integer(k + 1));
        json_object_set_new(o, "name", tc_jstr(nm));
        json_object_set_new(o, "packets_sent", int_or_null(f->have, f->ndatapack));
        json_object_set_new(o, "retransmits", int_or_null(f->have, f->nrexmitpack));
        json_object_set_new(o, "acked", int_or_null(f->have, f->ack + 1));
        json_object_set_new(o, "drops", json_integer(drops[k]));
        json_object_set_new(o, "timeouts", int_or_null(f->have, f->nrexmit));
        json_object_set_new(o, "fast_retransmits", json_null());
        json_object_set_new(o, "mean_cwnd", json_null());
        json_object_set_new(o, "throughput_bps", num_or_null(f->have && size[k] > 0, thr[k]));
        json_object_set_new(o, "throughput_share", num_or_null(all_fin && tot > 0, thr[k] / tot));
        json_object_set_new(
            o, "loss_rate",
            num_or_null(f->have && f->ndatapack > 0, (double)drops[k] / f->ndatapack));
        json_array_append_new(arr, o);
    }
    free(drops), free(thr), free(size);
    return arr;
}

static json_t *queues_json(const struct ns2_trace *t, const struct scenario *sc)
{
    json_t *arr = json_array();
    /* one entry per direction that dropped, in order of first drop */
    struct qseen {
        int from, to;
        long cnt, dcnt;
    } *seen = NULL;
    int nseen = 0, cap = 0, last = -1;
    for (long i = 0; i < t->ndrops; i++) {
        int j = last; /* drops come in runs from one queue: try the last one first */
        if (j < 0 || seen[j].from != t->drops[i].from || seen[j].to != t->drops[i].to)
            for (j = 0;
                 j < nseen && (seen[j].from != t->drops[i].from || seen[j].to != t->drops[i].to);
                 j++)
                ;
        if (j == nseen) {
            if (nseen == cap) {
                cap = cap ? 2 * cap : 16;
                struct qseen *q = realloc(seen, sizeof *seen * (size_t)cap);
                if (!q) break;
                seen = q;
            }
            seen[nseen++] = (struct qseen){t->drops[i].from, t->drops[i].to, 0, 0};
        }
        seen[j].cnt++, seen[j].dcnt += t->drops[i].is_data;
        last = j;
    }
    for (int j = 0; j < nseen; j++) {
        char a[32], b[32];
        const char *na = node_name(t, sc, seen[j].from, a, sizeof a);
        const char *nb = node_name(t, sc, seen[j].to, b, sizeof b);
        char *name = malloc(strlen(na) + strlen(nb) + 2);
        if (!name) break;
        sprintf(name, "%s-%s", na, nb);
        json_t *o = json_object();
        json_object_set_new(o, "link", tc_jstr(name));
        free(name);
        json_object_set_new(o, "limit", json_null());
        json_object_set_new(o, "drops", json_integer(seen[j].cnt));
        json_object_set_new(o, "data_drops", json_integer(seen[j].dcnt));
        json_object_set_new(o, "max_occupancy", json_null());
        json_array_append_new(arr, o);
    }
    free(seen);
    return arr;
}

static json_t *bneck_json(const struct sc_bottleneck *b, int nflows)
{
    if (!b) return json_null();
    json_t *o = json_object(), *ti = json_array();
    json_object_set_new(o, "C0_bps", json_real(b->C0_bps));
    json_object_set_new(o, "B", json_integer(b->B));
    json_object_set_new(o, "P_bytes", json_integer(b->P_bytes));
    json_object_set_new(o, "T0_s", json_real(b->T0_s));
    for (int k = 0; k < nflows; k++)
        json_array_append_new(ti, json_real(b->Ti_s[k]));
    json_object_set_new(o, "Ti_s", ti);
    json_object_set_new(o, "Q", json_real(b->Q));
    return o;
}

static json_t *summary_json(const struct ns2_trace *t, const struct ns2_import_src *src)
{
    const struct scenario *sc = src->sc;
    double dur = t->duration >= 0 ? t->duration : sc ? tc_to_s(sc->duration) : t->end_time;
    json_t *o = json_object(), *s = json_object();
    json_object_set_new(o, "program", json_string("tcpchaos"));
    json_object_set_new(o, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(o, "engine", json_string("ns2"));
    json_object_set_new(o, "ns2_trace", tc_jstr(src->trace_path));
    json_object_set_new(s, "file", sc ? tc_jstr(sc->file) : json_null());
    json_object_set_new(s, "name", tc_jstr(t->scenario[0] ? t->scenario : sc ? sc->name : ""));
    if (sc) {
        char h[40];
        snprintf(h, sizeof h, "fnv1a64:%016llx", (unsigned long long)sc->hash);
        json_object_set_new(s, "hash", json_string(h));
        json_object_set_new(s, "seed", json_integer((json_int_t)sc->seed));
    } else {
        json_object_set_new(s, "hash", json_null());
        json_object_set_new(s, "seed", json_null());
    }
    json_object_set_new(o, "scenario", s);
    json_object_set_new(o, "duration_s", json_real(dur));
    json_object_set_new(o, "loss_surface", bneck_json(src->bneck, t->nflows));
    json_t *flows = flows_json(t, sc, dur);
    json_object_set_new(o, "flows", flows);
    /* the same keys as tcpchaos run's summary.json (engine/summary.c) */
    size_t i, best = 0;
    double bt = -1;
    json_t *f;
    json_array_foreach(flows, i, f)
    {
        double th = json_number_value(json_object_get(f, "throughput_bps"));
        if (th > bt) {
            bt = th;
            best = i;
        }
    }
    json_object_set_new(o, "winner", json_integer((json_int_t)best + 1));
    long nl = 0;
    for (long k = 0; k < t->ndrops; k++)
        nl += t->drops[k].is_data;
    json_object_set_new(o, "losses", json_integer(nl));
    json_object_set_new(o, "queues", queues_json(t, sc));
    json_object_set_new(o, "events", json_null());
    json_object_set_new(o, "sim_seconds", json_real(dur));
    json_object_set_new(o, "complete", json_true());
    json_object_set_new(o, "timing", json_null());
    return o;
}

static int write_file(const char *dir, const char *name, int (*fn)(const void *, FILE *),
                      const void *arg, char *err, int errlen)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    errno = 0;
    FILE *fp = fopen(path, "w");
    int rc = fp ? fn(arg, fp) : -1;
    if (fp && ferror(fp)) rc = -1;
    if (fp && fclose(fp) != 0) rc = -1;
    if (rc)
        snprintf(err, (size_t)errlen, "%s: cannot write: %s", path,
                 errno ? strerror(errno) : "I/O error");
    return rc;
}

struct wargs {
    const struct ns2_trace *t;
    const struct ns2_import_src *src;
};
static int w_losses(const void *a, FILE *fp)
{
    const struct wargs *w = a;
    return write_losses(w->t, w->src->sc, fp);
}
static int w_cwnd(const void *a, FILE *fp)
{
    return write_cwnd(((const struct wargs *)a)->t, fp);
}
static int w_summary(const void *a, FILE *fp)
{
    const struct wargs *w = a;
    json_t *o = summary_json(w->t, w->src);
    int rc = json_dumpf(o, fp, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(o);
    fputc('\n', fp);
    return rc || ferror(fp) ? -1 : 0;
}

int ns2_import_write(const struct ns2_trace *t, const struct ns2_import_src *src, const char *dir,
                     char *err, int errlen)
{
    struct wargs w = {t, src};
    if (write_file(dir, "losses.csv", w_losses, &w, err, errlen)) return -1;
    if (t->ncw > 0 && write_file(dir, "cwnd.csv", w_cwnd, &w, err, errlen)) return -1;
    return write_file(dir, "summary.json", w_summary, &w, err, errlen);
}

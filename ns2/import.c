/* import.c: run-directory files from an ns-2 trace. Fields ns-2 does not give (events, wall
 * time, fast retransmits, mean cwnd, queue occupancy) are null in summary.json. */
#include "core/jstr.h"
#include "ns2/import.h"

#include <jansson.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "version.h"

static const char *node_name(const struct ns2_trace *t, const struct scenario *sc, int id,
                             char *buf, size_t len)
{
    if (id < SC_MAX_NODES && t->node[id][0]) return t->node[id];
    if (sc && id < sc->nnodes) return sc->nodes[id].name;
    snprintf(buf, len, "%d", id);
    return buf;
}

static int write_losses(const struct ns2_trace *t, const struct scenario *sc, FILE *fp)
{
    fprintf(fp, "time,flow,seqno,node,link");
    for (int k = 1; k <= t->nflows; k++)
        fprintf(fp, ",w%d", k);
    fputc('\n', fp);
    for (long i = 0; i < t->ndrops; i++) {
        const struct ns2_drop *d = &t->drops[i];
        if (!d->is_data) /* as tcpchaos run: losses.csv lists data-packet losses */
            continue;
        char a[32], b[32];
        const char *from = node_name(t, sc, d->from, a, sizeof a);
        fprintf(fp, "%.9f,%d,%d,%s,%s-%s", d->time, d->flow, d->seqno, from, from,
                node_name(t, sc, d->to, b, sizeof b));
        for (int k = 0; k < t->nflows; k++)
            fprintf(fp, ",%.17g", ns2_drop_w(t, i, k));
        fputc('\n', fp);
    }
    return ferror(fp) ? -1 : 0;
}

static int write_cwnd(const struct ns2_trace *t, FILE *fp)
{
    int ss[SC_MAX_FLOWS];
    for (int k = 0; k < SC_MAX_FLOWS; k++)
        ss[k] = -1;
    fprintf(fp, "time,flow,cwnd,ssthresh\n");
    for (long i = 0; i < t->ncw; i++) {
        const struct ns2_cwnd *c = &t->cw[i];
        if (c->ssthresh >= 0) ss[c->flow - 1] = c->ssthresh;
        if (!isnan(c->cwnd))
            fprintf(fp, "%.9f,%d,%.17g,%d\n", c->time, c->flow, c->cwnd, ss[c->flow - 1]);
    }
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
    long drops[SC_MAX_FLOWS] = {0};
    double thr[SC_MAX_FLOWS] = {0}, tot = 0;
    int all_fin = 1, size[SC_MAX_FLOWS];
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
    json_t *arr = json_array();
    for (int k = 0; k < t->nflows; k++) {
        const struct ns2_final *f = &t->fin[k];
        char nm[SC_NAME_MAX + 8];
        if (t->flow[k][0])
            snprintf(nm, sizeof nm, "%s", t->flow[k]);
        else if (sc && k < sc->nflows)
            snprintf(nm, sizeof nm, "%s", sc->flows[k].name);
        else
            snprintf(nm, sizeof nm, "flow%d", k + 1);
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
    return arr;
}

static json_t *queues_json(const struct ns2_trace *t, const struct scenario *sc)
{
    json_t *arr = json_array();
    /* one entry per direction that dropped, in order of first drop */
    int seen[SC_MAX_LINKS * 2][2], nseen = 0;
    long cnt[SC_MAX_LINKS * 2] = {0}, dcnt[SC_MAX_LINKS * 2] = {0};
    for (long i = 0; i < t->ndrops; i++) {
        int j = 0;
        while (j < nseen && (seen[j][0] != t->drops[i].from || seen[j][1] != t->drops[i].to))
            j++;
        if (j == nseen && nseen < SC_MAX_LINKS * 2)
            seen[nseen][0] = t->drops[i].from, seen[nseen][1] = t->drops[i].to, nseen++;
        if (j < nseen) cnt[j]++, dcnt[j] += t->drops[i].is_data;
    }
    for (int j = 0; j < nseen; j++) {
        char a[32], b[32], name[80];
        snprintf(name, sizeof name, "%s-%s", node_name(t, sc, seen[j][0], a, sizeof a),
                 node_name(t, sc, seen[j][1], b, sizeof b));
        json_t *o = json_object();
        json_object_set_new(o, "link", tc_jstr(name));
        json_object_set_new(o, "limit", json_null());
        json_object_set_new(o, "drops", json_integer(cnt[j]));
        json_object_set_new(o, "data_drops", json_integer(dcnt[j]));
        json_object_set_new(o, "max_occupancy", json_null());
        json_array_append_new(arr, o);
    }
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

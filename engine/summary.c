/* summary.c: summary.json (jansson) and the human-readable per-flow table. */
#include "engine/summary.h"

#include <jansson.h>
#include <stdlib.h>
#include <string.h>

#include "core/jstr.h"
#include "engine/sim.h"
#include "version.h"

int summary_from_sim(struct run_stats *st, const struct sim *s, double wall)
{
    memset(st, 0, sizeof *st);
    st->engine = "packet";
    st->nflows = s->nflows;
    st->flows = calloc((size_t)s->nflows + 1, sizeof *st->flows);
    if (!st->flows) return -1;
    double t_end = tc_to_s(s->now);
    for (int f = 0; f < s->nflows; f++) {
        struct agent_stats a;
        sim_flow_stats(s, f, &a);
        struct flow_stats *fs = &st->flows[f];
        fs->sent = a.sent;
        fs->retransmits = a.retransmits;
        fs->acked = a.acked;
        fs->timeouts = a.timeouts;
        fs->fast_retransmits = a.fast_retransmits;
        fs->drops = s->flow_drops[f];
        fs->mean_cwnd = a.mean_cwnd;
        /* in-order data packets at the sink, minus the SYN, times the payload */
        int64_t data = a.in_order - (a.syn ? 1 : 0);
        fs->throughput_bps =
            a.active_s > 0 && data > 0 ? 8.0 * (double)data * a.payload / a.active_s : 0;
    }
    st->nqueues = s->ndirs;
    st->queues = calloc((size_t)s->ndirs, sizeof *st->queues);
    if (!st->queues) return summary_release(st), -1;
    for (int d = 0; d < s->ndirs; d++) {
        const struct linkdir *l = &s->dirs[d];
        struct queue_stats *q = &st->queues[d];
        const char *a = s->sc->nodes[l->from].name, *b = s->sc->nodes[l->to].name;
        if (!(q->link = malloc(strlen(a) + strlen(b) + 2))) return summary_release(st), -1;
        sprintf(q->link, "%s-%s", a, b);
        q->limit = l->limit;
        q->arrivals = l->arrivals;
        q->drops = l->drops;
        q->data_drops = l->data_drops;
        q->max_occupancy = l->max_waiting;
    }
    st->events = s->events;
    st->sim_seconds = t_end;
    st->wall_seconds = wall;
    st->complete = s->stopped == 1;
    return 0;
}

void summary_release(struct run_stats *st)
{
    if (st->queues)
        for (int q = 0; q < st->nqueues; q++)
            free(st->queues[q].link);
    free(st->queues);
    free(st->flows);
    st->queues = NULL;
    st->flows = NULL;
}

static double total_bps(const struct run_stats *st)
{
    double tot = 0;
    for (int i = 0; i < st->nflows; i++)
        tot += st->flows[i].throughput_bps;
    return tot;
}

/* tot: total_bps(st), summed once (per flow it made summary_write O(n^2): 9M additions at
 * 3,000 flows) */
static double share(const struct run_stats *st, int f, double tot)
{
    return tot > 0 ? st->flows[f].throughput_bps / tot : 0;
}

static int winner(const struct run_stats *st)
{
    int w = 0;
    for (int f = 1; f < st->nflows; f++)
        if (st->flows[f].throughput_bps > st->flows[w].throughput_bps) w = f;
    return w;
}

int summary_write(const char *path, const struct scenario *sc, const struct run_stats *st)
{
    char hash[32];
    snprintf(hash, sizeof hash, "fnv1a64:%016llx", (unsigned long long)sc->hash);
    json_t *root = json_object();
    json_object_set_new(root, "program", json_string("tcpchaos"));
    json_object_set_new(root, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(root, "engine", json_string(st->engine));
    json_object_set_new(root, "scenario",
                        json_pack("{s:o, s:o, s:s, s:I}", "file", tc_jstr(sc->file), "name",
                                  tc_jstr(sc->name), "hash", hash, "seed", (json_int_t)sc->seed));
    json_object_set_new(root, "duration_s", json_real(tc_to_s(sc->duration)));
    struct sc_bottleneck b;
    char why[256];
    if (scenario_bottleneck(sc, &b, why, sizeof why) == 0) {
        json_t *ti = json_array();
        for (int f = 0; f < sc->nflows; f++)
            json_array_append_new(ti, json_real(b.Ti_s[f]));
        const struct sc_link *l = &sc->links[b.link];
        const char *na = sc->nodes[b.dir ? l->b : l->a].name,
                   *nb = sc->nodes[b.dir ? l->a : l->b].name;
        char *link = malloc(strlen(na) + strlen(nb) + 2);
        if (link) sprintf(link, "%s-%s", na, nb);
        json_object_set_new(root, "loss_surface",
                            json_pack("{s:o, s:f, s:i, s:i, s:f, s:o, s:f}", "link",
                                      tc_jstr(link ? link : "?"), "C0_bps", b.C0_bps, "B", b.B,
                                      "P_bytes", b.P_bytes, "T0_s", b.T0_s, "Ti_s", ti, "Q", b.Q));
        free(link);
        scenario_bottleneck_free(&b);
    } else {
        json_object_set_new(root, "loss_surface", json_null());
    }
    json_t *flows = json_array();
    double tot = total_bps(st);
    for (int f = 0; f < st->nflows; f++) {
        const struct flow_stats *fs = &st->flows[f];
        json_t *o = json_object();
        json_object_set_new(o, "flow", json_integer(f + 1));
        json_object_set_new(o, "name", tc_jstr(sc->flows[f].name));
        json_object_set_new(o, "packets_sent", json_integer((json_int_t)fs->sent));
        json_object_set_new(o, "retransmits", json_integer((json_int_t)fs->retransmits));
        json_object_set_new(o, "acked", json_integer((json_int_t)fs->acked));
        json_object_set_new(o, "drops", json_integer((json_int_t)fs->drops));
        json_object_set_new(o, "timeouts", json_integer((json_int_t)fs->timeouts));
        json_object_set_new(o, "fast_retransmits", json_integer((json_int_t)fs->fast_retransmits));
        json_object_set_new(o, "mean_cwnd", json_real(fs->mean_cwnd));
        json_object_set_new(o, "throughput_bps", json_real(fs->throughput_bps));
        json_object_set_new(o, "throughput_share", json_real(share(st, f, tot)));
        json_object_set_new(o, "loss_rate",
                            json_real(fs->sent ? (double)fs->drops / (double)fs->sent : 0));
        json_array_append_new(flows, o);
    }
    json_object_set_new(root, "flows", flows);
    json_object_set_new(root, "winner", json_integer(winner(st) + 1));
    json_t *queues = json_array();
    for (int q = 0; q < st->nqueues; q++) {
        const struct queue_stats *qs = &st->queues[q];
        json_array_append_new(
            queues, json_pack("{s:o, s:i, s:I, s:I, s:I, s:i}", "link", tc_jstr(qs->link), "limit",
                              qs->limit, "arrivals", (json_int_t)qs->arrivals, "drops",
                              (json_int_t)qs->drops, "data_drops", (json_int_t)qs->data_drops,
                              "max_occupancy", qs->max_occupancy));
    }
    json_object_set_new(root, "queues", queues);
    json_object_set_new(root, "losses", json_integer((json_int_t)st->losses));
    json_object_set_new(root, "events", json_integer((json_int_t)st->events));
    json_object_set_new(root, "sim_seconds", json_real(st->sim_seconds));
    json_object_set_new(root, "complete", json_boolean(st->complete));
    /* wall-clock figures: the only fields that differ between two identical runs */
    json_object_set_new(
        root, "timing",
        json_pack("{s:f, s:f}", "wall_seconds", st->wall_seconds, "events_per_second",
                  st->wall_seconds > 0 ? (double)st->events / st->wall_seconds : 0.0));
    /* dumped into memory and written at once: json_dump_file's one fwrite per token cost as
     * much as the formatting at 3,000 flows; the same bytes */
    char *txt = json_dumps(root, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(root);
    if (!txt) return -1;
    FILE *fp = fopen(path, "w");
    int rc = fp && fputs(txt, fp) >= 0 ? 0 : -1;
    if (fp && fclose(fp) != 0) rc = -1;
    free(txt);
    return rc;
}

void summary_print(FILE *fp, const struct scenario *sc, const struct run_stats *st)
{
    fprintf(fp, "%-8s %10s %8s %8s %8s %8s %10s %12s %7s\n", "flow", "sent", "rexmit", "drops",
            "timeouts", "fastrx", "mean_cwnd", "thru_kbps", "share");
    /* a table of 3,000 rows helps nobody on a terminal: the first ones, the winner, and where
     * the rest is */
    enum { SHOW = 32 };
    int w = winner(st);
    double tot = total_bps(st);
    for (int f = 0; f < st->nflows; f++) {
        if (st->nflows > SHOW + 8 && f >= SHOW && f != w) {
            if (f == SHOW) fprintf(fp, "... (%d more flows in summary.json)\n", st->nflows - SHOW);
            continue;
        }
        const struct flow_stats *fs = &st->flows[f];
        fprintf(fp, "%-8s %10llu %8llu %8llu %8llu %8llu %10.2f %12.2f %6.1f%%\n",
                sc->flows[f].name, (unsigned long long)fs->sent,
                (unsigned long long)fs->retransmits, (unsigned long long)fs->drops,
                (unsigned long long)fs->timeouts, (unsigned long long)fs->fast_retransmits,
                fs->mean_cwnd, fs->throughput_bps / 1e3, 100 * share(st, f, tot));
    }
    fprintf(fp, "winner: %s\n", sc->flows[winner(st)].name);
}

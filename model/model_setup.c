/* model_setup.c: everything the model needs, derived from the scenario (never typed twice):
 * the bottleneck (C0, B, P, T0, Ti via scenario_bottleneck), the slot tau = P/C0, each flow's
 * ACK-clock loop delay and its arrival phase within a slot, and the winner order. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "net/queue.h"
#include "net/route.h"

/* One trip round the ACK clock: a buffer space frees when a packet starts serialisation at the
 * bottleneck; that packet reaches the sink, its ACK returns and releases the next packet, which
 * reaches the buffer loop_ns later. Serialisation of data (P) and ACKs on every hop counts. */
static int loop_delay(const struct scenario *sc, const struct route *rt, int f, int P, int *dirs,
                      tc_time *out)
{
    const struct sc_flow *fl = &sc->flows[f];
    tc_time t = 0;
    for (int pass = 0; pass < 2; pass++) {
        int from = pass ? fl->dst : fl->src, to = pass ? fl->src : fl->dst;
        int size = pass ? fl->sink_packetSize_ : P;
        int k = route_path(rt, sc, from, to, dirs, sc->nnodes); /* a path: < nnodes hops */
        if (k < 0) return -1;
        for (int i = 0; i < k; i++) {
            const struct sc_link *l = &sc->links[dirs[i] / 2];
            t += l->delay[dirs[i] % 2] + tc_txtime(size, l->rate_bps[dirs[i] % 2]);
        }
    }
    *out = t;
    return 0;
}

struct keyed {
    double key;
    int i;
};

/* ascending key, ties in scenario order: a stable sort, whatever qsort's own order */
static int by_key(const void *a, const void *b)
{
    const struct keyed *x = a, *y = b;
    if (x->key != y->key) return x->key < y->key ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

/* rank by key (ascending or descending), ties keep scenario order. 0, or -2 out of memory. */
static int order_by(struct model_setup *su, const double *key, int ascending)
{
    struct keyed *k = malloc(((size_t)su->n + 1) * sizeof *k);
    if (!k) return -2;
    for (int i = 0; i < su->n; i++) /* descending: the ascending order of -key (no NaN keys) */
        k[i] = (struct keyed){ascending ? key[i] : -key[i], i};
    qsort(k, (size_t)su->n, sizeof *k, by_key); /* O(n log n): thousands of flows */
    for (int r = 0; r < su->n; r++)
        su->rank[k[r].i] = r;
    free(k);
    return 0;
}

static int64_t slot_at(tc_time t, tc_time tau)
{
    return (t + tau - 1) / tau;
}

static int fail_free(struct model_setup *su)
{
    scenario_bottleneck_free(&su->bn);
    model_setup_free(su);
    return -1;
}

/* the per-flow arrays of a setup, in one block: 8-byte items first */
static size_t setup_carve(struct model_setup *su, char *base)
{
    size_t n = (size_t)su->n, off = 0;
#define SU_CARVE(field, count)                                                                     \
    do {                                                                                           \
        if (base) su->field = (void *)(base + off);                                                \
        off += ((count) * sizeof *su->field + 7) & ~(size_t)7;                                     \
    } while (0)
    SU_CARVE(D, n);
    SU_CARVE(loop_ns, n);
    SU_CARVE(phase, n);
    SU_CARVE(start, n);
    SU_CARVE(stop, n);
    SU_CARVE(rank, n);
#undef SU_CARVE
    if (base) su->node = base + off;
    return off + su->names;
}

int model_setup_alloc(struct model_setup *su, int n, size_t names)
{
    memset(su, 0, sizeof *su);
    su->n = n;
    su->names = names < 3 ? 3 : names;
    size_t bytes = setup_carve(su, NULL);
    if (!(su->mem = calloc(1, bytes))) return -1;
    setup_carve(su, su->mem);
    su->to = su->node + 1;
    su->link = su->node + 2; /* three empty strings until model_setup names them */
    return 0;
}

void model_setup_free(struct model_setup *su)
{
    free(su->mem);
    su->mem = NULL;
}

/* the bottleneck's names at the end of the block: "node\0to\0node-to\0" */
static void name_bottleneck(struct model_setup *su, const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    su->to = su->node + la + 1;
    su->link = su->to + lb + 1;
    memcpy(su->node, a, la + 1);
    memcpy(su->to, b, lb + 1);
    memcpy(su->link, a, la);
    su->link[la] = '-';
    memcpy(su->link + la + 1, b, lb + 1);
}

int model_setup(struct model_setup *su, const struct scenario *sc, const struct model_params *p,
                char *why, int len)
{
    memset(su, 0, sizeof *su);
    /* as the scenario reader does for the packet level: refuse before allocating */
    double need = model_estimate(sc->nflows), have = scenario_mem_limit();
    if (need > have) {
        snprintf(why, (size_t)len,
                 "flows: %d flows need about %.3g GB for the fluid model, more than the %.3g GB "
                 "this process may use",
                 sc->nflows, need / 1e9, have / 1e9);
        return -1;
    }
    char r[256];
    for (int f = 0; f < sc->nflows; f++)
        if (sc->flows[f].tcp.type != TCP_RENO) { /* the model's window dynamics are Reno's */
            snprintf(why, (size_t)len, "outside the model's class (Reno senders): flow %s is %s",
                     sc->flows[f].name, tcp_type_class(sc->flows[f].tcp.type));
            return -1;
        }
    for (int f = 0; f < sc->nflows; f++)
        if (sc->flows[f].sink.type != SINK_TCPSINK) { /* the model's senders see every ACK */
            snprintf(why, (size_t)len,
                     "outside the model's class (TCPSink receivers): flow %s's sink is %s",
                     sc->flows[f].name, sink_type_class(sc->flows[f].sink.type));
            return -1;
        }
    for (int l = 0; l < sc->nlinks; l++)
        for (int d = 0; d < 2; d++)
            if (queue_conf_ops(&sc->links[l].queue[d]) !=
                &droptail_ops) { /* the model's buffer drops at B */
                snprintf(why, (size_t)len,
                         "outside the model's class (drop-tail queues): link %s-%s (%s) is %s",
                         sc->nodes[sc->links[l].a].name, sc->nodes[sc->links[l].b].name,
                         d ? "reverse" : "forward", queue_conf_ops(&sc->links[l].queue[d])->name);
                return -1;
            }
    if (scenario_bottleneck(sc, &su->bn, r, sizeof r) != 0) {
        snprintf(why, (size_t)len,
                 "outside the model's class (one drop-tail buffer shared by every flow): %s", r);
        return -1;
    }
    const struct sc_link *l = &sc->links[su->bn.link];
    const char *na = sc->nodes[su->bn.dir ? l->b : l->a].name,
               *nb = sc->nodes[su->bn.dir ? l->a : l->b].name;
    struct sc_bottleneck keep = su->bn;
    if (model_setup_alloc(su, sc->nflows, 2 * (strlen(na) + strlen(nb) + 2)) != 0) {
        snprintf(why, (size_t)len, "out of memory");
        scenario_bottleneck_free(&keep);
        return -1;
    }
    su->bn = keep;
    name_bottleneck(su, na, nb);
    const struct sc_bottleneck *bn = &su->bn;
    int64_t rate = sc->links[bn->link].rate_bps[bn->dir];
    su->n = sc->nflows;
    su->tau_ns = tc_txtime(bn->P_bytes, rate);
    su->tau = tc_to_s(su->tau_ns);
    if (su->tau_ns <= 0 || bn->B < 2) {
        snprintf(why, (size_t)len, "bottleneck too fast or buffer below 2 packets");
        return fail_free(su);
    }
    su->K = bn->Q - bn->B;
    /* ns-2 DropTail holds limit_-1 waiting packets (the one on the line is not counted). The
     * paper's b counts the buffer as B; the exact relation uses the real waiting room. */
    su->B = p->rtt == MR_PAPER ? bn->B : bn->B - 1;
    struct route rt;
    /* T: each flow's Ti, idx: an explicit order's scratch (setup time, freed below) */
    double *T = malloc(((size_t)su->n + 1) * sizeof *T);
    int *idx = malloc(((size_t)su->n + 1) * sizeof *idx);
    int *hops = malloc(((size_t)sc->nnodes + 1) * sizeof *hops); /* loop_delay's scratch */
    if (!T || !idx || !hops || route_compute(&rt, sc) != 0) {
        free(T);
        free(idx);
        free(hops);
        snprintf(why, (size_t)len, "out of memory");
        return fail_free(su);
    }
    for (int i = 0; i < su->n; i++) {
        if (loop_delay(sc, &rt, i, bn->P_bytes, hops, &su->loop_ns[i]) != 0) {
            route_free(&rt);
            free(T);
            free(idx);
            free(hops);
            snprintf(why, (size_t)len, "flow %s has no route", sc->flows[i].name);
            return fail_free(su);
        }
        su->phase[i] = (double)(su->loop_ns[i] % su->tau_ns) / (double)su->tau_ns;
        su->D[i] = p->rtt == MR_PAPER ? bn->T0_s + bn->Ti_s[i] : tc_to_s(su->loop_ns[i]);
        T[i] = bn->Ti_s[i];
        su->start[i] = slot_at(sc->flows[i].start, su->tau_ns);
        su->stop[i] = sc->flows[i].stop < 0 ? -1 : slot_at(sc->flows[i].stop, su->tau_ns);
    }
    route_free(&rt);
    free(hops);
    /* the setup keeps no pointer into the scenario (Ti_s is in D[] and T[] now) */
    scenario_bottleneck_free(&su->bn);
    int orc = 0;
    if (p->winner == MW_LARGEST_DELAY)
        orc = order_by(su, T, 0);
    else if (p->winner == MW_PHASE)
        orc = order_by(su, su->phase, 1);
    else if (p->order_key >= 0 && p->order_key < sc->nmodel &&
             (orc = model_params_order(sc, sc->model[p->order_key].value, idx)) == 0)
        for (int r2 = 0; r2 < su->n; r2++)
            su->rank[idx[r2]] = r2;
    else
        orc = orc ? orc : -1;
    free(T);
    free(idx);
    if (orc != 0) {
        snprintf(why, (size_t)len,
                 orc == -2 ? "out of memory" : "model.winner: not every flow once");
        model_setup_free(su);
        return -1;
    }
    const struct tcp_params *tp = &sc->flows[0].tcp;
    su->payload = tp->packetSize_;
    su->numdupacks = tp->numdupacks_;
    su->precision_reduce = tp->precisionReduce_;
    su->window_init = tp->windowInit_ > 1 ? tp->windowInit_ : 1;
    su->rwnd = tp->window_;
    su->end_ns = sc->duration;
    su->end = slot_at(sc->duration, su->tau_ns);
    return 0;
}

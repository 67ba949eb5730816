/* model_setup.c: everything the model needs, derived from the scenario (never typed twice):
 * the bottleneck (C0, B, P, T0, Ti via scenario_bottleneck), the slot tau = P/C0, each flow's
 * ACK-clock loop delay and its arrival phase within a slot, and the winner order. */
#include <stdio.h>
#include <string.h>

#include "model/model.h"
#include "net/queue.h"
#include "net/route.h"

#define MAXHOPS 64

/* One trip round the ACK clock: a buffer space frees when a packet starts serialisation at the
 * bottleneck; that packet reaches the sink, its ACK returns and releases the next packet, which
 * reaches the buffer loop_ns later. Serialisation of data (P) and ACKs on every hop counts. */
static int loop_delay(const struct scenario *sc, const struct route *rt, int f, int P, tc_time *out)
{
    int dirs[MAXHOPS];
    const struct sc_flow *fl = &sc->flows[f];
    tc_time t = 0;
    for (int pass = 0; pass < 2; pass++) {
        int from = pass ? fl->dst : fl->src, to = pass ? fl->src : fl->dst;
        int size = pass ? fl->sink_packetSize_ : P;
        int k = route_path(rt, sc, from, to, dirs, MAXHOPS);
        if (k < 0) return -1;
        for (int i = 0; i < k; i++) {
            const struct sc_link *l = &sc->links[dirs[i] / 2];
            t += l->delay[dirs[i] % 2] + tc_txtime(size, l->rate_bps[dirs[i] % 2]);
        }
    }
    *out = t;
    return 0;
}

static void order_by(struct model_setup *su, const double *key, int ascending)
{
    int idx[MODEL_MAX_FLOWS];
    for (int i = 0; i < su->n; i++)
        idx[i] = i;
    for (int i = 1; i < su->n; i++) /* insertion sort: stable, ties keep scenario order */
        for (int j = i; j > 0; j--) {
            double a = key[idx[j - 1]], b = key[idx[j]];
            if (!(ascending ? b < a : b > a)) break;
            int t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
    for (int r = 0; r < su->n; r++)
        su->rank[idx[r]] = r;
}

static int64_t slot_at(tc_time t, tc_time tau)
{
    return (t + tau - 1) / tau;
}

int model_setup(struct model_setup *su, const struct scenario *sc, const struct model_params *p,
                char *why, int len)
{
    memset(su, 0, sizeof *su);
    if (sc->nflows > MODEL_MAX_FLOWS) {
        snprintf(why, (size_t)len, "the fluid model takes at most %d flows, the scenario has %d",
                 MODEL_MAX_FLOWS, sc->nflows);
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
    const struct sc_bottleneck *bn = &su->bn;
    int64_t rate = sc->links[bn->link].rate_bps[bn->dir];
    su->n = sc->nflows;
    su->tau_ns = tc_txtime(bn->P_bytes, rate);
    su->tau = tc_to_s(su->tau_ns);
    if (su->tau_ns <= 0 || bn->B < 2) {
        snprintf(why, (size_t)len, "bottleneck too fast or buffer below 2 packets");
        scenario_bottleneck_free(&su->bn);
        return -1;
    }
    su->K = bn->Q - bn->B;
    /* ns-2 DropTail holds limit_-1 waiting packets (the one on the line is not counted). The
     * paper's b counts the buffer as B; the exact relation uses the real waiting room. */
    su->B = p->rtt == MR_PAPER ? bn->B : bn->B - 1;
    struct route rt;
    if (route_compute(&rt, sc) != 0) {
        snprintf(why, (size_t)len, "out of memory");
        scenario_bottleneck_free(&su->bn);
        return -1;
    }
    double T[MODEL_MAX_FLOWS];
    for (int i = 0; i < su->n; i++) {
        if (loop_delay(sc, &rt, i, bn->P_bytes, &su->loop_ns[i]) != 0) {
            route_free(&rt);
            snprintf(why, (size_t)len, "flow %s has no route", sc->flows[i].name);
            scenario_bottleneck_free(&su->bn);
            return -1;
        }
        su->phase[i] = (double)(su->loop_ns[i] % su->tau_ns) / (double)su->tau_ns;
        su->D[i] = p->rtt == MR_PAPER ? bn->T0_s + bn->Ti_s[i] : tc_to_s(su->loop_ns[i]);
        T[i] = bn->Ti_s[i];
        su->start[i] = slot_at(sc->flows[i].start, su->tau_ns);
        su->stop[i] = sc->flows[i].stop < 0 ? -1 : slot_at(sc->flows[i].stop, su->tau_ns);
    }
    route_free(&rt);
    /* the model is copied by value: it keeps no pointer (Ti_s is in D[] and T[] now) */
    scenario_bottleneck_free(&su->bn);
    if (p->winner == MW_LARGEST_DELAY)
        order_by(su, T, 0);
    else if (p->winner == MW_PHASE)
        order_by(su, su->phase, 1);
    else
        for (int r2 = 0; r2 < su->n; r2++)
            su->rank[p->order[r2]] = r2;
    const struct tcp_params *tp = &sc->flows[0].tcp;
    su->payload = tp->packetSize_;
    su->numdupacks = tp->numdupacks_;
    su->precision_reduce = tp->precisionReduce_;
    su->window_init = tp->windowInit_ > 1 ? tp->windowInit_ : 1;
    su->rwnd = tp->window_;
    su->end_ns = sc->duration;
    su->end = slot_at(sc->duration, su->tau_ns);
    const struct sc_link *l = &sc->links[bn->link];
    int a = bn->dir ? l->b : l->a, b = bn->dir ? l->a : l->b;
    snprintf(su->node, sizeof su->node, "%s", sc->nodes[a].name);
    snprintf(su->to, sizeof su->to, "%s", sc->nodes[b].name);
    snprintf(su->link, sizeof su->link, "%s-%s", sc->nodes[a].name, sc->nodes[b].name);
    return 0;
}

/* bottleneck.c: recognise the paper's Fig. 1 class (every flow's data crosses one shared
 * drop-tail queue) and derive the loss-surface parameters the analysis and the fluid model use.
 * T0 is the round-trip propagation of the links all flows share; Ti the rest of flow i's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "net/route.h"
#include "net/scenario.h"

#define MAXHOPS 64

static double rtt_prop(const struct scenario *sc, const int *dirs, int k, const int *skip, int ns)
{
    double t = 0;
    for (int i = 0; i < k; i++) {
        int common = 0;
        for (int j = 0; j < ns; j++)
            common |= dirs[i] == skip[j];
        if (common) continue;
        const struct sc_link *l = &sc->links[dirs[i] / 2];
        t += tc_to_s(l->delay[0]) + tc_to_s(l->delay[1]);
    }
    return t;
}

void scenario_bottleneck_free(struct sc_bottleneck *b)
{
    free(b->Ti_s);
    b->Ti_s = NULL;
}

static int find(const struct scenario *sc, struct sc_bottleneck *b, int (*path)[MAXHOPS], int *np,
                char *why, int len);

int scenario_bottleneck(const struct scenario *sc, struct sc_bottleneck *b, char *why, int len)
{
    memset(b, 0, sizeof *b);
    size_t n = (size_t)sc->nflows + 1;
    int(*path)[MAXHOPS] = malloc(n * sizeof *path);
    int *np = malloc(n * sizeof *np);
    b->Ti_s = calloc(n, sizeof *b->Ti_s);
    int rc = -1;
    if (!path || !np || !b->Ti_s)
        snprintf(why, (size_t)len, "out of memory");
    else
        rc = find(sc, b, path, np, why, len);
    free(path);
    free(np);
    if (rc) scenario_bottleneck_free(b);
    return rc;
}

static int find(const struct scenario *sc, struct sc_bottleneck *b, int (*path)[MAXHOPS], int *np,
                char *why, int len)
{
    struct route rt;
    if (route_compute(&rt, sc) != 0) {
        snprintf(why, (size_t)len, "out of memory");
        return -1;
    }
    for (int f = 0; f < sc->nflows; f++) {
        np[f] = route_path(&rt, sc, sc->flows[f].src, sc->flows[f].dst, path[f], MAXHOPS);
        if (np[f] < 0) {
            route_free(&rt);
            snprintf(why, (size_t)len, "flow %s has no route", sc->flows[f].name);
            return -1;
        }
    }
    route_free(&rt);
    /* link directions every flow's data path uses */
    int common[MAXHOPS], nc = 0;
    for (int i = 0; i < np[0]; i++) {
        int all = 1;
        for (int f = 1; f < sc->nflows && all; f++) {
            int found = 0;
            for (int j = 0; j < np[f]; j++)
                found |= path[f][j] == path[0][i];
            all = found;
        }
        if (all) common[nc++] = path[0][i];
    }
    if (nc == 0) {
        snprintf(why, (size_t)len, "the flows share no link, so there is no common buffer");
        return -1;
    }
    int best = common[0];
    for (int i = 1; i < nc; i++)
        if (sc->links[common[i] / 2].rate_bps[common[i] % 2] <
            sc->links[best / 2].rate_bps[best % 2])
            best = common[i];
    int P = -1;
    for (int f = 0; f < sc->nflows; f++) {
        const struct tcp_params *t = &sc->flows[f].tcp;
        int p = t->packetSize_ + (t->useHeaders_ ? t->tcpip_base_hdr_size_ : 0);
        if (P >= 0 && p != P) {
            snprintf(why, (size_t)len, "flows have different packet sizes (%d and %d bytes)", P, p);
            return -1;
        }
        P = p;
    }
    /* every flow must be limited by the common queue: it is the slowest link on each path */
    double C0 = (double)sc->links[best / 2].rate_bps[best % 2];
    for (int f = 0; f < sc->nflows; f++)
        for (int j = 0; j < np[f]; j++)
            if ((double)sc->links[path[f][j] / 2].rate_bps[path[f][j] % 2] < C0) {
                snprintf(why, (size_t)len, "flow %s has a slower link than the shared one",
                         sc->flows[f].name);
                return -1;
            }
    b->link = best / 2;
    b->dir = best % 2;
    b->C0_bps = C0;
    b->B = sc->links[b->link].limit[b->dir];
    b->P_bytes = P;
    b->T0_s = rtt_prop(sc, common, nc, NULL, 0);
    double sumTi = 0;
    for (int f = 0; f < sc->nflows; f++) {
        b->Ti_s[f] = rtt_prop(sc, path[f], np[f], common, nc);
        sumTi += b->Ti_s[f];
    }
    double pps = C0 / 8.0 / P; /* bottleneck packets per second */
    b->Q = b->B + pps * b->T0_s + pps * sumTi / sc->nflows;
    return 0;
}

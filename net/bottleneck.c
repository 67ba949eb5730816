/* bottleneck.c: recognise the paper's Fig. 1 class (every flow's data crosses one shared
 * drop-tail queue) and derive the loss-surface parameters the analysis and the fluid model use.
 * T0 is the round-trip propagation of the links all flows share; Ti the rest of flow i's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "net/route.h"
#include "net/scenario.h"

/* The flows' data paths, one flat array: flow f's link directions are dirs[off[f] .. off[f+1]).
 * A shortest path visits a node at most once, so no path has more than nnodes - 1 hops. */
struct paths {
    int *dirs;
    size_t *off;
};
#define PATH(f) (ps->dirs + ps->off[f])
#define NP(f) ((int)(ps->off[(f) + 1] - ps->off[f]))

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

static int find(const struct scenario *sc, struct sc_bottleneck *b, const struct paths *ps,
                char *why, int len);
static int shape(const struct scenario *sc, struct sc_bottleneck *b, const struct paths *ps,
                 const int *common, int nc, char *why, int len);

/* every flow's data path into ps (0), or why not (-1) */
static int trace(const struct scenario *sc, struct paths *ps, char *why, int len)
{
    struct route rt;
    size_t cap = (size_t)sc->nnodes, used = 0;
    int *hop = malloc(cap * sizeof *hop);
    ps->off = malloc(((size_t)sc->nflows + 1) * sizeof *ps->off);
    ps->dirs = NULL;
    if (!hop || !ps->off || route_compute(&rt, sc) != 0) {
        free(hop);
        snprintf(why, (size_t)len, "out of memory");
        return -1;
    }
    int rc = 0;
    for (int f = 0; f < sc->nflows && rc == 0; f++) {
        int k = route_path(&rt, sc, sc->flows[f].src, sc->flows[f].dst, hop, (int)cap);
        int *grown = k < 0 ? NULL : realloc(ps->dirs, (used + (size_t)k + 1) * sizeof *grown);
        if (!grown) {
            rc = -1;
            if (k < 0)
                snprintf(why, (size_t)len, "flow %s has no route", sc->flows[f].name);
            else
                snprintf(why, (size_t)len, "out of memory");
            break;
        }
        ps->dirs = grown;
        ps->off[f] = used;
        memcpy(ps->dirs + used, hop, (size_t)k * sizeof *hop);
        used += (size_t)k;
    }
    ps->off[sc->nflows] = used;
    route_free(&rt);
    free(hop);
    return rc;
}

int scenario_bottleneck(const struct scenario *sc, struct sc_bottleneck *b, char *why, int len)
{
    memset(b, 0, sizeof *b);
    struct paths ps = {0};
    b->Ti_s = calloc((size_t)sc->nflows + 1, sizeof *b->Ti_s);
    int rc = -1;
    if (!b->Ti_s)
        snprintf(why, (size_t)len, "out of memory");
    else if (trace(sc, &ps, why, len) == 0)
        rc = find(sc, b, &ps, why, len);
    free(ps.dirs);
    free(ps.off);
    if (rc) scenario_bottleneck_free(b);
    return rc;
}

static int find(const struct scenario *sc, struct sc_bottleneck *b, const struct paths *ps,
                char *why, int len)
{
    /* link directions every flow's data path uses */
    int *common = malloc(((size_t)NP(0) + 1) * sizeof *common), nc = 0;
    if (!common) {
        snprintf(why, (size_t)len, "out of memory");
        return -1;
    }
    for (int i = 0; i < NP(0); i++) {
        int all = 1;
        for (int f = 1; f < sc->nflows && all; f++) {
            int found = 0;
            for (int j = 0; j < NP(f); j++)
                found |= PATH(f)[j] == PATH(0)[i];
            all = found;
        }
        if (all) common[nc++] = PATH(0)[i];
    }
    int rc = shape(sc, b, ps, common, nc, why, len);
    free(common);
    return rc;
}

/* the shared queue among the common link directions, and the loss-surface parameters */
static int shape(const struct scenario *sc, struct sc_bottleneck *b, const struct paths *ps,
                 const int *common, int nc, char *why, int len)
{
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
        for (int j = 0; j < NP(f); j++)
            if ((double)sc->links[PATH(f)[j] / 2].rate_bps[PATH(f)[j] % 2] < C0) {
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
        b->Ti_s[f] = rtt_prop(sc, PATH(f), NP(f), common, nc);
        sumTi += b->Ti_s[f];
    }
    double pps = C0 / 8.0 / P; /* bottleneck packets per second */
    b->Q = b->B + pps * b->T0_s + pps * sumTi / sc->nflows;
    return 0;
}

/* route.c: all-pairs next hops by Dijkstra from every destination over reversed edges. Ties go
 * to the lower link index, so routes never depend on memory layout. */
#include "net/route.h"

#include <math.h>
#include <stdlib.h>

#include "net/scenario.h"

static int dir_from(const struct sc_link *l, int dir)
{
    return dir ? l->b : l->a;
}
static int dir_to(const struct sc_link *l, int dir)
{
    return dir ? l->a : l->b;
}

int route_compute(struct route *rt, const struct scenario *sc)
{
    int n = sc->nnodes;
    rt->n = n;
    rt->next = malloc(sizeof *rt->next * (size_t)(n > 0 ? n * n : 1));
    double *dist = malloc(sizeof *dist * (size_t)(n > 0 ? n : 1));
    char *done = malloc((size_t)(n > 0 ? n : 1));
    if (!rt->next || !dist || !done) {
        free(rt->next);
        rt->next = NULL; /* the caller's cleanup frees it again otherwise */
        free(dist);
        free(done);
        return -1;
    }
    for (int i = 0; i < n * n; i++)
        rt->next[i] = -1;
    for (int dst = 0; dst < n; dst++) {
        for (int i = 0; i < n; i++) {
            dist[i] = INFINITY;
            done[i] = 0;
        }
        dist[dst] = 0;
        for (;;) {
            int u = -1;
            for (int i = 0; i < n; i++)
                if (!done[i] && dist[i] < INFINITY && (u < 0 || dist[i] < dist[u])) u = i;
            if (u < 0) break;
            done[u] = 1;
            /* relax every direction ending at u: its start node reaches dst via it */
            for (int l = 0; l < sc->nlinks; l++)
                for (int d = 0; d < 2; d++) {
                    const struct sc_link *lk = &sc->links[l];
                    if (dir_to(lk, d) != u) continue;
                    int v = dir_from(lk, d);
                    double nd = dist[u] + lk->cost;
                    if (nd < dist[v]) {
                        dist[v] = nd;
                        rt->next[v * n + dst] = 2 * l + d;
                    }
                }
        }
    }
    free(dist);
    free(done);
    return 0;
}

void route_free(struct route *rt)
{
    free(rt->next);
    rt->next = NULL;
}

int route_path(const struct route *rt, const struct scenario *sc, int from, int to, int *dirs,
               int max)
{
    int k = 0;
    for (int at = from; at != to;) {
        int d = route_next(rt, at, to);
        if (d < 0 || k == max) return -1;
        dirs[k++] = d;
        at = dir_to(&sc->links[d / 2], d % 2);
    }
    return k;
}

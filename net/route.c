/* route.c: next hops by Dijkstra from every router over reversed edges (route.h). The order in
 * which nodes are settled and edges relaxed is that of the plain O(n^2) all-pairs version this
 * replaced (smallest distance first, ties to the lower node index; the directions ending at a
 * node in link order; strict improvement only), so routes are the same, tie for tie. */
#include "net/route.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "net/scenario.h"

static int dir_from(const struct sc_link *l, int dir)
{
    return dir ? l->b : l->a;
}
static int dir_to(const struct sc_link *l, int dir)
{
    return dir ? l->a : l->b;
}

/* binary heap of (dist, node), smallest first, ties to the lower node */
struct hitem {
    double d;
    int v;
};
static int less(const struct hitem *a, const struct hitem *b)
{
    return a->d < b->d || (a->d == b->d && a->v < b->v);
}
static void hpush(struct hitem *h, int *n, struct hitem x)
{
    int i = (*n)++;
    while (i > 0 && less(&x, &h[(i - 1) / 2])) {
        h[i] = h[(i - 1) / 2];
        i = (i - 1) / 2;
    }
    h[i] = x;
}
static struct hitem hpop(struct hitem *h, int *n)
{
    struct hitem top = h[0], x = h[--*n];
    int i = 0;
    for (;;) {
        int c = 2 * i + 1;
        if (c >= *n) break;
        if (c + 1 < *n && less(&h[c + 1], &h[c])) c++;
        if (!less(&h[c], &x)) break;
        h[i] = h[c];
        i = c;
    }
    if (*n > 0) h[i] = x;
    return top;
}

void route_free(struct route *rt)
{
    free(rt->ri);
    free(rt->up);
    free(rt->peer);
    free(rt->comp);
    free(rt->tab);
    memset(rt, 0, sizeof *rt);
}

static int32_t *dup32(const int32_t *a, size_t n)
{
    int32_t *p = malloc((n ? n : 1) * sizeof *p);
    if (p && n) memcpy(p, a, n * sizeof *p);
    return p;
}

int route_clone(struct route *d, const struct route *s)
{
    size_t n = (size_t)s->n, nr = (size_t)s->nr;
    *d = *s;
    d->ri = dup32(s->ri, n);
    d->up = dup32(s->up, n);
    d->peer = dup32(s->peer, n);
    d->comp = dup32(s->comp, n);
    d->tab = dup32(s->tab, nr * nr);
    if (d->ri && d->up && d->peer && d->comp && d->tab) return 0;
    route_free(d);
    return -1;
}

int route_compute(struct route *rt, const struct scenario *sc)
{
    int n = sc->nnodes, nd = 2 * sc->nlinks;
    size_t n1 = (size_t)n + 1;
    memset(rt, 0, sizeof *rt);
    rt->n = n;
    rt->ri = malloc(n1 * sizeof *rt->ri);
    rt->up = malloc(n1 * sizeof *rt->up);
    rt->peer = malloc(n1 * sizeof *rt->peer);
    rt->comp = malloc(n1 * sizeof *rt->comp);
    /* the directions ending at each node, in direction order (CSR) */
    int *start = calloc(n1 + 1, sizeof *start), *in = malloc(((size_t)nd + 1) * sizeof *in);
    double *dist = malloc(n1 * sizeof *dist);
    char *done = malloc(n1);
    struct hitem *heap = malloc(((size_t)nd + n1) * sizeof *heap);
    int *deg = calloc(n1, sizeof *deg), *stack = malloc(n1 * sizeof *stack);
    int rc = -1;
    if (!rt->ri || !rt->up || !rt->peer || !rt->comp || !start || !in || !dist || !done || !heap ||
        !deg || !stack)
        goto out;
    for (int d = 0; d < nd; d++) {
        const struct sc_link *l = &sc->links[d / 2];
        start[dir_to(l, d % 2) + 1]++;
        deg[dir_from(l, d % 2)]++;
    }
    for (int i = 0; i < n; i++)
        start[i + 1] += start[i];
    {
        int *fill = malloc(n1 * sizeof *fill);
        if (!fill) goto out;
        memcpy(fill, start, (size_t)n * sizeof *fill);
        for (int d = 0; d < nd; d++)
            in[fill[dir_to(&sc->links[d / 2], d % 2)]++] = d;
        free(fill);
    }
    rt->nr = 0;
    for (int v = 0; v < n; v++) {
        rt->up[v] = rt->peer[v] = -1;
        rt->ri[v] = deg[v] > 1 ? rt->nr++ : -1;
    }
    for (int d = 0; d < nd; d++) {
        int v = dir_from(&sc->links[d / 2], d % 2);
        if (deg[v] == 1) rt->up[v] = d, rt->peer[v] = dir_to(&sc->links[d / 2], d % 2);
    }
    /* components, by depth-first search over both directions */
    for (int v = 0; v < n; v++)
        rt->comp[v] = -1;
    for (int s = 0; s < n; s++) {
        if (rt->comp[s] >= 0) continue;
        int top = 0;
        stack[top++] = s;
        rt->comp[s] = s;
        while (top) {
            int u = stack[--top];
            for (int k = start[u]; k < start[u + 1]; k++) {
                int v = dir_from(&sc->links[in[k] / 2], in[k] % 2);
                if (rt->comp[v] < 0) rt->comp[v] = s, stack[top++] = v;
            }
        }
    }
    size_t nr = (size_t)rt->nr;
    rt->tab = malloc((nr ? nr * nr : 1) * sizeof *rt->tab);
    if (!rt->tab) goto out;
    for (size_t i = 0; i < nr * nr; i++)
        rt->tab[i] = -1;
    for (int dst = 0; dst < n; dst++) {
        if (rt->ri[dst] < 0) continue;
        for (int i = 0; i < n; i++)
            dist[i] = INFINITY, done[i] = 0;
        dist[dst] = 0;
        int hn = 0;
        hpush(heap, &hn, (struct hitem){0, dst});
        while (hn) {
            struct hitem it = hpop(heap, &hn);
            int u = it.v;
            if (done[u] || it.d != dist[u]) continue;
            done[u] = 1;
            /* relax every direction ending at u: its start node reaches dst via it */
            for (int k = start[u]; k < start[u + 1]; k++) {
                const struct sc_link *lk = &sc->links[in[k] / 2];
                int v = dir_from(lk, in[k] % 2);
                double ndist = dist[u] + lk->cost;
                if (ndist < dist[v]) {
                    dist[v] = ndist;
                    if (rt->ri[v] >= 0)
                        rt->tab[(size_t)rt->ri[v] * nr + (size_t)rt->ri[dst]] = in[k];
                    hpush(heap, &hn, (struct hitem){ndist, v});
                }
            }
        }
    }
    rc = 0;
out:
    free(start);
    free(in);
    free(dist);
    free(done);
    free(heap);
    free(deg);
    free(stack);
    if (rc) route_free(rt);
    return rc;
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

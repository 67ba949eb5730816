/* route.h: static shortest-path routing, computed once from the topology (ns-2's static
 * routing with link costs, default 1). A link direction is numbered 2*link + dir, where dir 0 is
 * the link's from->to.
 *
 * Sized for many flows: a node with one link (a host) sends everything over it, and the way to
 * a host is the way to its one neighbour, so only nodes with two or more links (routers) get a
 * table, with one entry per router:
 *
 *   next hop from n to dst:  n == dst          -> -1
 *                            n a host          -> its link (if dst is reachable)
 *                            dst a host        -> the hop to dst's neighbour r, or dst's link
 *                                                 when n == r
 *                            both routers      -> tab[ri[n] * nr + ri[dst]]
 *
 * The tables are those of Dijkstra from every destination over reversed edges, ties to the lower
 * link index (routes never depend on memory layout), exactly what an all-pairs table gives. */
#ifndef TC_ROUTE_H
#define TC_ROUTE_H

#include <stdint.h>

struct scenario;

struct route {
    int n;         /* nodes */
    int nr;        /* routers */
    int32_t *ri;   /* per node: router index, or -1 for a host */
    int32_t *up;   /* per node: a host's link direction out (-1: none, an isolated node) */
    int32_t *peer; /* per node: a host's neighbour */
    int32_t *comp; /* per node: connected component */
    int32_t *tab;  /* nr * nr next hops between routers */
};

int route_compute(struct route *rt, const struct scenario *sc);
void route_free(struct route *rt);
int route_clone(struct route *dst, const struct route *src);

static inline int route_next(const struct route *rt, int from, int to)
{
    if (from == to || rt->comp[from] != rt->comp[to]) return -1;
    if (rt->ri[from] < 0) return rt->up[from];
    if (rt->ri[to] < 0) {
        int r = rt->peer[to];
        if (r == from) return rt->up[to] ^ 1; /* the host's link, towards it */
        to = r;
    }
    return rt->tab[(int64_t)rt->ri[from] * rt->nr + rt->ri[to]];
}

/* The link directions from `from` to `to`, at most max; returns the count or -1. */
int route_path(const struct route *rt, const struct scenario *sc, int from, int to, int *dirs,
               int max);

#endif

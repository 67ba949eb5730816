/* route.h: static shortest-path routing, computed once from the topology (ns-2's static
 * routing with link costs, default 1). A link direction is numbered 2*link + dir, where dir 0 is
 * the link's from->to. */
#ifndef TC_ROUTE_H
#define TC_ROUTE_H

#include <stdint.h>

struct scenario;

struct route {
    int n;
    int32_t *next; /* next[from * n + to]: outgoing link direction, -1 if unreachable/self */
};

int route_compute(struct route *rt, const struct scenario *sc);
void route_free(struct route *rt);
static inline int route_next(const struct route *rt, int from, int to)
{
    return rt->next[from * rt->n + to];
}
/* The link directions from `from` to `to`, at most max; returns the count or -1. */
int route_path(const struct route *rt, const struct scenario *sc, int from, int to, int *dirs,
               int max);

#endif

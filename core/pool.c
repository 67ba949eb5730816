/* pool.c: free-list packet pool (diagram in pool.h). */
#include "core/pool.h"

#include <stdlib.h>
#include <string.h>

static void thread_free(struct pool *p, int32_t from)
{
    for (int32_t i = p->cap - 1; i >= from; i--) {
        p->pk[i].next = p->free;
        p->free = i;
    }
}

int pool_init(struct pool *p, int32_t cap)
{
    memset(p, 0, sizeof *p);
    p->pk = calloc((size_t)cap, sizeof *p->pk);
    if (!p->pk) return -1;
    p->cap = cap;
    p->free = -1;
    thread_free(p, 0);
    return 0;
}

void pool_free(struct pool *p)
{
    free(p->pk);
    free(p->sack);
    memset(p, 0, sizeof *p);
}

int pool_clone(struct pool *d, const struct pool *s)
{
    *d = *s;
    d->pk = malloc(sizeof *d->pk * (size_t)s->cap);
    if (!d->pk) return -1;
    memcpy(d->pk, s->pk, sizeof *d->pk * (size_t)s->cap);
    d->sack = NULL;
    if (s->sack_cap) {
        d->sack = malloc(sizeof *d->sack * (size_t)s->sack_cap);
        if (!d->sack) {
            free(d->pk);
            d->pk = NULL;
            return -1;
        }
        memcpy(d->sack, s->sack, sizeof *d->sack * (size_t)s->sack_cap);
    }
    return 0;
}

struct pkt_sack *pool_sack(struct pool *p, int32_t i)
{
    if (i >= p->sack_cap) {
        struct pkt_sack *t = realloc(p->sack, sizeof *t * (size_t)p->cap);
        if (!t) return NULL;
        memset(t + p->sack_cap, 0, sizeof *t * (size_t)(p->cap - p->sack_cap));
        p->sack = t;
        p->sack_cap = p->cap;
    }
    return &p->sack[i];
}

int32_t pool_get(struct pool *p)
{
    if (p->free < 0) {
        int32_t old = p->cap;
        if (old >= POOL_MAX_PACKETS) return -1;
        struct packet *pk = realloc(p->pk, sizeof *pk * (size_t)old * 2);
        if (!pk) return -1;
        memset(pk + old, 0, sizeof *pk * (size_t)old);
        p->pk = pk;
        p->cap = old * 2;
        thread_free(p, old);
    }
    int32_t i = p->free;
    p->free = p->pk[i].next;
    p->used++;
    return i;
}

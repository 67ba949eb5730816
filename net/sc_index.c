/* sc_index.c: see sc_index.h. */
#include "net/sc_index.h"

#include <stdlib.h>

uint64_t sc_index_hash_str(const char *s)
{
    uint64_t h = 1469598103934665603ULL; /* FNV-1a */
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 1099511628211ULL;
    }
    return h;
}

int sc_index_find(const struct sc_index *x, uint64_t h, int (*same)(const void *ctx, int i),
                  const void *ctx)
{
    if (!x->slot) return -1;
    for (uint32_t k = (uint32_t)h & x->mask;; k = (k + 1) & x->mask) {
        if (!x->slot[k]) return -1;
        if (x->hash[k] == h && same(ctx, x->slot[k] - 1)) return x->slot[k] - 1;
    }
}

static int put(struct sc_index *x, uint64_t h, int i)
{
    uint32_t k = (uint32_t)h & x->mask;
    while (x->slot[k])
        k = (k + 1) & x->mask;
    x->slot[k] = i + 1;
    x->hash[k] = h;
    return 0;
}

int sc_index_add(struct sc_index *x, uint64_t h, int i)
{
    if (!x->slot || 2 * (uint64_t)(x->n + 1) > (uint64_t)x->mask + 1) {
        uint32_t cap = x->slot ? 2 * (x->mask + 1) : 64;
        struct sc_index y = {calloc(cap, sizeof *y.slot), calloc(cap, sizeof *y.hash), cap - 1,
                             x->n};
        if (!y.slot || !y.hash) {
            free(y.slot);
            free(y.hash);
            return -1;
        }
        if (x->slot)
            for (uint32_t k = 0; k <= x->mask; k++)
                if (x->slot[k]) put(&y, x->hash[k], x->slot[k] - 1);
        sc_index_free(x);
        *x = y;
    }
    put(x, h, i);
    x->n++;
    return 0;
}

void sc_index_free(struct sc_index *x)
{
    free(x->slot);
    free(x->hash);
    x->slot = NULL;
    x->hash = NULL;
    x->mask = 0;
    x->n = 0;
}

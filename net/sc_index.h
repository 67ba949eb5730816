/* sc_index.h: a hash index from names (or integer keys) to indices, for the scenario parser:
 * looking a node up among 10^6 by name must not scan them all. Open addressing, linear probing;
 * the table stores indices only and asks the caller for the key of an index. */
#ifndef TC_SC_INDEX_H
#define TC_SC_INDEX_H

#include <stdint.h>

struct sc_index {
    int32_t *slot; /* index + 1, 0: empty */
    uint64_t *hash;
    uint32_t mask;
    int n;
};

uint64_t sc_index_hash_str(const char *s);
/* The index whose key has hash h and satisfies same(ctx, index), or -1. */
int sc_index_find(const struct sc_index *x, uint64_t h, int (*same)(const void *ctx, int i),
                  const void *ctx);
int sc_index_add(struct sc_index *x, uint64_t h, int i); /* 0, -1 out of memory */
void sc_index_free(struct sc_index *x);

#endif

/* pool.h: the packet pool. Packets are referred to by index, never by pointer, so a whole
 * simulation can be copied.
 *
 *   pk[]:  [ 0 ][ 1 ][ 2 ][ 3 ][ 4 ][ 5 ] ...
 *            in   free  in   in  free  in        free list: free -> 4 -> 1 -> -1
 *                  ^_________________|           (threaded through pk[i].next)
 *
 * The array grows by doubling only when every packet is in use; in the steady state of a run
 * no packet is ever malloc'ed.
 *
 * An ACK's SACK blocks (ns-2 hdr_tcp sa_left/sa_right) live in a side table, sack[i] for
 * packet i, allocated only when a SACK receiver first writes one (pool_sack): the packet
 * itself keeps its 40 bytes, and runs without SACK never touch the table. pk[i].nsack says how
 * many of sack[i]'s blocks the packet carries (0: none; the table entry is then stale). */
#ifndef TC_POOL_H
#define TC_POOL_H

#include <stdint.h>

#include "core/time.h"

enum pkt_type { PKT_DATA = 0, PKT_ACK = 1 };
enum { PKT_F_CONG_ACTION = 1 }; /* ns-2 cong_action_: first new packet after a window cut */
enum { PKT_MAXSACK = 3 };       /* ns-2.35's NSA: SACK blocks a TCP header can carry */

/* SACK blocks: [left[k], right[k]) in packets, as ns-2's sa_left(k), sa_right(k) */
struct pkt_sack {
    int32_t left[PKT_MAXSACK], right[PKT_MAXSACK];
};

struct packet {
    int32_t seqno;    /* data: sequence number; ack: cumulative ack */
    int32_t size;     /* bytes on the wire */
    int16_t flow;     /* flow index (0-based) */
    int8_t type;      /* enum pkt_type */
    int8_t flags;     /* PKT_F_*: ns-2 hdr_flags we model */
    int16_t src, dst; /* node indices */
    tc_time ts;       /* sender's timestamp (ns-2 tcph->ts()) */
    int64_t uid;      /* ns-2 style unique id, for traces */
    int32_t next;     /* free-list link */
    int8_t nsack;     /* SACK blocks carried (in pool.sack[i]); in what was padding */
};
_Static_assert(sizeof(struct packet) <= 40, "a packet stays 40 bytes: the per-packet path");
/* Node and flow indices travel in packets as int16_t (node ids also in a link's ring entries,
 * net/link.h), so a scenario has fewer of each than this: the parser refuses more
 * (net/scenario.c; docs/scenarios.md "Size"). */
#define PKT_MAX_NODES INT16_MAX
#define PKT_MAX_FLOWS INT16_MAX

/* At most this many packets at once (10 GB of them): a link's ring entry holds the index in 28
 * bits (net/link.h); beyond it pool_get fails as out of memory. */
#define POOL_MAX_PACKETS (1 << 28)

struct pool {
    struct packet *pk;
    int32_t cap, free, used;
    struct pkt_sack *sack; /* side table, sack_cap entries (0 until a SACK receiver writes) */
    int32_t sack_cap;
};

int pool_init(struct pool *p, int32_t cap);
void pool_free(struct pool *p);
int pool_clone(struct pool *dst, const struct pool *src);
int32_t pool_get(struct pool *p); /* index of a fresh packet, -1 on OOM */
/* packet i's SACK table entry, the table grown to the pool's size if needed; NULL on OOM */
struct pkt_sack *pool_sack(struct pool *p, int32_t i);
static inline void pool_put(struct pool *p, int32_t i)
{
    p->pk[i].next = p->free;
    p->free = i;
    p->used--;
}

#endif

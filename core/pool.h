/* pool.h: the packet pool. Packets are referred to by index, never by pointer, so a whole
 * simulation can be copied.
 *
 *   pk[]:  [ 0 ][ 1 ][ 2 ][ 3 ][ 4 ][ 5 ] ...
 *            in   free  in   in  free  in        free list: free -> 4 -> 1 -> -1
 *                  ^_________________|           (threaded through pk[i].next)
 *
 * The array grows by doubling only when every packet is in use; in the steady state of a run
 * no packet is ever malloc'ed. */
#ifndef TC_POOL_H
#define TC_POOL_H

#include <stdint.h>

#include "core/time.h"

enum pkt_type { PKT_DATA = 0, PKT_ACK = 1 };
enum { PKT_F_CONG_ACTION = 1 }; /* ns-2 cong_action_: first new packet after a window cut */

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
};

struct pool {
    struct packet *pk;
    int32_t cap, free, used;
};

int pool_init(struct pool *p, int32_t cap);
void pool_free(struct pool *p);
int pool_clone(struct pool *dst, const struct pool *src);
int32_t pool_get(struct pool *p); /* index of a fresh packet, -1 on OOM */
static inline void pool_put(struct pool *p, int32_t i)
{
    p->pk[i].next = p->free;
    p->free = i;
    p->used--;
}

#endif

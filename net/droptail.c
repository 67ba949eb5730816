/* droptail.c: ns-2.35's Queue/DropTail: a FIFO that drops an arrival when it would make
 * limit_ packets waiting (net/queue.h: droptail_admits). No state beyond the link's limit_. */
#include "core/pool.h"
#include "net/link.h"
#include "net/queue.h"

static int admit(struct sim *s, struct linkdir *l, void *q, const struct packet *p, int waiting)
{
    (void)s, (void)q, (void)p;
    return droptail_admits(waiting, l->limit);
}

const struct queue_ops droptail_ops = {
    .name = "Queue/DropTail",
    .size = 0,
    .fifo = 1,
    .admit = admit,
};

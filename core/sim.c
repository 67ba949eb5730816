/* sim.c: what the shared runtime does itself: fresh packets. (Building and running a
 * simulation is the engine's: engine/sim.c.) */
#include "core/sim.h"

int32_t sim_new_packet(struct sim *s)
{
    int32_t i = pool_get(&s->pool);
    if (i < 0) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        return -1;
    }
    struct packet *p = &s->pool.pk[i];
    p->flags = 0;
    p->nsack = 0;
    p->uid = s->uid++; /* every other field is set by the sender */
    return i;
}

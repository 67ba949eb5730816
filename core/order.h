/* order.h: the one rule for the order of events, used by the scheduler's heap (core/sched.c),
 * the event loop's line-free instants (engine/sim.c) and the links (net/link.c).
 *
 * ns-2.35's Scheduler runs events by their double-precision time and, at an equal double time,
 * in the order they were scheduled (FIFO by its event uid). tcpchaos keeps exact integer time,
 * so an event's key is
 *
 *   (exact time, clk, stamp, seq)
 *
 * exact time first; then `clk`, the event's time as ns-2's double clock computes it, which
 * reproduces ns-2's order where two exactly equal times differ in their last bits in ns-2;
 * then ns-2's FIFO rule: `stamp`, the time at which the event was scheduled, and `seq`, the
 * global scheduling counter (docs/ns2-compatibility.md). A full tie does not arise between
 * different events (no two share a seq); callers make the order total by event id. */
#ifndef TC_ORDER_H
#define TC_ORDER_H

#include <stdint.h>

#include "core/time.h"

/* An event key with its exact time in ticks (ns * sched.div + sub, core/sched.h). */
struct ev_key {
    int64_t ticks;
    double clk;
    tc_time stamp;
    uint64_t seq;
};

/* Of two events at one exact time, does (clk_a, stamp_a, seq_a) run first? */
static inline int ev_tie_before(double clk_a, tc_time stamp_a, uint64_t seq_a, double clk_b,
                                tc_time stamp_b, uint64_t seq_b)
{
    if (clk_a != clk_b) return clk_a < clk_b;
    if (stamp_a != stamp_b) return stamp_a < stamp_b;
    return seq_a < seq_b;
}

/* a < b in event order */
static inline int ev_before(const struct ev_key *a, const struct ev_key *b)
{
    if (a->ticks != b->ticks) return a->ticks < b->ticks;
    return ev_tie_before(a->clk, a->stamp, a->seq, b->clk, b->stamp, b->seq);
}

#endif

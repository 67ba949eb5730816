/* sim.h: the runtime every layer of a running simulation shares: the clock, the scheduler, the
 * packet pool, the agents (behind core/agent.h's table) and the observers. `struct sim` owns
 * every piece of state, with no global mutable state anywhere, so a running simulation can be
 * deep-copied (engine/sim.h: sim_clone) and the copies continue identically unless changed.
 *
 * Layers: core/ (this) <- net/ (links, queues, routing: net/link.h) <- tcp/ (agents) <-
 * engine/ (building a simulation from a scenario, the event loop, state, summary, traces).
 * The network objects struct sim holds are opaque here; core/ includes nothing above it.
 *
 * Observers (the loss/cwnd writers, the ns-2 trace writer) are plain callbacks: data flows one
 * way, from the simulation out to the event streams. */
#ifndef TC_SIM_H
#define TC_SIM_H

#include <stdint.h>

#include "core/agent.h"
#include "core/pool.h"
#include "core/rng.h"
#include "core/sched.h"

/* Scheduler event kinds: EV_DELIVER (owner: a link direction), EV_TIMER (owner: an agent; its
 * ops->timer gets the event id), EV_START/EV_STOP (owner: an agent), EV_SAMPLE, EV_END. */
enum ev_kind { EV_DELIVER, EV_TIMER, EV_START, EV_STOP, EV_SAMPLE, EV_END };

struct scenario; /* net/scenario.h */
struct route;    /* net/route.h */
struct linkdir;  /* net/link.h */

struct sim;
struct sim_hooks {
    void *ctx;
    /* a packet was dropped by direction d (called before it is freed) */
    void (*drop)(void *ctx, const struct sim *s, int d, const struct packet *p);
    /* flow f assigned cwnd_ (ns-2 traces every assignment) */
    void (*cwnd)(void *ctx, const struct sim *s, int f);
    /* queue event on direction d: '+' arrival, '-' departure, 'r' delivery, 'd' drop */
    void (*queue)(void *ctx, const struct sim *s, char what, int d, const struct packet *p);
    /* the sample grid (--cwnd DT) ticked */
    void (*sample)(void *ctx, const struct sim *s);
};

struct sim {
    const struct scenario *sc; /* not owned; immutable while running */
    tc_time now;               /* ns; the exact time is now + now_sub / sched.div ns */
    int32_t now_sub;
    double now_clk;    /* now as ns-2's double clock holds it */
    tc_time cur_stamp; /* key of the event being processed, for equal-time order */
    uint64_t cur_seq;
    tc_time end; /* the scenario's duration */
    struct sched sched;
    struct pool pool;
    struct route *route;
    int ndirs, nflows;
    struct linkdir *dirs; /* 2 * nlinks: direction 2l is link l's from->to */
    struct agent *agents; /* 2 * nflows: agent_of(flow, role) */
    uint64_t *flow_drops; /* data packets of each flow dropped by a queue */
    int ev_end, ev_sample;
    int *pend, npend; /* directions with a pending line-free instant: a heap (net/link.c) */
    tc_time sample_dt;
    int64_t uid; /* ns-2 packet uid counter */
    uint64_t events;
    int stopped; /* 1: the end was reached; -1: out of memory */
    /* 1: every ns-2 clock value is the exact image of its integer time (no double-clock
     * rounding drift; equal times tie-break by stamp and seq only). For exact recurrence
     * (tcpchaos orbit --clock integer); 0, ns-2.35's clock, is the default. */
    int int_clock;
    /* ns-2's default RNG after the agents' boot_time_ draws: what RED's Random::uniform()
     * draws from (net/red.c). Part of the canonical state when a discipline draws (rng_live). */
    struct rng rng;
    int rng_live;
    struct sim_hooks hooks;
};

/* An exact instant in ticks (ns * sched.div) as a double clock value (int_clock mode). */
static inline double sim_ticks_clk(const struct sim *s, int64_t ticks)
{
    return (double)ticks / (double)s->sched.div / 1e9;
}

int32_t sim_new_packet(struct sim *s); /* fresh packet with a uid; -1 (and stopped) on OOM */

/* Hand packet pkt to agent i (it owns pkt from then on). */
static inline void sim_agent_recv(struct sim *s, int i, int32_t pkt)
{
    const struct agent *a = &s->agents[i];
    a->ops->recv(s, a->st, pkt);
}

#endif

/* sim.h: a simulation. `struct sim` owns every piece of state (scheduler, packet pool, links,
 * agents), with no global mutable state anywhere, so a running simulation can be deep-copied
 * with sim_clone() and the copies continue identically unless changed.
 *
 * Observers (the loss/cwnd writers, the ns-2 trace writer) are plain callbacks: data flows one
 * way, from the simulation out to the event streams. */
#ifndef TC_SIM_H
#define TC_SIM_H

#include <stdint.h>

#include "core/pool.h"
#include "core/sched.h"
#include "net/link.h"
#include "net/route.h"
#include "net/scenario.h"
#include "tcp/sink.h"
#include "tcp/tcp.h"

enum ev_kind { EV_DELIVER, EV_RTX, EV_START, EV_STOP, EV_SAMPLE, EV_END };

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
    struct sched sched;
    struct pool pool;
    struct route route;
    int ndirs, nflows;
    struct linkdir *dirs; /* 2 * nlinks: direction 2l is link l's from->to */
    struct tcp *tcp;      /* one sender per flow */
    struct sink *sink;    /* one sink per flow */
    int ev_end, ev_sample;
    int *pend, npend; /* directions with a pending line-free instant (net/link.h) */
    tc_time sample_dt;
    int64_t uid; /* ns-2 packet uid counter */
    uint64_t events;
    int stopped;
    /* 1: every ns-2 clock value is the exact image of its integer time (no double-clock
     * rounding drift; equal times tie-break by stamp and seq only). For exact recurrence
     * (tcpchaos orbit --clock integer); 0, ns-2.35's clock, is the default. */
    int int_clock;
    struct sim_hooks hooks;
};

/* An exact instant in ticks (ns * sched.div) as a double clock value (int_clock mode). */
static inline double sim_ticks_clk(const struct sim *s, int64_t ticks)
{
    return (double)ticks / (double)s->sched.div / 1e9;
}

int sim_init(struct sim *s, const struct scenario *sc);
void sim_free(struct sim *s);
int sim_clone(struct sim *dst, const struct sim *src); /* hooks are copied as they are */
/* Run until the end of the scenario or time `until` (whichever first); 1 when ended. */
int sim_run(struct sim *s, tc_time until);
/* Enable the sampling grid: hooks.sample fires every dt from 0. */
void sim_sample_every(struct sim *s, tc_time dt);
/* Inject a packet at node n (an agent's send): route and enqueue it. */
void sim_send(struct sim *s, int node, int32_t pkt);
/* A packet arrived at node n over direction d (-1: from a local agent). */
void sim_node_recv(struct sim *s, int n, int32_t pkt);
int32_t sim_new_packet(struct sim *s); /* fresh packet with a uid; -1 on OOM */

#endif

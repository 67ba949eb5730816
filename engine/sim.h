/* sim.h (engine): building a simulation from a scenario, running it, copying it. The engine
 * owns struct sim (core/sim.h) and everything in it: scheduler, packet pool, links with their
 * queues (net/), agents (tcp/, created by type from tcp/agents.c); it dispatches events
 * through the agents' and queues' tables and knows no agent's insides. */
#ifndef TC_ENGINE_SIM_H
#define TC_ENGINE_SIM_H

#include "core/sim.h"
#include "core/state.h"
#include "net/link.h"
#include "net/route.h"
#include "net/scenario.h"

int sim_init(struct sim *s, const struct scenario *sc);
void sim_free(struct sim *s);
int sim_clone(struct sim *dst, const struct sim *src); /* hooks are copied as they are */
/* Run until the end of the scenario or time `until` (whichever first); 1 when ended. */
int sim_run(struct sim *s, tc_time until);
/* Enable the sampling grid: hooks.sample fires every dt from now. */
void sim_sample_every(struct sim *s, tc_time dt);
/* Serialise s's whole dynamic state into b (core/state.h). 0, or -1 on ENOMEM. */
int state_serialize(const struct sim *s, struct state_buf *b);

/* Flow f's sender window, through its agent table (0 / no-op for agents without one). */
static inline double sim_cwnd(const struct sim *s, int f)
{
    const struct agent *a = &s->agents[agent_of(f, AGENT_SENDER)];
    return a->ops->cwnd ? a->ops->cwnd(a->st) : 0;
}
static inline int sim_ssthresh(const struct sim *s, int f)
{
    const struct agent *a = &s->agents[agent_of(f, AGENT_SENDER)];
    return a->ops->ssthresh ? a->ops->ssthresh(a->st) : 0;
}
static inline void sim_set_cwnd(struct sim *s, int f, double w)
{
    const struct agent *a = &s->agents[agent_of(f, AGENT_SENDER)];
    if (a->ops->set_cwnd) a->ops->set_cwnd(s, a->st, w);
}
/* Flow f's statistics: its sender's and receiver's (core/agent.h). */
void sim_flow_stats(const struct sim *s, int f, struct agent_stats *st);

#endif

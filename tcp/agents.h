/* agents.h: the agent types a scenario can name (tcp/agents.c), one table line each. */
#ifndef TC_AGENTS_H
#define TC_AGENTS_H

#include "core/agent.h"

struct sim;
struct sc_flow;

struct agent_type {
    const char *name; /* ns-2 class */
    int role;         /* AGENT_SENDER or AGENT_RECEIVER */
    const struct agent_ops *ops;
    /* Initialise the state block a (ops->size bytes, zeroed) as flow f's agent of this role;
     * boot: the sender's boot_time_ (engine/sim.c draws it as ns-2 does); arg: the line's.
     * -1 on OOM. */
    int (*init)(struct sim *s, void *a, int f, const struct sc_flow *fl, double boot,
                const void *arg);
    const void *arg; /* e.g. a sender's struct tcp_variant */
};

const struct agent_type *agent_type_find(const char *name, int role); /* NULL if none */

#endif

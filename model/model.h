/* model.h: the embedded fluid+phase model (docs/model.md). Time advances in slots of
 * tau = P/C0 (one bottleneck service time); windows follow the fluid ODE between discrete
 * events, and at the loss surface an attributed packet process and a winner rule decide who
 * loses. All state is in struct model (no globals): its per-flow arrays and the scratch of its
 * steps are one block sized from the scenario at model_init (nothing is allocated while it
 * runs); model_copy makes an independent copy, model_free releases it. */
#ifndef TC_MODEL_H
#define TC_MODEL_H

#include <stdint.h>

#include "engine/summary.h"
#include "model/model_params.h"
#include "model/model_setup.h"
#include "net/scenario.h"

enum model_mode {
    MF_OFF,      /* not started (or stopped) */
    MF_SS,       /* slow start: dw/dt = w/RTT */
    MF_CA,       /* congestion avoidance: dw/dt = 1/RTT */
    MF_RECOVERY, /* fast recovery: window frozen, still w packets in flight */
    MF_STALL     /* waiting for the retransmission timer: nothing in flight */
};

struct model_flow {
    enum model_mode mode;
    int ssthresh;
    int64_t notify;     /* slot the pending drop(s) are noticed, -1: none */
    int64_t first_drop; /* slot of the pending episode's first drop */
    int64_t leave;      /* slot recovery ends, -1: none */
    int64_t timeout;    /* slot the retransmission timer fires, -1: none */
    int ep_drops;       /* drops in the pending episode */
    int ep_timeout;     /* this episode ends in a timeout */
    int started;
    int64_t last_timeout; /* slot of the last timeout, -1: none */
    int backoff;          /* timer multiplier (1, 2, 4, ...) */
    uint64_t sent;        /* packets counted up to the anchor */
    double area;          /* integral of w dt up to the current node, packet*s */
    double active_s;
    struct flow_stats st;
};

/* Hooks: called in simulated-time order. w[] is every flow's window at that instant. */
struct model_hooks {
    void *ctx;
    void (*loss)(void *ctx, tc_time t, int flow, long seqno, const double *w);
    void (*change)(void *ctx, tc_time t, int flow, double w, int ssthresh);
    void (*sample)(void *ctx, tc_time t, const double *w);
};

struct model_cubic {
    double c[4];
};

/* A slope f(w) of the window ODE and the backlog solved for it (model.c's memo). */
struct model_slope {
    int ok;
    enum model_mode *md; /* n each */
    double *w, *dw, b;
};

/* Scratch for the steps (n entries each, one per use, so that no step's scratch is another's
 * that it calls): part of the model's block, not of its state. */
struct model_ws {
    double *b_w1, *b_d0, *b_d1;          /* model.c build() */
    double *node_w, *fin_w, *pw, *pwnew; /* model_node, model_finish, model_perturb */
    double *x, *k1, *k2, *k3, *k4, *y;   /* fluid.c */
    double *smp_w, *test_w, *run_w;      /* model_run.c samples, zone tests, node end */
    double *slot_w, *slot_w1, *slot_pre; /* model_run.c one_slot() */
    double *sl_wnew;                     /* model_slot.c */
    int64_t *sl_a, *z_a, *z_b;           /* model_slot.c arrivals, model_zone.c counts */
    int *sl_drops;                       /* model_slot.c */
    enum model_mode *z_md;               /* model_zone.c */
    struct model_band *z_band;           /* model_zone.c */
};

struct model {
    struct model_setup su;
    struct model_params p;
    struct model_hooks hooks;
    tc_time sample_dt;   /* 0: no samples */
    int64_t next_sample; /* index of the next sample */
    int64_t n;           /* current slot */
    int64_t node;        /* slot of the current integration node */
    /* per flow (su.n entries each), in the block `mem` */
    double *wn;           /* windows at the node */
    enum model_mode *seg; /* modes since the node (for the segment's accounting) */
    /* w_i(node + u) = c[0] + u(c[1] + u(c[2] + u c[3])), c = cub[i].c, 0 <= u <= macro: the
     * cubic Hermite through the node and one Runge-Kutta step of `macro` slots ahead (built at
     * each node); a flow's four coefficients side by side, as they are read. */
    struct model_cubic *cub;
    int64_t span; /* slots to the next node (macro, or less at a kink) */
    int stale;    /* windows jumped since the zone test: test again */
    struct model_flow *f;
    double *d;    /* su.D[i] / su.tau (set by model_init): the queue solver's */
    int *by_rank; /* the flow of each winner rank (the inverse of su.rank) */
    /* 1 / (d[i] + level) for the zone tests' three levels (0, B - overflow, B): fluid_at_least
     * decides from these products when the sum is clear of 1 (model_init) */
    double level[3], *recip[3];
    /* f at the last Runge-Kutta step's far end [0] and at the last node [1]: a pure cache,
     * keyed by the windows' bits and the modes (su and p are fixed after model_init) */
    struct model_slope memo[2];
    uint64_t losses, slots_stepped, nodes;
    int qon;                /* the discrete queue of the near-full zone is running (switch queue) */
    int64_t qlen;           /* its packets waiting */
    int64_t max_q;          /* longest discrete queue */
    int64_t next_ev;        /* cache of model_next_event() */
    struct queue_stats q;   /* at nodes (the same with and without the fast path) */
    struct flow_stats *fst; /* model_stats's per-flow figures */
    struct model_ws ws;
    void *mem;        /* the block: su's arrays and names, the per-flow state, the scratch */
    size_t mem_bytes; /* its size */
};

/* m from su (copied: release su with model_setup_free as usual). 0, or -1 out of memory (m is
 * then empty: model_free is a no-op). */
int model_init(struct model *m, const struct model_setup *su, const struct model_params *p);
/* dst: an independent copy of src (its own block; hooks copied). 0, or -1 out of memory. */
int model_copy(struct model *dst, const struct model *src);
void model_free(struct model *m);
/* Advance to slot min(until, end). */
void model_run(struct model *m, int64_t until);
/* Windows at slot s (node <= s <= node + span): a pure function of the node. */
void model_node(struct model *m); /* build the node's cubic from wn[] */
void model_windows(const struct model *m, int64_t s, double *w);
/* w[i] += dw[i] at the current slot for every started flow (a new node); no-op if all 0. */
void model_perturb(struct model *m, const double *dw);
/* The dynamic state of a and b is identical (same slot, windows, modes, timers, queue). */
int model_same_state(const struct model *a, const struct model *b);
/* Close the last segment at the end of the run (call once, after model_run to the end). */
void model_finish(struct model *m);
/* st->queues points into m (one entry: the bottleneck); no summary_release needed. */
void model_stats(struct model *m, struct run_stats *st);

#endif

/* chaos_engine.h: what an experiment needs from a simulation, for either engine (the packet
 * simulator or the fluid+phase model): clone, perturb windows, step to the next loss event,
 * read windows, compare states. One code path per experiment works on both. */
#ifndef TC_CHAOS_ENGINE_H
#define TC_CHAOS_ENGINE_H

#include <stddef.h>
#include <stdint.h>

#include "chaos/chaos.h"
#include "net/scenario.h"

struct chaos_engine;

struct chaos_eng_ops {
    const char *name; /* "packet" | "model" */
    /* dst: an independent copy of src, continuing identically; no recorder attached */
    int (*clone)(struct chaos_engine *dst, const struct chaos_engine *src);
    void (*free)(struct chaos_engine *e);
    void (*attach)(struct chaos_engine *e, struct chaos_rec *r); /* r NULL: no hooks */
    void (*perturb)(struct chaos_engine *e, const double *dw);   /* w[f] += dw[f] now */
    int (*run)(struct chaos_engine *e, tc_time until);           /* 1: ended */
    /* Step until r (attached) recorded a loss instant (0), or ended / past until (1). */
    int (*next_loss)(struct chaos_engine *e, const struct chaos_rec *r, tc_time until);
    tc_time (*now)(const struct chaos_engine *e);
    void (*windows)(const struct chaos_engine *e, double *w);
    int (*same)(const struct chaos_engine *a, const struct chaos_engine *b); /* dynamic state */
    uint64_t (*halvings)(const struct chaos_engine *e, int f); /* fast retransmits + timeouts */
    tc_time (*next_time)(const struct chaos_engine *e);        /* next instant; TC_NEVER: ended */
};

struct chaos_engine {
    const struct chaos_eng_ops *ops;
    int nflows;
    void *impl; /* struct sim or struct model */
};

/* A fresh engine at t = 0 (model != 0: the fluid+phase model). 0; -1 bad input (err says
 * why, e.g. the scenario is outside the model's class); -2 out of memory. */
int chaos_eng_open(struct chaos_engine *e, const struct scenario *sc, int model, char *err,
                   size_t len);
int chaos_eng_open_sim(struct chaos_engine *e, const struct scenario *sc);
int chaos_eng_open_model(struct chaos_engine *e, const struct scenario *sc, char *err, size_t len);
/* |w_a - w_b| (Euclidean); per-flow differences b - a into d (may be NULL). */
double chaos_eng_distance(const struct chaos_engine *a, const struct chaos_engine *b, double *d);

#endif

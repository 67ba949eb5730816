/* model_impl.h: the model's internal steps, shared by its source files (not an API). */
#ifndef TC_MODEL_IMPL_H
#define TC_MODEL_IMPL_H

#include "model/model.h"

/* A congestion-avoidance window's integer band [fl, fl + 1) and the attributed count before it
 * (model_zone.c). */
struct model_band {
    double fl;
    int64_t base;
};

/* Attributed packet process: cumulative packets sent while the window grew to w. CA: one per
 * multiple of 1/[w] crossed plus one extra at each integer (ns-2's +1/cwnd per ACK); SS: two
 * per integer (one per ACK plus the window increase). Differences give per-slot sends. */
int64_t model_attr_count(enum model_mode md, double w);
/* Packets flow i sends in a slot whose windows go from w0 to w1. */
int64_t model_attr_sends(enum model_mode md, double w0, double w1);

/* Close the segment [node, s] (sent, window area) with the windows w at s, then make s the new
 * node with windows wnew. */
void model_reanchor(struct model *m, int64_t s, const double *w, const double *wnew);
/* Scheduled discrete events of slot n (start, notification, recovery end, timeout, slow-start
 * exit). w: windows at n, updated in place. Returns 1 if anything changed. */
int model_events(struct model *m, int64_t n, double *w);
/* Earliest scheduled event slot, or INT64_MAX (cached; model_schedule recomputes it). */
int64_t model_next_event(const struct model *m);
void model_schedule(struct model *m);
/* The loss surface in slot n (w0: windows at n, w1: at n + 1). Updates w0 in place for
 * immediate halvings; returns 1 if a window changed. */
int model_slot_losses(struct model *m, int64_t n, double *w0, const double *w1);
/* Slots m->n.. up to `to` that only move the zone's queue (see model_zone.c): runs them and
 * leaves m->n at the first slot that needs one_slot(). Preconditions: zone on, not stale,
 * queue switch on, no event or sample before `to`. It stops after a slot whose end reaches a
 * slow-starting flow's ssthresh (the exit is one_slot()'s, in the next slot). */
int64_t model_zone_run(struct model *m, int64_t to);
/* A flow reacts to its drops in slot n. w: windows, changed in place. Returns 1 if changed. */
int model_on_drops(struct model *m, int64_t n, int i, int drops, double *w);
/* Reno halving to the integer part (precisionReduce_ false) or exactly (true). */
void model_halve(struct model *m, int i, double *w);
int64_t model_rtt_slots(const struct model *m, int i, const double *w);

#endif

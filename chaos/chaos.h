/* chaos.h: what every chaos experiment shares: a loss recorder plugged into a simulation's drop
 * hook, stepping a simulation one instant (or one loss instant) at a time, perturbing windows,
 * and writing/rendering gnuplot scripts. The experiments themselves are in chaos_*.h. */
#ifndef TC_CHAOS_H
#define TC_CHAOS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "engine/sim.h"

/* Every data-packet drop of one simulation: time, losing flow, seqno, all windows. */
struct chaos_rec {
    int nflows;
    size_t n, cap;
    tc_time *t;
    int32_t *flow; /* 0-based */
    int32_t *dir;  /* link direction that dropped it */
    int32_t *seqno;
    double *w; /* n * nflows */
    int oom;
};
void chaos_rec_init(struct chaos_rec *r, int nflows);
void chaos_rec_free(struct chaos_rec *r);
/* Point s's drop hook (and hooks.ctx) at r; other hooks are cleared. */
void chaos_rec_attach(struct chaos_rec *r, struct sim *s);
int chaos_rec_copy(struct chaos_rec *dst, const struct chaos_rec *src);
/* Append one loss event (w: every flow's window); sets oom instead on ENOMEM. */
void chaos_rec_push(struct chaos_rec *r, tc_time t, int flow, int dir, long seqno, const double *w);
/* The same, returning the new event's row of nflows windows for the caller to fill; NULL (oom
 * set) on ENOMEM. */
double *chaos_rec_add(struct chaos_rec *r, tc_time t, int flow, int dir, long seqno);

/* Run every event of the next instant (the earliest pending time). 1: the run ended. */
int chaos_step(struct sim *s);
/* Step instants until one in which r (attached to s) recorded a loss, or past `until`.
 * 0: stopped at the end of a loss instant; 1: ended or reached until. */
int chaos_next_loss(struct sim *s, const struct chaos_rec *r, tc_time until);
/* cwnd_ += dw[f] for every flow, through tcp_set_cwnd (so hooks and averages see it). */
void chaos_perturb(struct sim *s, const double *dw);
/* |w_a - w_b| (Euclidean) over the flows; per-flow differences into d (may be NULL). */
double chaos_distance(const struct sim *a, const struct sim *b, double *d);
/* Window halvings so far (fast retransmits + timeouts) of flow f. */
uint64_t chaos_halvings(const struct sim *s, int f);

/* gnuplot: a script NAME.gp in dir rendering NAME.png and NAME.svg (body written by caller). */
FILE *chaos_gp_begin(const char *dir, const char *name, const char *what);
int chaos_gp_end(FILE *fp);
/* Render each NAME.gp of names (NULL-terminated). 1 rendered; 0 not, notice says why. */
int chaos_gp_render(const char *dir, const char *const *names, char *notice, size_t len);

#endif

/* fluid.h: the fluid part of the model: the queue estimate b(w), each flow's RTT, the window
 * ODE dw_i/dt = g_i(w_i)/RTT_i(b) (g = 1 in congestion avoidance, w in slow start, 0 while
 * frozen) and its integration. Pure functions of (model, windows). */
#ifndef TC_FLUID_H
#define TC_FLUID_H

#include "model/model.h"

/* Packets the windows keep in the buffer, clamped to [0, B]. rtt=paper: the paper's
 * sum(w) - K; rtt=exact: the b with sum_i w_i/(D_i + b tau) = 1/tau (the line is full). */
double fluid_backlog(const struct model *m, const double *w);
/* fluid_backlog(m, w) >= level, without solving for b. */
int fluid_at_least(const struct model *m, const double *w, double level);
/* RTT of flow i with backlog b (clamped to [0, B]). */
double fluid_rtt(const struct model *m, int i, double b);
void fluid_rhs(const struct model *m, const double *w, double *dw);
/* fluid_rhs, returning the backlog it solved for. */
double fluid_rhs_b(const struct model *m, const double *w, double *dw);
/* fluid_advance given its first stage: k1 = f(w0) and b0 = the backlog at w0, as fluid_rhs_b
 * gives them. The same bits as fluid_advance. */
void fluid_step(const struct model *m, const double *w0, const double *k1, double b0, double h,
                double *w);
/* w = the ODE's solution h seconds after w0 (one classical Runge-Kutta step); dw0 (if not
 * NULL) gets the slope at w0, its first stage. */
void fluid_advance(const struct model *m, const double *w0, double h, double *w, double *dw0);
/* Packets in flight for the queue estimate: 0 for stalled and inactive flows. */
double fluid_inflight(const struct model *m, int i, double w);

#endif

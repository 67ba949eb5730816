/* fluid.c: queue estimate and window ODE (docs/model.md, "Fluid part"). */
#include "model/fluid.h"

#include <math.h>

/* inline in this file's loops: they run tens of thousands of times per simulated hour */
static inline double inflight(const struct model *m, int i, double w)
{
    enum model_mode md = m->f[i].mode;
    return (md == MF_OFF || md == MF_STALL) ? 0.0 : w;
}

double fluid_inflight(const struct model *m, int i, double w)
{
    return inflight(m, i, w);
}

static double backlog_from(const struct model *m, const double *w, double lo);

double fluid_backlog(const struct model *m, const double *w)
{
    return backlog_from(m, w, 0);
}

/* lo: a known lower bound of the root (0 if none), e.g. the backlog at smaller windows. */
static double backlog_from(const struct model *m, const double *w, double lo)
{
    const struct model_setup *su = &m->su;
    if (m->p.rtt == MR_PAPER) {
        double s = 0;
        for (int i = 0; i < su->n; i++)
            s += inflight(m, i, w[i]);
        s -= su->K;
        return s < 0 ? 0.0 : s > su->B ? su->B : s;
    }
    /* g(b) = sum_i x_i/(d_i + b) - 1 (d_i = D_i/tau) is convex and decreasing. By Jensen
     * (1/(d + b) is convex in d) the root is at least X - dbar, X = sum x_i, dbar the x-weighted
     * mean of d. Newton from that lower bound climbs monotonically to the root (two or three
     * steps), so the iteration count and the result are a function of w alone; an iterate past
     * B proves the root is too, and the callers only need b clamped to [0, B]. */
    double X = 0, xd = 0, *x = m->ws.x;
    for (int i = 0; i < su->n; i++) {
        x[i] = inflight(m, i, w[i]);
        X += x[i];
        xd += x[i] * su->D[i] / su->tau;
    }
    if (X <= 0) return 0;
    double b = X - xd / X > lo ? X - xd / X : lo;
    for (int it = 0; it < 100 && b < su->B; it++) {
        double g = -1, dg = 0;
        for (int i = 0; i < su->n; i++) {
            /* m->d[i] is D[i]/tau computed once: the same double, one division fewer */
            double r = 1 / (m->d[i] + b), q = x[i] * r;
            g += q;
            dg -= q * r;
        }
        if (g <= 0 || dg >= 0) break; /* at the root (or b = 0 and the line is not full) */
        double step = -g / dg;
        b += step;
        /* the error after a step is ~ step^2 / (d + b): far below 1e-12 */
        if (step < 1e-8 * (1 + b)) break;
    }
    return b < su->B ? b : su->B;
}

int fluid_at_least(const struct model *m, const double *w, double level)
{
    const struct model_setup *su = &m->su;
    if (level < 0) return 1;
    if (m->p.rtt == MR_PAPER) {
        double s = 0;
        for (int i = 0; i < su->n; i++)
            s += inflight(m, i, w[i]);
        return s - su->K >= level;
    }
    int n = su->n;
    for (int k = 0; k < 3; k++)
        if (level == m->level[k]) {
            /* Each product x r is within 3 units of the last place (u = 2^-53) of the quotient
             * below, and either sum of n terms within about n units of the sum of their
             * magnitudes A: the two sums differ by at most (2n + 8) u A. Clear of 1 by twice
             * that, the products decide as the quotients would; near 1 the quotients do. (No
             * division: at 300 flows this test is throughput-bound on them.) */
            const double *r = m->recip[k];
            double gp = 0, ga = 0;
            for (int i = 0; i < n; i++) {
                double t = inflight(m, i, w[i]) * r[i];
                gp += t;
                ga += fabs(t);
            }
            double tol = (4.0 * n + 16.0) * 0x1p-53 * ga;
            if (gp - 1 > tol) return 1;
            if (1 - gp > tol) return 0;
            break;
        }
    double g = 0; /* the rate the windows would send with a backlog of `level`, per slot */
    for (int i = 0; i < n; i++)
        g += inflight(m, i, w[i]) / (m->d[i] + level);
    return g >= 1;
}

double fluid_rtt(const struct model *m, int i, double b)
{
    if (b > m->su.B) b = m->su.B;
    return m->su.D[i] + (b > 0 ? b : 0) * m->su.tau;
}

/* dw = f(w) with the backlog found from the lower bound lo; returns the backlog */
static double rhs_from(const struct model *m, const double *w, double *dw, double lo)
{
    double b = backlog_from(m, w, lo);
    for (int i = 0; i < m->su.n; i++) {
        double g;
        switch (m->f[i].mode) {
        case MF_CA:
            g = 1;
            break;
        case MF_SS:
            g = w[i];
            break;
        default:
            g = 0;
            break;
        }
        dw[i] = g / fluid_rtt(m, i, b);
    }
    return b;
}

void fluid_rhs(const struct model *m, const double *w, double *dw)
{
    rhs_from(m, w, dw, 0);
}

double fluid_rhs_b(const struct model *m, const double *w, double *dw)
{
    return rhs_from(m, w, dw, 0);
}

void fluid_advance(const struct model *m, const double *w0, double h, double *w, double *dw0)
{
    double *k1 = m->ws.k1;
    double b0 = rhs_from(m, w0, k1, 0);
    for (int i = 0; i < m->su.n && dw0; i++)
        dw0[i] = k1[i];
    fluid_step(m, w0, k1, b0, h, w);
}

void fluid_step(const struct model *m, const double *w0, const double *k1, double b0, double h,
                double *w)
{
    int n = m->su.n;
    double *k2 = m->ws.k2, *k3 = m->ws.k3, *k4 = m->ws.k4, *y = m->ws.y;
    /* Windows only grow within a step, so the backlog at w0 bounds every stage's from below:
     * Newton starts there (fewer iterations, same monotone climb, still a function of w0). */
    for (int i = 0; i < n; i++)
        y[i] = w0[i] + 0.5 * h * k1[i];
    rhs_from(m, y, k2, b0);
    for (int i = 0; i < n; i++)
        y[i] = w0[i] + 0.5 * h * k2[i];
    rhs_from(m, y, k3, b0);
    for (int i = 0; i < n; i++)
        y[i] = w0[i] + h * k3[i];
    rhs_from(m, y, k4, b0);
    for (int i = 0; i < n; i++)
        w[i] = w0[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

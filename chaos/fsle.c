/* fsle.c: finite-size Lyapunov exponent bookkeeping (fsle.h). */
#include "chaos/fsle.h"

#include <math.h>
#include <string.h>

double fsle_delta(const struct fsle_grid *g, int k)
{
    return g->delta0 * pow(g->ratio, k);
}

void fsle_begin(struct fsle_cycle *c, struct fsle_acc *a, int k0, double t, double s, double d)
{
    /* the start is delta_k0 by construction (the perturbation); d is what was measured, which
     * rounding may put a hair below it */
    *c = (struct fsle_cycle){k0, t, s, d, t};
    a->cycles++;
    a->entered[k0]++;
}

int fsle_observe(struct fsle_cycle *c, struct fsle_acc *a, const struct fsle_grid *g, double t,
                 double s, double d)
{
    if (c->level < 0) return 0;
    a->steps++;
    while (c->level < g->n && d >= fsle_delta(g, c->level + 1)) {
        int k = c->level;
        a->grown[k]++;
        a->tau[k] += t - c->t;
        a->tau_s[k] += s - c->s;
        a->growth[k] += c->d > 0 ? log(d / c->d) : 0;
        c->level++, c->t = t, c->s = s, c->d = d;
        if (c->level < g->n) a->entered[c->level]++;
    }
    if (c->level < g->n) return 0;
    a->complete++;
    c->level = -1;
    return 1;
}

void fsle_end(struct fsle_cycle *c, struct fsle_acc *a, int how)
{
    if (c->level < 0) return;
    if (how == FSLE_COLLAPSED)
        a->collapsed[c->level]++;
    else
        a->truncated[c->level]++;
    c->level = -1;
}

void fsle_add(struct fsle_acc *dst, const struct fsle_acc *src, int n)
{
    for (int k = 0; k < n; k++) {
        dst->entered[k] += src->entered[k];
        dst->grown[k] += src->grown[k];
        dst->collapsed[k] += src->collapsed[k];
        dst->truncated[k] += src->truncated[k];
        dst->tau[k] += src->tau[k];
        dst->tau_s[k] += src->tau_s[k];
        dst->growth[k] += src->growth[k];
    }
    dst->cycles += src->cycles;
    dst->complete += src->complete;
    dst->steps += src->steps;
}

/* The mean duration over lo..hi of one group's sums: sum_k tau_k / grown_k. */
static double group_tau(const struct fsle_acc *a, int lo, int hi, int seconds, int *ok)
{
    double T = 0;
    *ok = 1;
    for (int k = lo; k <= hi; k++) {
        if (a->grown[k] <= 0) {
            *ok = 0;
            return NAN;
        }
        T += (seconds ? a->tau_s[k] : a->tau[k]) / a->grown[k];
    }
    return T;
}

void fsle_estimate(const struct fsle_grid *g, const struct fsle_acc *acc, int m, int lo, int hi,
                   int seconds, struct fsle_est *e)
{
    *e = (struct fsle_est){NAN, NAN, NAN, NAN, NAN, NAN, 0};
    if (lo < 0 || hi >= g->n || lo > hi || m < 1) return;
    struct fsle_acc all;
    memset(&all, 0, sizeof all);
    for (int i = 0; i < m; i++)
        fsle_add(&all, &acc[i], g->n);
    int ok;
    double T = group_tau(&all, lo, hi, seconds, &ok), G = 0;
    if (!ok) return;
    for (int k = lo; k <= hi; k++) {
        G += all.growth[k] / all.grown[k];
        e->n += all.grown[k];
    }
    double lnr = log(g->ratio) * (hi - lo + 1);
    e->tau = T;
    e->lambda = T > 0 ? lnr / T : INFINITY; /* every crossing in one step */
    e->lambda_g = T > 0 ? G / T : NAN;
    /* the spread over the groups of their own estimates, as the standard error of the pooled
     * one: groups weighted equally (each is one stretch of the reference); two passes, so
     * that equal groups give 0 and not rounding noise */
    double mean[3] = {0, 0, 0}, ss[3] = {0, 0, 0};
    int n = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < m; i++) {
            double Ti = group_tau(&acc[i], lo, hi, seconds, &ok), Gi = 0;
            if (!ok || !(Ti > 0)) continue;
            for (int k = lo; k <= hi; k++)
                Gi += acc[i].growth[k] / acc[i].grown[k];
            double v[3] = {lnr / Ti, Gi / Ti, Ti};
            for (int q = 0; q < 3; q++)
                if (pass == 0)
                    mean[q] += v[q];
                else
                    ss[q] += (v[q] - mean[q]) * (v[q] - mean[q]);
            n += pass == 0;
        }
        if (n < 2) return;
        for (int q = 0; pass == 0 && q < 3; q++)
            mean[q] /= n;
    }
    double se[3];
    for (int q = 0; q < 3; q++)
        se[q] = sqrt(ss[q] / (n - 1) / n);
    e->se = se[0], e->se_g = se[1], e->tau_se = se[2];
}

int fsle_map(double (*f)(double), double x0, double lo, double hi, const struct fsle_grid *g,
             long skip, long steps, int m, struct fsle_acc *acc)
{
    double x = x0;
    for (long i = 0; i < skip; i++)
        x = f(x);
    struct fsle_cycle c;
    for (int i = 0; i < m; i++)
        memset(&acc[i], 0, sizeof acc[i]);
    /* the twin on the side of x where it fits */
    double y = x + g->delta0 <= hi ? x + g->delta0 : x - g->delta0;
    if (y < lo || y > hi) return -1;
    long per = steps / m > 0 ? steps / m : 1;
    int cg = 0; /* the group of the current cycle: the one it began in */
    fsle_begin(&c, &acc[0], 0, 0, 0, fabs(y - x));
    for (long i = 1; i <= steps; i++) {
        if (c.level < 0) {
            cg = (int)((i - 1) / per < m ? (i - 1) / per : m - 1);
            fsle_begin(&c, &acc[cg], 0, (double)i - 1, (double)i - 1, fabs(y - x));
        }
        x = f(x), y = f(y);
        double d = fabs(y - x);
        if (d == 0) {
            fsle_end(&c, &acc[cg], FSLE_COLLAPSED);
            y = x + g->delta0 <= hi ? x + g->delta0 : x - g->delta0;
        } else if (fsle_observe(&c, &acc[cg], g, (double)i, (double)i, d)) {
            /* renormalise along the separation's direction, or the other side at an edge */
            double sign = y > x ? 1 : -1;
            y = x + sign * g->delta0;
            if (y < lo || y > hi) y = x - sign * g->delta0;
        }
        if (y < lo || y > hi) return -1;
    }
    fsle_end(&c, &acc[cg], FSLE_TRUNCATED);
    return 0;
}

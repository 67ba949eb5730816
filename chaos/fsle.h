/* fsle.h: the bookkeeping of the finite-size Lyapunov exponent (Aurell, Boffetta, Crisanti,
 * Paladin, Vulpiani 1996-97), apart from any dynamics: the experiment (exp_fsle.h) and its
 * known-answer test on a map with a known exponent call the same functions.
 *
 * Thresholds delta_k = delta0 ratio^k, k = 0..n. A cycle starts with the separation at delta_k0
 * (fsle_begin; k0 = 0 usually); every observation (t, s, d) -- t in the dynamics' own steps (loss
 * events), s in seconds, d the separation -- that first reaches delta_{k+1} ends interval k: its
 * duration tau_k (steps and seconds) and growth ln(d'_{k+1}/d'_k) are accumulated, d' being the
 * separation observed at the crossing. When one observation crosses several thresholds the
 * later intervals get tau = 0 and growth 0 (the growth is not invented). At delta_n the cycle
 * is complete (fsle_observe returns 1): the caller renormalises the twin back to delta_k0 along
 * the reference (Benettin) and begins the next cycle. A cycle can also end early: the twin fell
 * into the reference's cell (FSLE_COLLAPSED) or ran out of steps (FSLE_TRUNCATED); the interval
 * it was in is then counted as such and not measured.
 *
 * lambda(delta_k) = ln(ratio) / <tau_k> (the definition), and the discrete-time variant
 * <ln(d'_{k+1}/d'_k)> / <tau_k>, which counts the overshoot of a step that jumps past a
 * threshold. Errors: over independent groups (the experiment's base points) by the ratio
 * estimator's variance. */
#ifndef TC_FSLE_H
#define TC_FSLE_H

#define FSLE_MAX 64 /* thresholds at most (intervals: FSLE_MAX - 1) */

struct fsle_grid {
    double delta0, ratio;
    int n; /* intervals: thresholds delta_0..delta_n, 1 <= n < FSLE_MAX */
};
double fsle_delta(const struct fsle_grid *g, int k);

/* Sums over cycles, per interval k = 0..n-1 (doubles: added across groups as they are). */
struct fsle_acc {
    double entered[FSLE_MAX];   /* cycles that reached delta_k */
    double grown[FSLE_MAX];     /* ... and then delta_{k+1} */
    double collapsed[FSLE_MAX]; /* ... and then fell into the reference's cell */
    double truncated[FSLE_MAX]; /* ... and then ran out of steps */
    double tau[FSLE_MAX], tau_s[FSLE_MAX], growth[FSLE_MAX]; /* sums over grown */
    double cycles, complete;                                 /* begun; reached delta_n */
    double steps;                                            /* steps observed */
};

struct fsle_cycle {
    int level;      /* the highest threshold reached; -1: no cycle */
    double t, s, d; /* when (steps, seconds) and at what separation it was reached */
    double t0;      /* when the cycle began */
};

enum { FSLE_COLLAPSED = 1, FSLE_TRUNCATED = 2 };

void fsle_begin(struct fsle_cycle *c, struct fsle_acc *a, int k0, double t, double s, double d);
/* 1: the cycle reached delta_n (complete; begin the next one), 0: go on. */
int fsle_observe(struct fsle_cycle *c, struct fsle_acc *a, const struct fsle_grid *g, double t,
                 double s, double d);
void fsle_end(struct fsle_cycle *c, struct fsle_acc *a, int how);
void fsle_add(struct fsle_acc *dst, const struct fsle_acc *src, int n);

/* lambda over intervals lo..hi (inclusive) from groups acc[0..m-1]: the time to grow from
 * delta_lo to delta_{hi+1} is the sum of the <tau_k>; lambda = ln(ratio) (hi - lo + 1) / that
 * (per step; per second with seconds = 1), and the discrete-time variant. se: over the groups
 * (NAN with fewer than 2 groups that measured every interval). NAN: no interval measured;
 * lambda INFINITY (lambda_g NAN): every crossing took no step. */
struct fsle_est {
    double lambda, se;     /* ln r / <tau> */
    double lambda_g, se_g; /* <growth> / <tau> */
    double tau, tau_se;    /* sum over the intervals of <tau_k> */
    double n;              /* intervals grown (summed over lo..hi) */
};
void fsle_estimate(const struct fsle_grid *g, const struct fsle_acc *acc, int m, int lo, int hi,
                   int seconds, struct fsle_est *e);

/* The known-answer driver: the map x -> f(x) on a reference x and a twin x + delta0,
 * renormalised at delta_n to delta0 in the separation's direction, for `steps` steps after
 * `skip`, into a (groups: steps split into m equal parts, acc[0..m-1]). 0, or -1 if the twin
 * cannot be kept inside [lo, hi]. */
int fsle_map(double (*f)(double), double x0, double lo, double hi, const struct fsle_grid *g,
             long skip, long steps, int m, struct fsle_acc *acc);

#endif

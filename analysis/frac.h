/* frac.h: fractal dimensions of a point set by box counting. A grid of cubes of side eps,
 * anchored at the set's lower corner, is laid on the points; N(eps) is the number of nonempty
 * cubes (D0 = -d ln N / d ln eps) and S2(eps) = sum p_i^2, estimated without self-pairs as
 * sum c_i (c_i - 1) / (M (M - 1)) (D2 = d ln S2 / d ln eps, the correlation dimension). */
#ifndef TC_FRAC_H
#define TC_FRAC_H

#include <stddef.h>
#include <stdint.h>

#include "analysis/fit.h"

#define FRAC_MAX_DIM 63
#define FRAC_MIN_OCC 10.0 /* fine end of the fit: at least this many points per box */
#define FRAC_COARSE 2     /* coarse end: drop the first scales (eps >= extent/4) */

struct frac_scale {
    double eps;
    uint64_t boxes; /* N(eps) */
    double s2;      /* sum p_i^2 (0 when no box holds two points) */
};

/* eps[k] = E * 2^-(k+1), k < neps, where E is the largest side of the bounding box. */
double frac_extent(const double *pts, size_t n, int dim);
void frac_eps_ladder(double extent, int neps, double *eps);

/* Count boxes for every eps; pts is n rows of dim coordinates. 0, or -1 on ENOMEM/bad dim. */
int frac_count(const double *pts, size_t n, int dim, const double *eps, int neps,
               struct frac_scale *out);

/* Fit window [lo, hi] (indices into the scales): from FRAC_COARSE to the last scale with at
 * least FRAC_MIN_OCC points per box. Returns hi < lo + 1 when no fit is possible. */
void frac_window_auto(const struct frac_scale *s, int ns, size_t npts, int *lo, int *hi);
/* Indices of the scales with a <= eps <= b. */
void frac_window_eps(const struct frac_scale *s, int ns, double a, double b, int *lo, int *hi);

/* D0 (q = 0) or D2 (q = 2) from the log10-log10 fit over [lo, hi]; dimension = out->slope
 * sign-corrected so that it is positive. */
int frac_fit(const struct frac_scale *s, int lo, int hi, int q, struct fit_line *out);

#endif

/* frac.h: fractal dimensions of a point set by box counting. Grids of cubes of side eps, shifted
 * against each other (frac_count_grids), are laid on the points; N(eps) is the number of
 * nonempty cubes (D0 = -d ln N / d ln eps) and S2(eps) = sum p_i^2, estimated without self-pairs
 * as sum c_i (c_i - 1) / (M (M - 1)) (D2 = d ln S2 / d ln eps, the correlation dimension). */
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
    double boxes;      /* N(eps): nonempty boxes of the best of the grids (minimum cover) */
    double s2;         /* sum p_i^2, the largest over the grids (0: no box holds two points) */
    double boxes_mean; /* nonempty boxes, mean over the grids */
    uint64_t boxes_anchored; /* grid 0, anchored at the lower corner */
};

/* eps[k] = E * 2^-(k+1), k < neps, where E is the largest side of the bounding box. */
double frac_extent(const double *pts, size_t n, int dim);
void frac_eps_ladder(double extent, int neps, double *eps);

/* Count boxes for every eps on `grids` grids: grid 0 anchored at the set's lower corner, the others
 * shifted by a fraction of eps in every coordinate. N(eps) is the fewest nonempty boxes over the
 * grids (the box-counting dimension is defined by the smallest cover; one grid's placement
 * relative to the set biases it, by whole rows of boxes cut by the set's outline at coarse
 * scales and by lacunarity), S2 the largest over them (the grid that splits the mass least: a
 * shifted grid cuts boxes at the outline, which lowers S2 at coarse scales). pts is n rows of dim
 * coordinates. 0, or -1 on ENOMEM/bad dim. frac_count uses FRAC_GRIDS grids. */
#define FRAC_GRIDS 8
int frac_count_grids(const double *pts, size_t n, int dim, const double *eps, int neps, int grids,
                     struct frac_scale *out);
int frac_count(const double *pts, size_t n, int dim, const double *eps, int neps,
               struct frac_scale *out);
/* The box of every point on grid `grid` at scale eps, as ids < the returned bound (0: failure),
 * points in the same box having the same id (for the bootstrap, frac_boot.h). */
size_t frac_box_ids(const double *pts, size_t n, int dim, double eps, int grid, uint32_t *ids);

/* Local slope between scales k-1 and k (k >= 1): -dlog N/dlog eps (q = 0), dlog S2/dlog eps (2). */
double frac_local_slope(const struct frac_scale *s, int k, int q);
/* Fit window [lo, hi] (indices into the scales) for D0 (q = 0) or D2 (q = 2): inside the sampled
 * range, from FRAC_COARSE to the last scale with at least FRAC_MIN_OCC points per box, the
 * longest run of at least FRAC_PLATEAU local slopes all within FRAC_TOL (relative) of their mean
 * (a scaling region; of equal runs the finest). Returns 1 when one was found; 0 when the local
 * slopes have no such plateau, [lo, hi] then being the whole sampled range (hi < lo + 1: no fit
 * possible). */
#define FRAC_TOL 0.08
#define FRAC_PLATEAU 3
int frac_window_auto(const struct frac_scale *s, int ns, size_t npts, int q, int *lo, int *hi);

/* Indices of the scales with a <= eps <= b. */
void frac_window_eps(const struct frac_scale *s, int ns, double a, double b, int *lo, int *hi);

/* D0 (q = 0) or D2 (q = 2) from the log10-log10 fit over [lo, hi]; dimension = out->slope
 * sign-corrected so that it is positive. */
int frac_fit(const struct frac_scale *s, int lo, int hi, int q, struct fit_line *out);

#endif

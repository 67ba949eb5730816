/* fit.h: straight-line least-squares fits (GSL) with the standard errors every measured slope
 * in the analysis carries. Shared by the entropy (sym_) and dimension (frac_) code. */
#ifndef TC_FIT_H
#define TC_FIT_H

#include <stddef.h>

struct fit_line {
    double slope, intercept;
    double se_slope, se_intercept; /* from the scatter about the line; NaN with 2 points */
    double rms;                    /* root-mean-square residual */
    size_t npts;
};

/* Unweighted fit y = intercept + slope*x over n points. 0, or -1 when n < 2 or x is constant. */
int fit_linear(const double *x, const double *y, size_t n, struct fit_line *out);

/* Fit over the points i with lo <= i <= hi of strided arrays (x[i*stride]...). */
int fit_linear_range(const double *x, const double *y, size_t stride, size_t lo, size_t hi,
                     struct fit_line *out);

#endif

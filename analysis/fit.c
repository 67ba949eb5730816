/* fit.c: thin wrapper around gsl_fit_linear that turns its covariance into standard errors. */
#include "analysis/fit.h"

#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdlib.h>

int fit_linear(const double *x, const double *y, size_t n, struct fit_line *out)
{
    if (n < 2) return -1;
    return fit_linear_range(x, y, 1, 0, n - 1, out);
}

int fit_linear_range(const double *x, const double *y, size_t stride, size_t lo, size_t hi,
                     struct fit_line *out)
{
    if (hi < lo + 1) return -1;
    size_t n = hi - lo + 1;
    const double *xs = x + lo * stride, *ys = y + lo * stride;
    int cst = 1;
    for (size_t i = 1; i < n; i++)
        if (xs[i * stride] != xs[0]) cst = 0;
    if (cst) return -1;
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(xs, stride, ys, stride, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    out->intercept = c0;
    out->slope = c1;
    out->npts = n;
    out->rms = sqrt(sumsq / (double)n);
    /* GSL scales the covariance by sumsq/(n-2): undefined for two points. */
    out->se_slope = n > 2 ? sqrt(cov11) : NAN;
    out->se_intercept = n > 2 ? sqrt(cov00) : NAN;
    return 0;
}

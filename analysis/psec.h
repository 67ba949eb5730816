/* psec.h: the Poincare section (window vectors at loss events) and its projection onto the
 * plane sum w = const along (1,...,1), where the fractal dimensions are measured. */
#ifndef TC_PSEC_H
#define TC_PSEC_H

#include <stddef.h>

/* Orthonormal (Helmert) coordinates of the plane orthogonal to (1,...,1):
 * u_k = (w_1 + ... + w_k - k w_{k+1}) / sqrt(k (k+1)), k = 1..N-1. out has n*(N-1) values. */
void psec_project(const double *w, size_t n, int nflows, double *out);

/* Summary of the section: how far the points lie from the loss surface sum w = Q. */
struct psec_stats {
    double sum_mean, sum_sd; /* of W = sum w at loss events */
    double sum_min, sum_max;
};
void psec_sum_stats(const double *w, size_t n, int nflows, struct psec_stats *out);

#endif

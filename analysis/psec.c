/* psec.c: projection and sums of the Poincare section. */
#include "analysis/psec.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

void psec_project(const double *w, size_t n, int nflows, double *out)
{
    int d = nflows - 1;
    for (size_t i = 0; i < n; i++) {
        const double *v = w + i * (size_t)nflows;
        double prefix = 0;
        for (int k = 1; k <= d; k++) {
            prefix += v[k - 1];
            out[i * (size_t)d + (size_t)(k - 1)] = (prefix - k * v[k]) / sqrt((double)k * (k + 1));
        }
    }
}

void psec_sum_stats(const double *w, size_t n, int nflows, struct psec_stats *out)
{
    out->sum_mean = out->sum_sd = out->sum_min = out->sum_max = NAN;
    if (n == 0) return;
    double *s = malloc(n * sizeof *s);
    if (!s) return;
    for (size_t i = 0; i < n; i++) {
        s[i] = 0;
        for (int k = 0; k < nflows; k++)
            s[i] += w[i * (size_t)nflows + (size_t)k];
    }
    out->sum_mean = gsl_stats_mean(s, 1, n);
    out->sum_sd = n > 1 ? gsl_stats_sd_m(s, 1, n, out->sum_mean) : 0;
    gsl_stats_minmax(&out->sum_min, &out->sum_max, s, 1, n);
    free(s);
}

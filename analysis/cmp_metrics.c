/* cmp_metrics.c: loss-stream comparisons (first difference, word statistics, Poincare clouds). */
#include "analysis/cmp_metrics.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

long cmp_first_diff(const struct rundir *a, const struct rundir *b)
{
    long n = a->nloss < b->nloss ? a->nloss : b->nloss;
    for (long i = 0; i < n; i++) {
        const struct rundir_loss *x = &a->loss[i], *y = &b->loss[i];
        if (x->flow != y->flow || x->seqno != y->seqno || fabs(x->time - y->time) > CMP_TIME_TOL)
            return i;
    }
    return a->nloss == b->nloss ? -1 : n;
}

double cmp_mean_w_at_loss(const struct rundir *r, int k)
{
    double s = 0;
    long n = 0;
    for (long i = 0; i < r->nloss; i++)
        if (r->loss[i].flow == k) {
            s += r->w[i * r->nflows + k - 1];
            n++;
        }
    return n ? s / (double)n : NAN;
}

static int cmp_u64(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return a < b ? -1 : a > b;
}

/* sorted codes of all overlapping words of length n (7 bits per symbol) */
static uint64_t *words(const struct rundir *r, int n, long *count)
{
    *count = r->nloss - n + 1;
    if (*count <= 0) return NULL;
    uint64_t *w = malloc(sizeof *w * (size_t)*count);
    if (!w) return NULL;
    for (long i = 0; i < *count; i++) {
        uint64_t c = 0;
        for (int j = 0; j < n; j++)
            c = (c << 7) | (uint64_t)r->loss[i + j].flow;
        w[i] = c;
    }
    qsort(w, (size_t)*count, sizeof *w, cmp_u64);
    return w;
}

static double h_term(double p, double m)
{
    return p > 0 ? p * log2(p / m) : 0.0;
}

double cmp_word_jsd(const struct rundir *a, const struct rundir *b, int n)
{
    long na, nb;
    uint64_t *wa = words(a, n, &na), *wb = words(b, n, &nb);
    double jsd = NAN;
    if (wa && wb) {
        jsd = 0;
        long i = 0, j = 0;
        while (i < na || j < nb) {
            uint64_t c = i < na && (j >= nb || wa[i] <= wb[j]) ? wa[i] : wb[j];
            long ca = 0, cb = 0;
            while (i < na && wa[i] == c)
                i++, ca++;
            while (j < nb && wb[j] == c)
                j++, cb++;
            double p = (double)ca / na, q = (double)cb / nb, m = 0.5 * (p + q);
            jsd += 0.5 * h_term(p, m) + 0.5 * h_term(q, m);
        }
        if (jsd < 0) jsd = 0;
    }
    free(wa);
    free(wb);
    return jsd;
}

static double dist(const double *x, const double *y, int d)
{
    double s = 0;
    for (int k = 0; k < d; k++)
        s += (x[k] - y[k]) * (x[k] - y[k]);
    return sqrt(s);
}

/* mean distance between the thinned clouds of p and q */
static double mean_dist(const struct rundir *p, const struct rundir *q)
{
    int d = p->nflows;
    long sp = p->nloss > CMP_MAX_CLOUD ? p->nloss / CMP_MAX_CLOUD + 1 : 1;
    long sq = q->nloss > CMP_MAX_CLOUD ? q->nloss / CMP_MAX_CLOUD + 1 : 1;
    double s = 0;
    long n = 0;
    for (long i = 0; i < p->nloss; i += sp)
        for (long j = 0; j < q->nloss; j += sq, n++)
            s += dist(p->w + i * d, q->w + j * d, d);
    return s / (double)n;
}

double cmp_energy_distance(const struct rundir *a, const struct rundir *b)
{
    if (a->nflows != b->nflows || a->nloss == 0 || b->nloss == 0) return NAN;
    double e = 2 * mean_dist(a, b) - mean_dist(a, a) - mean_dist(b, b);
    return e < 0 ? 0 : e;
}

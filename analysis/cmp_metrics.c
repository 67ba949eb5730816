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
    if (k < 1 || k > r->nflows) return NAN;
    long n = r->ndrop[k - 1]; /* the loser's window: in both layouts (rundir.c) */
    return n ? r->wsum[k - 1] / (double)n : NAN;
}

/* A word of up to CMP_MAX_WORD flows, unused places 0: compared element by element, the order
 * of the numeric codes the words once were (first flow most significant), for any flow count. */
struct word {
    int32_t f[CMP_MAX_WORD];
};

static int word_cmp(const void *x, const void *y)
{
    const struct word *a = x, *b = y;
    for (int k = 0; k < CMP_MAX_WORD; k++)
        if (a->f[k] != b->f[k]) return a->f[k] < b->f[k] ? -1 : 1;
    return 0;
}

static int word_eq(const struct word *a, const struct word *b)
{
    return word_cmp(a, b) == 0;
}

/* all overlapping words of length n, sorted */
static struct word *words(const struct rundir *r, int n, long *count)
{
    *count = r->nloss - n + 1;
    if (*count <= 0 || n > CMP_MAX_WORD) return NULL;
    struct word *w = calloc((size_t)*count, sizeof *w);
    if (!w) return NULL;
    for (long i = 0; i < *count; i++)
        for (int j = 0; j < n; j++)
            w[i].f[j] = r->loss[i + j].flow;
    qsort(w, (size_t)*count, sizeof *w, word_cmp);
    return w;
}

static double h_term(double p, double m)
{
    return p > 0 ? p * log2(p / m) : 0.0;
}

double cmp_word_jsd(const struct rundir *a, const struct rundir *b, int n)
{
    long na, nb;
    struct word *wa = words(a, n, &na), *wb = words(b, n, &nb);
    double jsd = NAN;
    if (wa && wb) {
        jsd = 0;
        long i = 0, j = 0;
        while (i < na || j < nb) {
            struct word c = i < na && (j >= nb || word_cmp(&wa[i], &wb[j]) <= 0) ? wa[i] : wb[j];
            long ca = 0, cb = 0;
            while (i < na && word_eq(&wa[i], &c))
                i++, ca++;
            while (j < nb && word_eq(&wb[j], &c))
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
    if (a->nflows != b->nflows || a->nloss == 0 || b->nloss == 0 || !a->wide || !b->wide)
        return NAN; /* the Poincare clouds need every window (losses.csv's wide layout) */
    double e = 2 * mean_dist(a, b) - mean_dist(a, a) - mean_dist(b, b);
    return e < 0 ? 0 : e;
}

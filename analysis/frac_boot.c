/* frac_boot.c: moving-block bootstrap of box counts over precomputed box ids (frac_boot.h). */
#include "analysis/frac_boot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sym_boot.h" /* sym_boot_rand: one generator for every bootstrap */

struct frac_boot {
    size_t n;
    int lo, hi, grids;
    double eps[64];
    uint32_t *ids; /* ((k - lo) * grids + g) * n + i */
    size_t cap;    /* largest id bound */
    uint32_t *w;   /* weights (n + 1: difference array) */
    uint64_t *acc; /* per box id */
};

void frac_boot_free(struct frac_boot *fb)
{
    if (!fb) return;
    free(fb->ids);
    free(fb->w);
    free(fb->acc);
    free(fb);
}

struct frac_boot *frac_boot_new(const double *pts, size_t n, int dim, const struct frac_scale *s,
                                int lo, int hi, int grids)
{
    if (lo < 0 || hi < lo || hi - lo >= 64 || grids < 1 || n < 2 || n > UINT32_MAX / 2) return NULL;
    struct frac_boot *fb = calloc(1, sizeof *fb);
    if (!fb) return NULL;
    fb->n = n, fb->lo = lo, fb->hi = hi, fb->grids = grids;
    size_t nsets = (size_t)(hi - lo + 1) * (size_t)grids;
    fb->ids = malloc(nsets * n * sizeof *fb->ids);
    fb->w = malloc((n + 1) * sizeof *fb->w);
    if (!fb->ids || !fb->w) {
        frac_boot_free(fb);
        return NULL;
    }
    for (int k = lo; k <= hi; k++) {
        fb->eps[k - lo] = s[k].eps;
        for (int g = 0; g < grids; g++) {
            size_t set = (size_t)(k - lo) * (size_t)grids + (size_t)g;
            size_t cap = frac_box_ids(pts, n, dim, s[k].eps, g, fb->ids + set * n);
            if (cap == 0) {
                frac_boot_free(fb);
                return NULL;
            }
            if (cap > fb->cap) fb->cap = cap;
        }
    }
    fb->acc = calloc(fb->cap, sizeof *fb->acc);
    if (!fb->acc) {
        frac_boot_free(fb);
        return NULL;
    }
    return fb;
}

void frac_boot_replicate(struct frac_boot *fb, size_t block, uint64_t *rng, struct frac_scale *out)
{
    size_t n = fb->n;
    if (block > n) block = n;
    if (block < 1) block = 1;
    size_t nblocks = (n + block - 1) / block, span = n - block + 1;
    memset(fb->w, 0, (n + 1) * sizeof *fb->w);
    for (size_t b = 0; b < nblocks; b++) {
        size_t st = (size_t)(sym_boot_rand(rng) % span);
        fb->w[st]++;
        fb->w[st + block]--;
    }
    uint32_t run = 0;
    double W = (double)(nblocks * block), w2 = 0;
    for (size_t i = 0; i < n; i++) {
        run += fb->w[i];
        fb->w[i] = run;
        w2 += (double)run * run;
    }
    for (int k = fb->lo; k <= fb->hi; k++) {
        struct frac_scale *o = &out[k];
        memset(o, 0, sizeof *o);
        o->eps = fb->eps[k - fb->lo];
        o->boxes = INFINITY;
        for (int g = 0; g < fb->grids; g++) {
            const uint32_t *id =
                fb->ids + ((size_t)(k - fb->lo) * (size_t)fb->grids + (size_t)g) * n;
            for (size_t i = 0; i < n; i++)
                fb->acc[id[i]] += fb->w[i];
            double boxes = 0, c2 = 0;
            for (size_t i = 0; i < n; i++) { /* read each box once, then clear it */
                uint64_t c = fb->acc[id[i]];
                if (!c) continue;
                boxes++;
                c2 += (double)c * (double)c;
                fb->acc[id[i]] = 0;
            }
            o->boxes = fmin(o->boxes, boxes);
            o->boxes_mean += boxes / fb->grids;
            o->s2 = fmax(o->s2, W * W > w2 ? (c2 - w2) / (W * W - w2) : 0);
        }
    }
}

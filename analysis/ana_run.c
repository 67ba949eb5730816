/* ana_run.c: the measurement pipeline of `tcpchaos analyze`: symbols -> block entropies and
 * their fits -> P(x) -> period -> section -> dimensions, each result kept in ana_result. */
#include "analysis/ana.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void ana_opts_default(struct ana_opts *o)
{
    memset(o, 0, sizeof *o);
    o->nmax = 20;
    const double q[] = {0, 0.5, 1, 2, 3};
    o->nq = 5;
    memcpy(o->q, q, sizeof q);
    o->mf_n = 10;
    o->scales = 12;
    o->min_match = 64;
    o->render = 1;
}

static FILE *open_out(const char *dir, const char *name, char *err, size_t errlen)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return fp;
}

static int close_out(FILE *fp, const char *name, char *err, size_t errlen)
{
    errno = 0;
    int bad = ferror(fp);
    int e = errno;
    if (fclose(fp) != 0 || bad) {
        if (!e) e = errno;
        snprintf(err, errlen, "%s: write error: %s", name, e ? strerror(e) : "I/O error");
        return -1;
    }
    return 0;
}

static void fit_words(const struct ana_opts *o, struct ana_result *r)
{
    int cap = r->sat.detected ? r->sat.from_n : 0;
    struct sym_window rare = sym_window_auto(r->blocks, r->nb, 1, cap);
    struct sym_window freq = sym_window_auto(r->blocks, r->nb, 0, cap);
    if (o->fit_n[0] > 0) {
        rare.lo = freq.lo = o->fit_n[0];
        rare.hi = freq.hi = o->fit_n[1] < r->nb ? o->fit_n[1] : r->nb;
        rare.user = freq.user = 1;
    }
    struct ana_fit *f = &r->k0;
    f->lo = rare.lo, f->hi = rare.hi, f->user = rare.user;
    f->ok = sym_fit_window(r->blocks, r->nb, -1, rare, &f->f) == 0;
    for (int k = 0; k < o->nq; k++) {
        struct sym_window w = o->q[k] < 1 ? rare : freq;
        f = &r->kq[k];
        f->lo = w.lo, f->hi = w.hi, f->user = w.user;
        f->ok = sym_fit_window(r->blocks, r->nb, k, w, &f->f) == 0;
    }
}

struct mf_ctx {
    FILE *fp;
    int n, L;
    double T;
    uint64_t words;
};

static void mf_row(uint64_t code, uint64_t count, void *ctx)
{
    struct mf_ctx *c = ctx;
    int b = sym_bits(c->L);
    char word[64 * 3 + 1], *p = word;
    for (int i = c->n - 1; i >= 0; i--) {
        int s = (int)((code >> (b * i)) & ((1u << b) - 1)) + 1;
        p += sprintf(p, c->L > 9 && i < c->n - 1 ? "-%d" : "%d", s);
    }
    fprintf(c->fp, "%.12f,%.10g,%llu,%s\n", sym_code_x(code, c->n, c->L), (double)count / c->T,
            (unsigned long long)count, word);
    c->words++;
}

static int words_out(const char *dir, const struct ana_opts *o, struct sym_index *ix,
                     struct ana_result *r, char *err, size_t errlen)
{
    FILE *fp = open_out(dir, "words.csv", err, errlen);
    if (!fp) return -1;
    fprintf(fp, "n,words,distinct,singles,doubles,unseen_chao1,sampled,sampled_rare,lnN");
    for (int k = 0; k < o->nq; k++)
        fprintf(fp, ",K%g", o->q[k]);
    fprintf(fp, "\n");
    for (int n = 1; n <= r->nb; n++) {
        const struct sym_block *b = &r->blocks[n - 1];
        fprintf(fp, "%d,%llu,%llu,%llu,%llu,%.10g,%d,%d,%.10g", n, (unsigned long long)b->words,
                (unsigned long long)b->distinct, (unsigned long long)b->singles,
                (unsigned long long)b->doubles, sym_unseen(b), sym_well_sampled(b, 0),
                sym_well_sampled(b, 1), log((double)b->distinct));
        for (int k = 0; k < o->nq; k++)
            fprintf(fp, ",%.10g", b->renyi[k]);
        fprintf(fp, "\n");
    }
    if (close_out(fp, "words.csv", err, errlen) != 0) return -1;
    if (r->mf_n < 1) return 0;
    fp = open_out(dir, "multifractal.csv", err, errlen);
    if (!fp) return -1;
    fprintf(fp, "x,P,count,word\n");
    struct mf_ctx c = {fp, r->mf_n, r->L, (double)(r->m - (size_t)r->mf_n + 1), 0};
    sym_index_scan(ix, r->mf_n, mf_row, &c);
    r->mf_words = c.words;
    return close_out(fp, "multifractal.csv", err, errlen);
}

static int symbols(const struct ana_opts *o, const uint8_t *s, const char *dir,
                   struct ana_result *r, char *err, size_t errlen)
{
    int maxlen = sym_max_len(r->L);
    r->nb = o->nmax < maxlen ? o->nmax : maxlen;
    if ((size_t)r->nb > r->m) r->nb = (int)r->m;
    r->mf_n = o->mf_n < maxlen ? o->mf_n : maxlen;
    if ((size_t)r->mf_n > r->m) r->mf_n = (int)r->m;
    int len = r->nb > r->mf_n ? r->nb : r->mf_n;
    struct sym_index *ix = sym_index_new(s, r->m, r->L, len);
    if (!ix || sym_blocks(ix, r->nb, o->q, o->nq, r->blocks) != 0) {
        sym_index_free(ix);
        snprintf(err, errlen, "out of memory counting words");
        return -1;
    }
    r->sat = sym_detect_saturation(r->blocks, r->nb);
    fit_words(o, r);
    int rc = words_out(dir, o, ix, r, err, errlen);
    sym_index_free(ix);
    if (rc == 0 && sym_find_period(s, r->m, o->min_match, &r->period) != 0) {
        snprintf(err, errlen, "out of memory finding the period");
        rc = -1;
    }
    return rc;
}

static int section_out(const char *dir, const struct ana_input *in, size_t first, const double *u,
                       struct ana_result *r, char *err, size_t errlen)
{
    FILE *fp = open_out(dir, "section.csv", err, errlen);
    if (!fp) return -1;
    int N = in->nflows, d = r->pdim;
    fprintf(fp, "time,flow,sum");
    for (int k = 1; k <= N; k++)
        fprintf(fp, ",w%d", k);
    for (int k = 1; k <= d; k++)
        fprintf(fp, ",u%d", k);
    fprintf(fp, "\n");
    for (size_t i = 0; i < r->m; i++) {
        const double *w = in->w + (first + i) * (size_t)N;
        double sum = 0;
        for (int k = 0; k < N; k++)
            sum += w[k];
        fprintf(fp, "%.9f,%d,%.10g", in->time[first + i], in->sym[first + i] + 1, sum);
        for (int k = 0; k < N; k++)
            fprintf(fp, ",%.10g", w[k]);
        for (int k = 0; k < d; k++)
            fprintf(fp, ",%.10g", u[i * (size_t)d + (size_t)k]);
        fprintf(fp, "\n");
    }
    return close_out(fp, "section.csv", err, errlen);
}

static int dims_out(const char *dir, const struct ana_result *r, char *err, size_t errlen)
{
    FILE *fp = open_out(dir, "dimensions.csv", err, errlen);
    if (!fp) return -1;
    fprintf(fp, "k,eps,log10_eps,boxes,log10_N,S2,log10_S2,fit_D0,fit_D2\n");
    for (int k = 0; k < r->nscales; k++) {
        const struct frac_scale *s = &r->scales[k];
        fprintf(fp, "%d,%.10g,%.10g,%llu,%.10g,%.10g,%.10g,%d,%d\n", k, s->eps, log10(s->eps),
                (unsigned long long)s->boxes, log10((double)s->boxes), s->s2,
                s->s2 > 0 ? log10(s->s2) : NAN, k >= r->d0.lo && k <= r->d0.hi,
                k >= r->d2.lo && k <= r->d2.hi);
    }
    return close_out(fp, "dimensions.csv", err, errlen);
}

static void fit_dims(const struct ana_opts *o, struct ana_result *r)
{
    int lo, hi, user = o->fit_eps[1] > 0;
    if (user)
        frac_window_eps(r->scales, r->nscales, o->fit_eps[0], o->fit_eps[1], &lo, &hi);
    else
        frac_window_auto(r->scales, r->nscales, r->m, &lo, &hi);
    struct ana_fit *f[2] = {&r->d0, &r->d2};
    for (int i = 0; i < 2; i++) {
        f[i]->lo = lo, f[i]->hi = hi, f[i]->user = user;
        f[i]->ok = hi >= lo + 1 && frac_fit(r->scales, lo, hi, 2 * i, &f[i]->f) == 0;
    }
}

static int section(const struct ana_opts *o, const struct ana_input *in, size_t first,
                   const char *dir, struct ana_result *r, char *err, size_t errlen)
{
    const double *w = in->w + first * (size_t)in->nflows;
    psec_sum_stats(w, r->m, in->nflows, &r->sums);
    r->pdim = in->nflows - 1;
    double *u = r->pdim > 0 ? malloc(r->m * (size_t)r->pdim * sizeof *u) : NULL;
    if (r->pdim > 0 && !u) {
        snprintf(err, errlen, "out of memory projecting the section");
        return -1;
    }
    if (u) psec_project(w, r->m, in->nflows, u);
    int rc = section_out(dir, in, first, u, r, err, errlen);
    if (rc == 0 && u) {
        double eps[ANA_MAX_SCALES];
        r->extent = frac_extent(u, r->m, r->pdim);
        r->nscales = o->scales;
        frac_eps_ladder(r->extent, r->nscales, eps);
        if (r->extent > 0 && frac_count(u, r->m, r->pdim, eps, r->nscales, r->scales) == 0) {
            fit_dims(o, r);
            rc = dims_out(dir, r, err, errlen);
        } else {
            r->nscales = 0;
        }
    }
    free(u);
    return rc;
}

int ana_run(const struct ana_opts *o, const struct ana_input *in, const char *outdir,
            struct ana_result *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    r->events = in->n;
    size_t first = 0;
    while (first < in->n && in->time[first] < o->skip)
        first++;
    r->skipped = first;
    r->m = in->n - first;
    r->L = in->nflows;
    r->has_Q = o->has_Q || in->has_Q;
    r->Q = o->has_Q ? o->Q : in->Q;
    r->Q_source = o->has_Q ? "--Q" : in->has_Q ? "summary.json" : NULL;
    if (symbols(o, in->sym + first, outdir, r, err, errlen) != 0) return -1;
    if (section(o, in, first, outdir, r, err, errlen) != 0) return -1;
    if (ana_write_scripts(outdir, o, in, r) != 0) {
        snprintf(err, errlen, "%s: cannot write the gnuplot scripts", outdir);
        return -1;
    }
    r->rendered = o->render ? ana_render(outdir, r) : 0;
    if (!o->render) snprintf(r->notice, sizeof r->notice, "figures not rendered (--no-render)");
    char path[4200];
    snprintf(path, sizeof path, "%s/analysis.json", outdir);
    if (ana_write_json(path, o, in, r) != 0) {
        snprintf(err, errlen, "%s: cannot write", path);
        return -1;
    }
    return 0;
}

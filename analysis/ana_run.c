/* ana_run.c: the measurement pipeline of `tcpchaos analyze`: symbols -> block entropies and
 * their fits -> P(x) -> period -> section -> dimensions, each result kept in ana_result. */
#include "analysis/ana.h"
#include "analysis/frac_boot.h"
#include "analysis/sym_boot.h"
#include "engine/numfmt.h"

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
    o->est = SYM_EST_PLATEAU;
    o->k0_h = SYM_H_CHAO1;
    o->scales = 12;
    o->min_match = 64;
    o->render = 1;
    o->boot = ANA_BOOT_DEFAULT;
    o->boot_seed = 1;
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

/* The paper counted the words seen: its window's K0 is the slope of ln N(n). */
static int paper_h(int k)
{
    return k == SYM_H_CHAO1 ? SYM_H_LNN : k;
}

/* One entropy: the plateau of h(n) searched inside the automatic window w (a user window is
 * taken whole), both estimators over it; f reports the one chosen by --estimator, with an error
 * that covers the window (plateau: the spread of h(n); slope: GSL's standard error). */
static void fit_entropy(const struct ana_opts *o, struct ana_result *r, int k, struct sym_window w,
                        struct ana_fit *f)
{
    memset(f, 0, sizeof *f);
    f->k = k;
    f->search_lo = w.lo, f->search_hi = w.hi;
    struct sym_window search = w;
    if (w.user)
        f->plateau_found = -1; /* not searched: the user's window is taken as it is */
    else
        w = sym_find_plateau(r->blocks, r->nb, k, w, &f->plateau_found);
    f->lo = w.lo, f->hi = w.hi, f->user = w.user, f->est = o->est;
    f->ok = sym_estimate(r->blocks, r->nb, k, w, o->est, &f->e) == 0;
    if (f->ok) {
        const struct sym_est *e = &f->e;
        f->f = e->slope;
        f->f.slope = e->value;
        f->f.intercept = e->intercept;
        f->se_window = f->f.se_slope;
        if (o->est == SYM_EST_PLATEAU) {
            f->f.se_slope = f->se_window = e->spread;
            f->f.se_intercept = NAN;
            double acc = 0;
            for (int n = w.lo; n <= w.hi; n++) {
                double d = sym_block_h(&r->blocks[n - 1], k) - (e->value * n + e->intercept);
                acc += d * d;
            }
            f->f.rms = sqrt(acc / (w.hi - w.lo + 1));
        }
        /* what the choice of window moves: every reasonable window, by the same estimator */
        sym_window_spread(r->blocks, r->nb, k, search, o->est, &f->ws);
        f->ws_dev = f->ws.windows ? fmax(f->ws.max - e->value, e->value - f->ws.min) : NAN;
        if (!w.user && f->ws.windows) f->se_window = f->f.se_slope = fmax(f->se_window, f->ws_dev);
    }
    /* the paper's window: slope over n = 1..12 of the words seen, like for like with its numbers */
    struct sym_window pw = {1, r->nb < SYM_PAPER_N ? r->nb : SYM_PAPER_N, 0};
    f->paper_hi = pw.hi;
    f->paper_ok = sym_fit_window(r->blocks, r->nb, paper_h(k), pw, &f->paper) == 0;
    f->se_boot = f->alt_se_boot = f->paper_se_boot = NAN;
}

/* sqrt(a^2 + b^2) of the parts that were measured; NaN if neither. */
static double quad(double a, double b)
{
    if (isnan(a)) return b;
    if (isnan(b)) return a;
    return hypot(a, b);
}

static double sd(const double *v, int n)
{
    if (n < 2) return NAN;
    double m = 0, acc = 0;
    for (int i = 0; i < n; i++)
        m += v[i];
    m /= n;
    for (int i = 0; i < n; i++)
        acc += (v[i] - m) * (v[i] - m);
    return sqrt(acc / (n - 1));
}

/* Every entropy re-estimated on o->boot moving-block replicates over its own window and
 * estimator (and the other estimator, and the paper's window); the standard deviations are the
 * bootstrap errors. 0, or -1 on ENOMEM. */
static int boot_words(const struct ana_opts *o, const uint32_t *s, struct ana_result *r)
{
    struct ana_boot *b = &r->boot;
    b->replicates = 0, b->seed = o->boot_seed;
    int nf = 1 + o->nq, len = 1;
    struct ana_fit *fits[1 + SYM_MAX_Q];
    fits[0] = &r->k0;
    for (int k = 0; k < o->nq; k++)
        fits[1 + k] = &r->kq[k];
    for (int i = 0; i < nf; i++) {
        if (fits[i]->ok && fits[i]->hi > len) len = fits[i]->hi;
        if (fits[i]->paper_ok && fits[i]->paper_hi > len) len = fits[i]->paper_hi;
    }
    if (o->boot < 2 || len < 2 || (size_t)len >= r->m) return 0;
    struct sym_boot *bt = sym_boot_new(s, r->m, r->L, len, o->q, o->nq);
    int R = o->boot;
    double *v = malloc((size_t)nf * 3 * (size_t)R * sizeof *v);
    struct sym_block *blk = malloc((size_t)len * sizeof *blk);
    if (!bt || !v || !blk) {
        sym_boot_free(bt);
        free(v);
        free(blk);
        return -1;
    }
    b->replicates = R, b->len = len;
    b->block = o->boot_block ? o->boot_block : sym_boot_block_auto(r->m, len);
    uint64_t rng = o->boot_seed;
    int nok[1 + SYM_MAX_Q][3] = {{0}};
    for (int rep = 0; rep < R; rep++) {
        sym_boot_replicate(bt, b->block, &rng, blk);
        for (int i = 0; i < nf; i++) {
            const struct ana_fit *f = fits[i];
            int k = f->k;
            struct sym_window w = {f->lo, f->hi, 0}, pw = {1, f->paper_hi, 0};
            struct sym_est e;
            struct fit_line pl;
            double *vi = v + (size_t)i * 3 * (size_t)R;
            if (f->ok && sym_estimate(blk, len, k, w, f->est, &e) == 0) {
                vi[nok[i][0]++] = e.value;
                vi[R + nok[i][1]++] = f->est == SYM_EST_SLOPE ? e.plateau : e.slope.slope;
            }
            if (f->paper_ok && sym_fit_window(blk, len, paper_h(k), pw, &pl) == 0)
                vi[2 * R + nok[i][2]++] = pl.slope;
        }
    }
    for (int i = 0; i < nf; i++) {
        struct ana_fit *f = fits[i];
        const double *vi = v + (size_t)i * 3 * (size_t)R;
        f->se_boot = sd(vi, nok[i][0]);
        f->alt_se_boot = sd(vi + R, nok[i][1]);
        f->paper_se_boot = sd(vi + 2 * R, nok[i][2]);
        if (f->ok) f->f.se_slope = quad(f->se_window, f->se_boot);
    }
    sym_boot_free(bt);
    free(v);
    free(blk);
    return 0;
}

static void fit_words(const struct ana_opts *o, struct ana_result *r)
{
    int cap = r->sat.detected ? r->sat.from_n : 0;
    struct sym_window rare = sym_window_default(r->blocks, r->nb, r->L, 1, cap);
    struct sym_window freq = sym_window_default(r->blocks, r->nb, r->L, 0, cap);
    if (o->fit_n[0] > 0) {
        rare.lo = freq.lo = o->fit_n[0];
        rare.hi = freq.hi = o->fit_n[1] < r->nb ? o->fit_n[1] : r->nb;
        rare.user = freq.user = 1;
    }
    fit_entropy(o, r, o->k0_h, rare, &r->k0);
    for (int k = 0; k < o->nq; k++)
        fit_entropy(o, r, k, o->q[k] < 1 ? rare : freq, &r->kq[k]);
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
    /* n b <= 64 bits: at most 64 one-digit letters, or 64 / b letters of b / 3 + 1 digits */
    char word[SYM_MAX_LEN * 3 + 1], *p = word;
    for (int i = c->n - 1; i >= 0; i--) {
        int s = (int)((code >> (b * i)) & ((1ULL << b) - 1)) + 1;
        p += snprintf(p, (size_t)(word + sizeof word - p), c->L > 9 && i < c->n - 1 ? "-%d" : "%d",
                      s);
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
    fprintf(fp, ",h_lnN");
    for (int k = 0; k < o->nq; k++)
        fprintf(fp, ",h%g", o->q[k]);
    fprintf(fp, ",lnN_chao1,h_lnN_chao1\n");
    for (int n = 1; n <= r->nb; n++) {
        const struct sym_block *b = &r->blocks[n - 1];
        fprintf(fp, "%d,%llu,%llu,%llu,%llu,%.10g,%d,%d,%.10g", n, (unsigned long long)b->words,
                (unsigned long long)b->distinct, (unsigned long long)b->singles,
                (unsigned long long)b->doubles, sym_unseen(b), sym_well_sampled(b, 0),
                sym_well_sampled(b, 1), log((double)b->distinct));
        for (int k = 0; k < o->nq; k++)
            fprintf(fp, ",%.10g", b->renyi[k]);
        /* h(n) = H(n+1) - H(n): empty in the last row */
        for (int k = -1; k < o->nq; k++)
            if (n < r->nb)
                fprintf(fp, ",%.10g", sym_block_h(b + 1, k) - sym_block_h(b, k));
            else
                fprintf(fp, ",nan");
        fprintf(fp, ",%.10g,", sym_block_h(b, SYM_H_CHAO1));
        if (n < r->nb)
            fprintf(fp, "%.10g\n", sym_block_h(b + 1, SYM_H_CHAO1) - sym_block_h(b, SYM_H_CHAO1));
        else
            fprintf(fp, "nan\n");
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

static int symbols(const struct ana_opts *o, const uint32_t *s, const char *dir,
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
    if (boot_words(o, s, r) != 0) {
        sym_index_free(ix);
        snprintf(err, errlen, "out of memory in the bootstrap");
        return -1;
    }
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
    /* a row: "%.9f,%d,%.10g" then ",%.10g" per window and coordinate, formatted by
     * engine/numfmt.c (the same bytes as printf, a twentieth of the time) into one buffer */
    size_t cap = 128 + 48 * ((size_t)N + (size_t)d), n;
    char *row = malloc(cap);
    if (!row) {
        fclose(fp);
        snprintf(err, errlen, "out of memory writing section.csv");
        return -1;
    }
    for (size_t i = 0; i < r->m; i++) {
        const double *w = in->w + (first + i) * (size_t)N;
        double sum = 0;
        for (int k = 0; k < N; k++)
            sum += w[k];
        n = numfmt_f(row, 48, in->time[first + i], 9);
        n += (size_t)snprintf(row + n, 16, ",%d,", in->sym[first + i] + 1);
        n += numfmt_g(row + n, 40, sum, 10);
        for (int k = 0; k < N + d; k++) {
            row[n++] = ',';
            n += numfmt_g(row + n, 40, k < N ? w[k] : u[i * (size_t)d + (size_t)(k - N)], 10);
        }
        row[n++] = '\n';
        fwrite(row, 1, n, fp);
    }
    free(row);
    return close_out(fp, "section.csv", err, errlen);
}

static int dims_out(const char *dir, const struct ana_result *r, char *err, size_t errlen)
{
    FILE *fp = open_out(dir, "dimensions.csv", err, errlen);
    if (!fp) return -1;
    fprintf(fp, "k,eps,log10_eps,boxes,log10_N,S2,log10_S2,fit_D0,fit_D2,boxes_mean,"
                "boxes_anchored,local_D0,local_D2\n");
    for (int k = 0; k < r->nscales; k++) {
        const struct frac_scale *s = &r->scales[k];
        fprintf(fp, "%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d,%.10g,%llu,%.10g,%.10g\n", k,
                s->eps, log10(s->eps), s->boxes, log10(s->boxes), s->s2,
                s->s2 > 0 ? log10(s->s2) : NAN, k >= r->d0.lo && k <= r->d0.hi,
                k >= r->d2.lo && k <= r->d2.hi, s->boxes_mean,
                (unsigned long long)s->boxes_anchored, k ? frac_local_slope(r->scales, k, 0) : NAN,
                k ? frac_local_slope(r->scales, k, 2) : NAN);
    }
    return close_out(fp, "dimensions.csv", err, errlen);
}

/* D0 (q = 0) or D2 (q = 2): the log-log fit over its window (chosen from the local slopes
 * unless --fit-eps); se_window the larger of GSL's error and how far the fit moves when the
 * window loses its coarsest or its finest scale, and, when the local slopes have no plateau,
 * their largest distance from the fit. */
static void fit_dim(const struct ana_opts *o, struct ana_result *r, int q, struct ana_fit *f)
{
    int lo, hi, user = o->fit_eps[1] > 0;
    if (user) frac_window_eps(r->scales, r->nscales, o->fit_eps[0], o->fit_eps[1], &lo, &hi);
    int found = -1;
    if (!user) found = frac_window_auto(r->scales, r->nscales, r->m, q, &lo, &hi);
    memset(f, 0, sizeof *f);
    f->lo = lo, f->hi = hi, f->user = user;
    f->plateau_found = found;
    f->se_boot = f->alt_se_boot = f->paper_se_boot = NAN;
    f->ok = hi >= lo + 1 && frac_fit(r->scales, lo, hi, q, &f->f) == 0;
    if (!f->ok) return;
    f->se_fit = f->f.se_slope;
    double spread = NAN;
    struct fit_line g;
    if (hi - lo >= 2 && frac_fit(r->scales, lo + 1, hi, q, &g) == 0)
        spread = fabs(g.slope - f->f.slope);
    if (hi - lo >= 2 && frac_fit(r->scales, lo, hi - 1, q, &g) == 0)
        spread =
            isnan(spread) ? fabs(g.slope - f->f.slope) : fmax(spread, fabs(g.slope - f->f.slope));
    f->se_window = isnan(f->se_fit) ? spread : isnan(spread) ? f->se_fit : fmax(spread, f->se_fit);
    if (found == 0) /* no scaling region: the local slopes' range is the honest uncertainty */
        for (int k = lo + 1; k <= hi; k++)
            f->se_window = fmax(f->se_window, fabs(frac_local_slope(r->scales, k, q) - f->f.slope));
    f->f.se_slope = f->se_window;
}

/* D0 and D2 re-measured on moving-block replicates of the points (frac_boot.h). */
static int boot_dims(const struct ana_opts *o, const double *u, struct ana_result *r)
{
    struct ana_fit *f[2] = {&r->d0, &r->d2};
    int lo = 64, hi = -1;
    for (int i = 0; i < 2; i++)
        if (f[i]->ok) {
            lo = f[i]->lo < lo ? f[i]->lo : lo;
            hi = f[i]->hi > hi ? f[i]->hi : hi;
        }
    if (o->boot < 2 || hi < lo) return 0;
    struct frac_boot *fb = frac_boot_new(u, r->m, r->pdim, r->scales, lo, hi, FRAC_BOOT_GRIDS);
    int R = o->boot;
    double *v = malloc(2 * (size_t)R * sizeof *v);
    if (!fb || !v) {
        frac_boot_free(fb);
        free(v);
        return -1;
    }
    r->boot.points_block = o->boot_block ? o->boot_block : sym_boot_block_auto(r->m, 1);
    uint64_t rng = o->boot_seed ^ 0x5bd1e995u; /* not the symbols' stream */
    struct frac_scale sc[ANA_MAX_SCALES];
    int nok[2] = {0, 0};
    for (int rep = 0; rep < R; rep++) {
        frac_boot_replicate(fb, r->boot.points_block, &rng, sc);
        for (int i = 0; i < 2; i++) {
            struct fit_line g;
            if (f[i]->ok && frac_fit(sc, f[i]->lo, f[i]->hi, 2 * i, &g) == 0)
                v[(size_t)i * (size_t)R + (size_t)nok[i]++] = g.slope;
        }
    }
    for (int i = 0; i < 2; i++) {
        f[i]->se_boot = sd(v + (size_t)i * (size_t)R, nok[i]);
        if (f[i]->ok) f[i]->f.se_slope = quad(f[i]->se_window, f[i]->se_boot);
    }
    frac_boot_free(fb);
    free(v);
    return 0;
}

static void fit_dims(const struct ana_opts *o, struct ana_result *r)
{
    fit_dim(o, r, 0, &r->d0);
    fit_dim(o, r, 2, &r->d2);
}

static int section(const struct ana_opts *o, const struct ana_input *in, size_t first,
                   const char *dir, struct ana_result *r, char *err, size_t errlen)
{
    if (!in->w) return 0; /* a narrow losses.csv: no section (docs/formats.md) */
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
            if (boot_dims(o, u, r) != 0) {
                snprintf(err, errlen, "out of memory in the bootstrap of the dimensions");
                rc = -1;
            }
            if (rc == 0) rc = dims_out(dir, r, err, errlen);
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

/* exp_lyapunov.c: the Lyapunov experiment (exp_lyapunov.h). */
#include "chaos/exp_lyapunov.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/fit.h"
#include "chaos/workers.h"

void lyapunov_defaults(struct lyapunov_opts *o)
{
    memset(o, 0, sizeof *o);
    o->bases = 200;
    o->horizon = 60;
    o->skip = 500 * TC_S;
    o->spacing = 90 * TC_S;
    o->delta = 0.01;
    o->saturate = 10;
    o->anarender = 1;
}

struct job {
    const struct lyapunov_opts *o;
    struct chaos_engine *base; /* clones of the reference at each base point */
};

/* One base point: d[k] = |dw| after the reference's k-th loss event from the base (k >= 1),
 * d[0] = |dw0|; -1 marks "not reached" (saturated before, or the run ended). */
static int task(void *ctx, size_t i, struct wp_out *out)
{
    const struct job *j = ctx;
    const struct lyapunov_opts *o = j->o;
    const struct chaos_engine *b = &j->base[i];
    struct chaos_engine ref, twin;
    struct chaos_rec rr, rt;
    double *d = malloc(((size_t)o->horizon + 1) * sizeof *d);
    double *dw = malloc((size_t)b->nflows * sizeof *dw + 1);
    if (!d || !dw) {
        free(d);
        free(dw);
        return -1;
    }
    if (b->ops->clone(&ref, b) != 0) {
        free(d);
        free(dw);
        return -1;
    }
    if (b->ops->clone(&twin, b) != 0) {
        ref.ops->free(&ref);
        free(d);
        free(dw);
        return -1;
    }
    chaos_rec_init(&rr, ref.nflows);
    chaos_rec_init(&rt, ref.nflows);
    ref.ops->attach(&ref, &rr);
    twin.ops->attach(&twin, &rt);
    for (int f = 0; f < ref.nflows; f++)
        dw[f] = o->delta / sqrt((double)ref.nflows);
    twin.ops->perturb(&twin, dw);
    free(dw);
    d[0] = chaos_eng_distance(&ref, &twin, NULL);
    for (long k = 1; k <= o->horizon; k++)
        d[k] = -1;
    size_t n0 = rr.n;
    while (rr.n - n0 < (size_t)o->horizon) {
        if (ref.ops->next_loss(&ref, &rr, TC_NEVER)) break;
        twin.ops->run(&twin, ref.ops->now(&ref));
        double x = chaos_eng_distance(&ref, &twin, NULL);
        for (size_t k = rr.n - n0; k >= 1 && k <= (size_t)o->horizon && d[k] < 0; k--)
            d[k] = x; /* several losses in one instant share its distance */
        if (x >= o->saturate) break;
    }
    int bad = wp_out_put(out, d, ((size_t)o->horizon + 1) * sizeof *d);
    free(d);
    ref.ops->free(&ref);
    twin.ops->free(&twin);
    chaos_rec_free(&rr);
    chaos_rec_free(&rt);
    return bad ? -1 : 0;
}

static struct lyapunov_base base_exponent(const double *d, const struct lyapunov_opts *o)
{
    struct lyapunov_base b = {1, 0, 0, 0, NAN};
    long last = 0;
    for (long k = 1; k <= o->horizon && d[k] >= 0; k++) {
        last = k;
        if (d[k] == 0) {
            b.converged = 1; /* fell into the reference's cell: no exponent */
            return b;
        }
        if (d[k] >= o->saturate) {
            b.saturated = 1;
            break;
        }
    }
    if (last == 0) {
        b.done = -1; /* no loss event at all: not measured */
        return b;
    }
    b.n = last;
    b.lambda = log(d[last] / d[0]) / (double)last;
    return b;
}

static int check(const struct scenario *sc, const struct lyapunov_opts *o, char *err, size_t len)
{
    if (o->bases < 1 || o->horizon < 1 || o->spacing <= 0 || o->skip < 0 || !(o->delta > 0) ||
        !(o->saturate > 0)) {
        snprintf(err, len, "bases, horizon, spacing, delta and saturate must be positive");
        return EXP_BADINPUT;
    }
    return exp_check_bases(sc, o->bases, o->skip, o->spacing, err, len);
}

/* Per base point, and the ensemble (a saturated base point keeps its saturated value: no
 * drop-out bias). */
static int statistics(const struct lyapunov_opts *o, const struct wp *pool,
                      struct lyapunov_result *r)
{
    size_t H = (size_t)o->horizon;
    double *sum = calloc(H + 1, sizeof *sum), *sum2 = calloc(H + 1, sizeof *sum2);
    long *cnt = calloc(H + 1, sizeof *cnt);
    r->mean = calloc(H + 1, sizeof *r->mean);
    r->se = calloc(H + 1, sizeof *r->se);
    r->cnt = calloc(H + 1, sizeof *r->cnt);
    if (!sum || !sum2 || !cnt || !r->mean || !r->se || !r->cnt) {
        free(sum), free(sum2), free(cnt);
        return EXP_FAIL;
    }
    double ls = 0, ls2 = 0;
    for (long i = 0; i < o->bases; i++) {
        const struct wp_result *res = &pool->res[i];
        struct lyapunov_base *b = &r->base[i];
        b->done = res->done;
        if (!res->done || res->status != 0 || res->n != (H + 1) * sizeof(double)) continue;
        r->done++;
        const double *d = (const double *)(const void *)res->data;
        *b = base_exponent(d, o);
        int ok = b->done == 1;
        b->done = 1;
        if (!ok) continue;
        if (b->converged) {
            r->converged++;
            continue;
        }
        r->saturated += b->saturated;
        ls += b->lambda;
        ls2 += b->lambda * b->lambda;
        r->measured++;
        for (long k = 1; k <= (b->saturated ? o->horizon : b->n); k++) {
            double y = log(d[k <= b->n ? k : b->n] / d[0]);
            sum[k] += y;
            sum2[k] += y * y;
            cnt[k]++;
        }
    }
    long nl = r->measured;
    r->lambda = nl ? ls / (double)nl : NAN;
    r->lambda_se =
        nl > 1 ? sqrt((ls2 - ls * ls / (double)nl) / (double)(nl - 1) / (double)nl) : NAN;
    /* second estimate: slope of the ensemble mean over k while it is below half the
     * saturation level ln(X/|dw0|) (the linear regime) */
    double fx[4096], fy[4096];
    size_t nf = 0;
    fx[nf] = 0, fy[nf++] = 0;
    r->lambda_fit = r->lambda_fit_se = NAN;
    double half = 0.5 * log(o->saturate / o->delta);
    for (size_t k = 1; k <= H && nf < 4096 && cnt[k] > 0 &&
                       sum[k - 1] / (double)(cnt[k - 1] ? cnt[k - 1] : 1) < half;
         k++) {
        fx[nf] = (double)k;
        fy[nf++] = sum[k] / (double)cnt[k];
        r->kfit = k;
    }
    struct fit_line fl;
    if (nf >= 3 && fit_linear(fx, fy, nf, &fl) == 0) {
        r->lambda_fit = fl.slope;
        r->lambda_fit_se = fl.se_slope;
    }
    r->cnt[0] = nl; /* k = 0: ln 1 = 0 for every measured base point */
    r->nk = 1;
    for (size_t k = 1; k <= H && cnt[k] > 0; k++, r->nk++) {
        double m = sum[k] / (double)cnt[k];
        r->mean[k] = m;
        r->se[k] =
            cnt[k] > 1
                ? sqrt(fmax(0, (sum2[k] - sum[k] * m) / (double)(cnt[k] - 1)) / (double)cnt[k])
                : NAN;
        r->cnt[k] = cnt[k];
    }
    free(sum), free(sum2), free(cnt);
    return EXP_OK;
}

int lyapunov_run(const struct scenario *sc, const struct lyapunov_opts *o,
                 const struct exp_ctl *ctl, struct lyapunov_result *r, char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    chaos_rec_init(&r->rec, sc->nflows);
    r->duration = sc->duration;
    int rc = check(sc, o, err, len);
    if (rc) return rc;
    r->nbases = o->bases;
    r->base = calloc((size_t)o->bases, sizeof *r->base);
    struct chaos_engine *bases = calloc((size_t)o->bases, sizeof *bases);
    if (!bases || !r->base) {
        free(bases);
        snprintf(err, len, "out of memory");
        return EXP_FAIL;
    }
    /* the reference: one run, cloned at every base point */
    rc =
        exp_reference(ctl, sc, o->skip, o->spacing, o->bases, &r->rec, bases, &r->engine, err, len);
    if (rc) {
        free(bases);
        return rc;
    }
    struct job job = {o, bases};
    struct wp pool = {0};
    struct wp_opts wo;
    exp_pool_opts(ctl, "lyapunov", &wo);
    int prc = wp_run(&pool, (size_t)o->bases, task, &job, &wo);
    for (long i = 0; i < o->bases; i++)
        bases[i].ops->free(&bases[i]);
    free(bases);
    if (prc == WP_FAILED) {
        snprintf(err, len, "%s", pool.err);
        wp_free(&pool);
        return EXP_FAIL;
    }
    r->complete = prc == WP_DONE;
    rc = statistics(o, &pool, r);
    wp_free(&pool);
    if (rc) {
        snprintf(err, len, "out of memory");
        return rc;
    }
    rc = exp_entropies(sc, &r->rec, o->skip, o->anadir, o->anarender, &r->ent, err, len);
    if (rc) return rc;
    r->K1 = r->ent.ok[1] ? r->ent.K[1] : NAN;
    r->K1_se = r->ent.ok[1] ? r->ent.se[1] : NAN;
    return EXP_OK;
}

void lyapunov_free(struct lyapunov_result *r)
{
    chaos_rec_free(&r->rec);
    free(r->base);
    free(r->mean);
    free(r->se);
    free(r->cnt);
    memset(r, 0, sizeof *r);
}

int lyapunov_write_curve(const char *path, const struct lyapunov_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "k,mean_ln_growth,se,bases\n0,0,0,%ld\n", r->measured);
    for (size_t k = 1; k < r->nk; k++)
        fprintf(fp, "%zu,%.10g,%.10g,%ld\n", k, r->mean[k], r->se[k], r->cnt[k]);
    return exp_close(fp);
}

int lyapunov_write_bases(const char *path, const struct lyapunov_opts *o,
                         const struct lyapunov_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "base,time_s,done,converged,saturated,loss_events,lambda\n");
    for (long i = 0; i < r->nbases; i++) {
        const struct lyapunov_base *b = &r->base[i];
        fprintf(fp, "%ld,%.9f,%d,%d,%d,%ld,%.10g\n", i, tc_to_s(o->skip + i * o->spacing), b->done,
                b->converged, b->saturated, b->n, b->lambda);
    }
    return exp_close(fp);
}

int lyapunov_write_script(const char *dir, const struct lyapunov_opts *o,
                          const struct lyapunov_result *r)
{
    FILE *fp = chaos_gp_begin(dir, "lyapunov", "growth of |dw| per loss event, and K1");
    if (!fp) return -1;
    double lam = r->lambda, lam_fit = r->lambda_fit, K1 = r->K1;
    double ymax = log(o->saturate / o->delta);
    /* twice as far as the steepest line takes to reach saturation */
    double slope = isfinite(lam) && lam > 0 ? lam : isfinite(K1) && K1 > 0 ? K1 : 1;
    fprintf(fp,
            "set title \"mean ln(|dw_k|/|dw_0|) over base points\"\nset xlabel \"loss events k\"\n"
            "set ylabel \"<ln(|dw_k|/|dw_0|)>\"\nset key top left\nset xrange [0:%.0f]\n"
            "set yrange [-1:%.10g]\n",
            ceil(2 * ymax / slope) + 1, ymax + 1.5);
    fprintf(fp,
            "plot \"lyapunov.csv\" skip 1 using 1:2:3 with yerrorbars pt 7 ps 0.6 title "
            "\"ensemble mean (saturated points held)\", %.10g with lines lc rgb \"#888888\" dt 3 "
            "title \"saturation ln(X/|dw_0|)\"",
            ymax);
    if (isfinite(lam))
        fprintf(fp, ", %.10g * x with lines lw 1.5 title \"<lambda> k, <lambda> = %.3f\"", lam,
                lam);
    if (isfinite(lam_fit))
        fprintf(fp, ", %.10g * x with lines lw 1.5 dt 4 title \"ensemble slope %.3f\"", lam_fit,
                lam_fit);
    if (isfinite(K1))
        fprintf(fp, ", %.10g * x with lines lw 1.5 dt 2 title \"K1 k, K1 = %.3f\"", K1, K1);
    fputc('\n', fp);
    return chaos_gp_end(fp);
}

int lyapunov_write_json(const char *path, const struct scenario *sc, const struct lyapunov_opts *o,
                        const struct lyapunov_result *r, int rendered, const char *notice)
{
    json_t *j = exp_json_head("lyapunov", r->engine, sc);
    json_object_set_new(j, "duration_s", json_real(tc_to_s(r->duration)));
    json_object_set_new(j, "loss_events", json_integer((json_int_t)r->rec.n));
    json_object_set_new(j, "bases",
                        json_pack("{s:I, s:I, s:I, s:I, s:I, s:f, s:f}", "requested",
                                  (json_int_t)o->bases, "done", (json_int_t)r->done,
                                  "converged_to_reference", (json_int_t)r->converged, "measured",
                                  (json_int_t)r->measured, "saturated", (json_int_t)r->saturated,
                                  "first_s", tc_to_s(o->skip), "spacing_s", tc_to_s(o->spacing)));
    json_object_set_new(j, "delta", json_real(o->delta));
    json_object_set_new(j, "horizon", json_integer(o->horizon));
    json_object_set_new(j, "saturate", json_real(o->saturate));
    json_object_set_new(
        j, "lambda",
        json_pack("{s:o, s:o, s:s, s:s}", "mean", exp_jreal(r->lambda), "se",
                  exp_jreal(r->lambda_se), "per", "loss event", "definition",
                  "mean over base points of ln(|dw_n|/|dw_0|)/n, n = loss events until |dw| >= "
                  "saturate (or horizon)"));
    json_object_set_new(
        j, "lambda_ensemble_fit",
        json_pack("{s:o, s:o, s:[i, I], s:s}", "slope", exp_jreal(r->lambda_fit), "se",
                  exp_jreal(r->lambda_fit_se), "k", 0, (json_int_t)r->kfit, "definition",
                  "slope of <ln(|dw_k|/|dw_0|)> (a saturated base point held at its value) vs "
                  "k, below half of ln(saturate/delta)"));
    json_object_set_new(j, "K1", exp_jK1(&r->ent));
    json_object_set_new(j, "lambda_minus_K1", exp_jreal(r->lambda - r->K1));
    json_object_set_new(j, "figures", exp_jfigures(rendered, notice));
    json_object_set_new(j, "complete", json_boolean(r->complete));
    return exp_json_write(path, j);
}

int lyapunov_write(const char *dir, const struct scenario *sc, const struct lyapunov_opts *o,
                   const struct lyapunov_result *r, int render, char *notice, size_t len)
{
    char path[4200];
#define P(name) (snprintf(path, sizeof path, "%s/%s", dir, name), path)
    int bad = lyapunov_write_curve(P("lyapunov.csv"), r) != 0;
    bad |= lyapunov_write_bases(P("bases.csv"), o, r) != 0;
    bad |= exp_write_losses(P("losses.csv"), sc, &r->rec, 0, r->rec.n) != 0;
    bad |= lyapunov_write_script(dir, o, r) != 0;
    static const char *const figs[] = {"lyapunov", NULL};
    int rendered = !bad && exp_render(dir, figs, render, notice, len);
    bad |= lyapunov_write_json(P("lyapunov.json"), sc, o, r, rendered, notice) != 0;
#undef P
    return bad ? -1 : 0;
}

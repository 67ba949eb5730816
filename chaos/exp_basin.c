/* exp_basin.c: the basin experiment (exp_basin.h). */
#include "chaos/exp_basin.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/workers.h"

void basin_defaults(struct basin_opts *o)
{
    memset(o, 0, sizeof *o);
    o->at = 120 * TC_S;
    o->radius = 0.002;
    o->grid = 7;
    o->halvings = 1;
    o->seed = 1;
}

static uint64_t splitmix(uint64_t x)
{
    uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* A grid point, or the i-th sample of a counter-based generator (so the perturbation of task
 * i never depends on which worker runs it). */
void basin_perturbation(const struct basin_opts *o, int n, size_t i, double *dw)
{
    for (int f = 0; f < n; f++) {
        if (o->samples) {
            uint64_t r = splitmix(o->seed * 0x100000001b3ULL + i * (uint64_t)n + (uint64_t)f);
            dw[f] = o->radius * (2.0 * ((double)(r >> 11) * 0x1.0p-53) - 1.0);
        } else {
            long j = (long)(i % (size_t)o->grid);
            i /= (size_t)o->grid;
            dw[f] = o->grid == 1 ? 0 : o->radius * (2.0 * (double)j / (double)(o->grid - 1) - 1.0);
        }
    }
}

size_t basin_ntasks(const struct basin_opts *o, int nflows)
{
    double n = o->samples ? (double)o->samples : pow((double)o->grid, nflows);
    return n > 1e8 ? 0 : (size_t)n;
}

struct job {
    const struct basin_opts *o;
    const struct chaos_engine *base; /* the reference at T */
    int nflows;
};

static int all_halved(const struct chaos_engine *e, const uint64_t *h0, long times)
{
    for (int f = 0; f < e->nflows; f++)
        if (e->ops->halvings(e, f) < h0[f] + (uint64_t)times) return 0;
    return 1;
}

static int task(void *ctx, size_t i, struct wp_out *out)
{
    const struct job *j = ctx;
    const struct chaos_engine *b = j->base;
    struct chaos_engine ref, twin;
    struct basin_outcome oc = {0, 0, 0, 0};
    if (b->ops->clone(&ref, b) != 0) return -1;
    if (b->ops->clone(&twin, b) != 0) {
        ref.ops->free(&ref);
        return -1;
    }
    uint64_t *h0 = malloc((size_t)ref.nflows * sizeof *h0 + 1);
    double *dw = malloc((size_t)ref.nflows * sizeof *dw + 1);
    if (!h0 || !dw) {
        free(h0);
        free(dw);
        ref.ops->free(&ref);
        twin.ops->free(&twin);
        return -1;
    }
    for (int f = 0; f < ref.nflows; f++)
        h0[f] = ref.ops->halvings(&ref, f);
    basin_perturbation(j->o, j->nflows, i, dw);
    twin.ops->perturb(&twin, dw);
    free(dw);
    /* step both in lockstep, instant by instant, until each has halved every window */
    while (!(all_halved(&ref, h0, j->o->halvings) && all_halved(&twin, h0, j->o->halvings))) {
        tc_time ta = ref.ops->next_time(&ref), tb = twin.ops->next_time(&twin);
        if (ta == TC_NEVER || tb == TC_NEVER) {
            oc.ended = 1;
            break;
        }
        tc_time t = ta < tb ? ta : tb;
        ref.ops->run(&ref, t);
        twin.ops->run(&twin, t);
    }
    oc.t_compare = tc_to_s(ref.ops->now(&ref));
    oc.dist = chaos_eng_distance(&ref, &twin, NULL);
    if (!oc.ended) oc.converged = ref.ops->same(&ref, &twin);
    free(h0);
    ref.ops->free(&ref);
    twin.ops->free(&twin);
    return wp_out_put(out, &oc, sizeof oc) ? -1 : 0;
}

/* The reference's windows at every instant they changed up to until (Fig. 8's green line). */
static int trajectory(const struct chaos_engine *base, tc_time until, struct basin_result *r)
{
    struct chaos_engine e;
    size_t n = (size_t)base->nflows, cap = 0;
    double *last = malloc((2 * n + 1) * sizeof *last), *w = last + n;
    if (!last || base->ops->clone(&e, base) != 0) {
        free(last);
        return -1;
    }
    e.ops->windows(&e, last);
    tc_time t = e.ops->now(&e);
    int rc = 0;
    for (;;) {
        if (r->ntraj == cap) {
            cap = cap ? 2 * cap : 1024;
            tc_time *tt = realloc(r->traj_t, cap * sizeof *tt);
            if (tt) r->traj_t = tt;
            double *ww = realloc(r->traj_w, cap * n * sizeof *ww);
            if (ww) r->traj_w = ww;
            if (!tt || !ww) {
                rc = -1;
                break;
            }
        }
        r->traj_t[r->ntraj] = t;
        memcpy(r->traj_w + r->ntraj * n, last, n * sizeof *last);
        r->ntraj++;
        for (; (t = e.ops->next_time(&e)) != TC_NEVER && t <= until;) {
            e.ops->run(&e, t);
            e.ops->windows(&e, w);
            if (memcmp(w, last, n * sizeof *w) != 0) break;
        }
        if (t == TC_NEVER || t > until) break;
        t = e.ops->now(&e);
        memcpy(last, w, n * sizeof *w);
    }
    e.ops->free(&e);
    free(last);
    return rc;
}

static void statistics(const struct basin_opts *o, const struct wp *pool, struct basin_result *r,
                       double *dw)
{
    int n = r->nflows;
    r->rmax = o->radius * sqrt((double)n);
    r->min_div = r->min_div_inf = INFINITY;
    double max_conv = 0, max_conv_inf = 0;
    for (size_t i = 0; i < r->ntasks; i++) {
        const struct wp_result *res = &pool->res[i];
        if (!res->done || res->status != 0 || res->n != sizeof(struct basin_outcome)) continue;
        struct basin_outcome *oc = &r->out[i];
        memcpy(oc, res->data, sizeof *oc);
        r->done[i] = 1;
        double nrm = 0, inf = 0;
        basin_perturbation(o, n, i, dw);
        for (int f = 0; f < n; f++) {
            nrm += dw[f] * dw[f];
            inf = fmax(inf, fabs(dw[f]));
        }
        nrm = sqrt(nrm);
        r->ndone++;
        r->nended += oc->ended;
        if (oc->ended) continue;
        int b = r->rmax > 0 ? (int)(nrm / r->rmax * BASIN_NBINS) : 0;
        b = b >= BASIN_NBINS ? BASIN_NBINS - 1 : b;
        r->bin_n[b]++;
        if (oc->converged) {
            r->nconv++;
            r->bin_c[b]++;
            max_conv = fmax(max_conv, nrm);
            max_conv_inf = fmax(max_conv_inf, inf);
        } else {
            r->min_div_inf = fmin(r->min_div_inf, inf);
            r->min_div = fmin(r->min_div, nrm);
        }
    }
    r->max_conv = r->nconv ? max_conv : NAN;
    r->max_conv_inf = r->nconv ? max_conv_inf : NAN;
    long cmp = r->ndone - r->nended;
    r->fraction = cmp > 0 ? (double)r->nconv / (double)cmp : NAN;
}

int basin_run(const struct scenario *sc, const struct basin_opts *o, const struct exp_ctl *ctl,
              struct basin_result *r, char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    r->nflows = sc->nflows;
    if (o->at < 0 || o->at >= sc->duration) {
        snprintf(err, len, "--at %g s is not before the end of the run (%g s)", tc_to_s(o->at),
                 tc_to_s(sc->duration));
        return EXP_BADINPUT;
    }
    if (o->grid < 1 || o->halvings < 1 || o->samples < 0 || !(o->radius >= 0)) {
        snprintf(err, len, "grid and halvings must be >= 1, samples and radius >= 0");
        return EXP_BADINPUT;
    }
    r->ntasks = basin_ntasks(o, sc->nflows);
    if (r->ntasks == 0) {
        snprintf(err, len, "--grid %ld with %d flows is %.3g perturbations (max 1e8)", o->grid,
                 sc->nflows, o->samples ? (double)o->samples : pow((double)o->grid, sc->nflows));
        return EXP_BADINPUT;
    }
    struct chaos_engine base;
    int rc = exp_engine(ctl, sc, &base, err, len);
    if (rc) return rc;
    r->engine = base.ops->name;
    base.ops->run(&base, o->at);
    r->w0 = malloc((size_t)sc->nflows * sizeof *r->w0 + 1);
    if (!r->w0) {
        base.ops->free(&base);
        snprintf(err, len, "out of memory");
        return EXP_FAIL;
    }
    base.ops->windows(&base, r->w0);
    struct job job = {o, &base, sc->nflows};
    struct wp pool;
    struct wp_opts wo;
    exp_pool_opts(ctl, "basin", &wo);
    int prc = wp_run(&pool, r->ntasks, task, &job, &wo);
    r->done = calloc(r->ntasks, sizeof *r->done);
    r->out = calloc(r->ntasks, sizeof *r->out);
    double *dw = malloc((size_t)sc->nflows * sizeof *dw + 1); /* statistics' scratch */
    tc_time tw = o->at + 2 * TC_S < sc->duration ? o->at + 2 * TC_S : sc->duration;
    if (prc == WP_FAILED) {
        snprintf(err, len, "%s", pool.err);
        rc = EXP_FAIL;
    } else if (!r->done || !r->out || !dw || trajectory(&base, tw, r) != 0) {
        snprintf(err, len, "out of memory");
        rc = EXP_FAIL;
    } else {
        r->complete = prc == WP_DONE;
        statistics(o, &pool, r, dw);
    }
    free(dw);
    wp_free(&pool);
    base.ops->free(&base);
    return rc;
}

void basin_free(struct basin_result *r)
{
    free(r->w0);
    free(r->done);
    free(r->out);
    free(r->traj_t);
    free(r->traj_w);
    memset(r, 0, sizeof *r);
}

int basin_write_cells(const char *path, const struct basin_opts *o, const struct basin_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    int n = r->nflows;
    double *dw = malloc((size_t)n * sizeof *dw + 1);
    if (!dw) {
        fclose(fp);
        return -1;
    }
    fprintf(fp, "task");
    for (int f = 0; f < n; f++)
        fprintf(fp, ",dw%d", f + 1);
    fprintf(fp, ",norm,linf,converged,t_compare,dist_at_compare\n");
    for (size_t i = 0; i < r->ntasks; i++) {
        if (!r->done[i]) continue;
        const struct basin_outcome *oc = &r->out[i];
        double nrm = 0, inf = 0;
        basin_perturbation(o, n, i, dw);
        fprintf(fp, "%zu", i);
        for (int f = 0; f < n; f++) {
            fprintf(fp, ",%.17g", dw[f]);
            nrm += dw[f] * dw[f];
            inf = fmax(inf, fabs(dw[f]));
        }
        fprintf(fp, ",%.17g,%.17g,%d,%.9f,%.17g\n", sqrt(nrm), inf, oc->converged, oc->t_compare,
                oc->dist);
    }
    free(dw);
    return exp_close(fp);
}

int basin_write_fraction(const char *path, const struct basin_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "norm_lo,norm_hi,perturbations,converged,fraction\n");
    for (int b = 0; b < BASIN_NBINS; b++)
        fprintf(fp, "%.10g,%.10g,%ld,%ld,%.10g\n", r->rmax * b / BASIN_NBINS,
                r->rmax * (b + 1) / BASIN_NBINS, r->bin_n[b], r->bin_c[b],
                r->bin_n[b] ? (double)r->bin_c[b] / (double)r->bin_n[b] : NAN);
    return exp_close(fp);
}

int basin_write_trajectory(const char *path, const struct basin_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    size_t n = (size_t)r->nflows;
    fprintf(fp, "time");
    for (size_t f = 0; f < n; f++)
        fprintf(fp, ",w%zu", f + 1);
    fputc('\n', fp);
    for (size_t k = 0; k < r->ntraj; k++) {
        fprintf(fp, "%.9f", tc_to_s(r->traj_t[k]));
        for (size_t f = 0; f < n; f++)
            fprintf(fp, ",%.17g", r->traj_w[k * n + f]);
        fputc('\n', fp);
    }
    return exp_close(fp);
}

int basin_write_script(const char *dir, const struct scenario *sc, const struct basin_opts *o,
                       const struct basin_result *r)
{
    FILE *fp = chaos_gp_begin(dir, "basin", "paper Fig. 8: the attractive cell of the base point");
    if (!fp) return -1;
    int n = sc->nflows;
    const double *w0 = r->w0;
    double rr = o->radius * 1.1;
    fprintf(fp, "set title \"perturbations that follow the reference after all windows halved\"\n");
    /* perturbed point = w0 + dw; columns of basin.csv: 1 task, 2.. dw, then norm, linf, conv */
    int cc = 2 + n + 2;
    if (n >= 3) {
        fprintf(fp,
                "set xlabel \"w1\"\nset ylabel \"w2\"\nset zlabel \"w3\"\nset view 60,30\n"
                "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\nset zrange [%.17g:%.17g]\n"
                "set key top left\n",
                w0[0] - rr, w0[0] + rr, w0[1] - rr, w0[1] + rr, w0[2] - rr, w0[2] + rr);
        fprintf(fp,
                "splot \"basin.csv\" skip 1 using (column(%d)==0 ? %.17g+$2 : 1/0):(%.17g+$3):"
                "(%.17g+$4) with points pt 6 ps 0.4 lc rgb \"#bbbbbb\" title \"diverges\", "
                "\"basin.csv\" skip 1 using (column(%d)==1 ? %.17g+$2 : 1/0):(%.17g+$3):"
                "(%.17g+$4) with points pt 7 ps 0.7 lc rgb \"#cc0000\" title \"basin of "
                "attraction\", \"trajectory.csv\" skip 1 using 2:3:4 with linespoints pt 7 "
                "ps 0.3 lw 2 lc rgb \"#00aa00\" title \"trajectory\"\n",
                cc, w0[0], w0[1], w0[2], cc, w0[0], w0[1], w0[2]);
    } else {
        int y = n >= 2 ? 3 : 2;
        double w1 = n >= 2 ? w0[1] : 0;
        fprintf(fp,
                "set xlabel \"w1\"\nset ylabel \"%s\"\nset xrange [%.17g:%.17g]\n"
                "set yrange [%.17g:%.17g]\nset key top left\n",
                n >= 2 ? "w2" : "w1", w0[0] - rr, w0[0] + rr, (n >= 2 ? w1 : w0[0]) - rr,
                (n >= 2 ? w1 : w0[0]) + rr);
        fprintf(fp,
                "plot \"basin.csv\" skip 1 using (column(%d)==0 ? %.17g+$2 : 1/0):(%.17g+$%d) "
                "with points pt 6 ps 0.4 lc rgb \"#bbbbbb\" title \"diverges\", \"basin.csv\" "
                "skip 1 using (column(%d)==1 ? %.17g+$2 : 1/0):(%.17g+$%d) with points pt 7 "
                "ps 0.7 lc rgb \"#cc0000\" title \"basin of attraction\", \"trajectory.csv\" "
                "skip 1 using 2:%d with linespoints pt 7 ps 0.3 lw 2 lc rgb \"#00aa00\" "
                "title \"trajectory\"\n",
                cc, w0[0], n >= 2 ? w1 : w0[0], y, cc, w0[0], n >= 2 ? w1 : w0[0], y, y);
    }
    return chaos_gp_end(fp);
}

int basin_write_json(const char *path, const struct scenario *sc, const struct basin_opts *o,
                     const struct basin_result *r, int rendered, const char *notice)
{
    json_t *j = exp_json_head("basin", r->engine, sc);
    json_object_set_new(j, "at_s", json_real(tc_to_s(o->at)));
    json_t *w = json_array();
    for (int f = 0; f < r->nflows; f++)
        json_array_append_new(w, json_real(r->w0[f]));
    json_object_set_new(j, "w_at", w);
    json_object_set_new(j, "radius", json_real(o->radius));
    if (o->samples) {
        json_object_set_new(j, "samples", json_integer(o->samples));
        json_object_set_new(j, "seed", json_integer((json_int_t)o->seed));
    } else {
        json_object_set_new(j, "grid", json_integer(o->grid));
    }
    json_object_set_new(j, "halvings", json_integer(o->halvings));
    json_object_set_new(j, "perturbations", json_integer((json_int_t)r->ntasks));
    json_object_set_new(j, "done", json_integer(r->ndone));
    json_object_set_new(j, "converged", json_integer(r->nconv));
    json_object_set_new(j, "run_ended", json_integer(r->nended));
    json_object_set_new(j, "fraction", exp_jreal(r->fraction));
    json_object_set_new(j, "largest_converging",
                        json_pack("{s:o, s:o}", "norm", exp_jreal(r->max_conv), "linf",
                                  exp_jreal(r->max_conv_inf)));
    json_object_set_new(
        j, "smallest_diverging",
        json_pack("{s:o, s:o}", "norm", exp_jreal(r->min_div), "linf", exp_jreal(r->min_div_inf)));
    json_object_set_new(j, "fraction_vs_norm", json_string("fraction.csv"));
    json_object_set_new(j, "figures", exp_jfigures(rendered, notice));
    json_object_set_new(j, "complete", json_boolean(r->complete));
    return exp_json_write(path, j);
}

int basin_write(const char *dir, const struct scenario *sc, const struct basin_opts *o,
                const struct basin_result *r, int render, char *notice, size_t len)
{
    char path[4200];
#define P(name) (snprintf(path, sizeof path, "%s/%s", dir, name), path)
    int bad = basin_write_cells(P("basin.csv"), o, r) != 0;
    bad |= basin_write_fraction(P("fraction.csv"), r) != 0;
    bad |= basin_write_trajectory(P("trajectory.csv"), r) != 0;
    bad |= basin_write_script(dir, sc, o, r) != 0;
    static const char *const figs[] = {"basin", NULL};
    int rendered = !bad && exp_render(dir, figs, render, notice, len);
    bad |= basin_write_json(P("basin.json"), sc, o, r, rendered, notice) != 0;
#undef P
    return bad ? -1 : 0;
}

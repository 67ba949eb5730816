/* exp_fsle.c: the finite-size Lyapunov experiment (exp_fsle.h). */
#include "chaos/exp_fsle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sym_boot.h"
#include "chaos/workers.h"

void fsle_defaults(struct fsle_opts *o)
{
    memset(o, 0, sizeof *o);
    o->bases = 40;
    o->skip = 500 * TC_S;
    o->spacing = 0;
    o->grid = (struct fsle_grid){1e-4, 2, 18};
    o->horizon = 1000;
    o->max_events = 1000000;
    o->probes = 2;
    o->probe_max = 200;
    o->seed = 1;
    o->anarender = 1;
}

struct payload { /* what a base point's task returns */
    struct fsle_acc acc;
    struct fsle_probe probe;
};

struct job {
    const struct fsle_opts *o;
    const struct chaos_engine *base; /* clones of the reference at each base point */
    tc_time spacing, duration;
    int chain; /* 0: the cell probe; 1: the FSLE chain, renormalised at delta_kR */
    int kR;
};

/* A unit vector with independent normal components (Box-Muller on splitmix64): the direction
 * of a fresh perturbation, a function of (seed, base point, restart) only. */
static void random_direction(const struct fsle_opts *o, size_t base, long restart, int n, double *u)
{
    uint64_t st = o->seed * 0x9e3779b97f4a7c15ULL ^ ((uint64_t)base << 32) ^ (uint64_t)restart;
    double s2 = 0;
    for (int f = 0; f < n; f += 2) {
        double a = ((double)(sym_boot_rand(&st) >> 11) + 0.5) * 0x1.0p-53;
        double b = ((double)(sym_boot_rand(&st) >> 11) + 0.5) * 0x1.0p-53;
        double r = sqrt(-2 * log(a));
        u[f] = r * cos(2 * M_PI * b);
        if (f + 1 < n) u[f + 1] = r * sin(2 * M_PI * b);
    }
    for (int f = 0; f < n; f++)
        s2 += u[f] * u[f];
    for (int f = 0; f < n; f++)
        u[f] /= sqrt(s2);
}

/* twin := a fresh clone of ref displaced by delta0 u; the measured |dw| into *d. dw: room for
 * nflows. */
static int restart_twin(struct chaos_engine *twin, const struct chaos_engine *ref, double delta0,
                        const double *u, double *d, double *dw)
{
    twin->ops->free(twin);
    if (ref->ops->clone(twin, ref) != 0) return -1;
    for (int f = 0; f < ref->nflows; f++)
        dw[f] = delta0 * u[f];
    twin->ops->perturb(twin, dw);
    *d = chaos_eng_distance(ref, twin, NULL);
    return 0;
}

/* The cell probe at ref's present state (fsle_probe); u: room for 2 nflows. */
static int probe(const struct fsle_opts *o, size_t base, const struct chaos_engine *ref,
                 struct fsle_probe *p, double *u)
{
    const struct fsle_grid *g = &o->grid;
    double d;
    for (long j = 0; j < o->probes; j++)
        for (int k = 0; k < g->n; k++) {
            struct chaos_engine pr, tw = {0};
            struct chaos_rec rr;
            if (ref->ops->clone(&pr, ref) != 0) return -1;
            tw.ops = ref->ops;
            random_direction(o, base, 1000000000L + j * FSLE_MAX + k, ref->nflows, u);
            if (restart_twin(&tw, &pr, fsle_delta(g, k), u, &d, u + ref->nflows) != 0) {
                pr.ops->free(&pr);
                return -1;
            }
            chaos_rec_init(&rr, ref->nflows);
            pr.ops->attach(&pr, &rr);
            tc_time t0 = pr.ops->now(&pr);
            double target = fsle_delta(g, k + 1), d0 = d;
            p->n[k]++;
            while (rr.n < (size_t)o->probe_max && !pr.ops->next_loss(&pr, &rr, TC_NEVER)) {
                tc_time now = pr.ops->now(&pr);
                tw.ops->run(&tw, now);
                d = chaos_eng_distance(&pr, &tw, NULL);
                if (d == 0 && pr.ops->same(&pr, &tw)) {
                    p->collapsed[k]++;
                    break;
                }
                if (d >= target) {
                    p->escaped[k]++;
                    p->tau[k] += (double)rr.n;
                    p->tau_s[k] += tc_to_s(now - t0);
                    p->growth[k] += log(d / d0);
                    break;
                }
            }
            int oom = rr.oom;
            pr.ops->free(&pr);
            tw.ops->free(&tw);
            chaos_rec_free(&rr);
            if (oom) return -1;
        }
    return 0;
}

/* One base point over its stretch of the reference (the chain), into acc; u: room for 3
 * nflows. */
static int chain(const struct job *j, size_t i, struct fsle_acc *acc, double *u)
{
    const struct fsle_opts *o = j->o;
    const struct fsle_grid *g = &o->grid;
    const struct chaos_engine *b = &j->base[i];
    const double dR = fsle_delta(g, j->kR);
    struct chaos_engine ref, twin;
    struct chaos_rec rr;
    struct fsle_cycle c;
    double *dv = u + b->nflows, *dw = dv + b->nflows, d;
    if (b->ops->clone(&ref, b) != 0) return -1;
    if (b->ops->clone(&twin, b) != 0) {
        ref.ops->free(&ref);
        return -1;
    }
    chaos_rec_init(&rr, ref.nflows);
    ref.ops->attach(&ref, &rr);
    tc_time t0 = ref.ops->now(&ref), end = t0 + j->spacing;
    if (end > j->duration) end = j->duration;
    long restarts = 0;
    random_direction(o, i, restarts++, ref.nflows, u);
    int bad = restart_twin(&twin, &ref, dR, u, &d, dw);
    fsle_begin(&c, acc, j->kR, 0, 0, d);
    while (!bad && rr.n < (size_t)o->max_events) {
        if (ref.ops->next_loss(&ref, &rr, end)) break;
        tc_time now = ref.ops->now(&ref);
        twin.ops->run(&twin, now);
        d = chaos_eng_distance(&ref, &twin, dv);
        double t = (double)rr.n, s = tc_to_s(now - t0);
        int again = 0;
        if (d == 0 && ref.ops->same(&ref, &twin)) {
            fsle_end(&c, acc, FSLE_COLLAPSED); /* fell into the reference's cell */
            random_direction(o, i, restarts++, ref.nflows, u);
            again = 1;
        } else if (fsle_observe(&c, acc, g, t, s, d)) {
            for (int f = 0; f < ref.nflows; f++) /* Benettin: along the separation */
                u[f] = dv[f] / d;
            again = 1;
        } else if (t - c.t0 >= (double)o->horizon) {
            fsle_end(&c, acc, FSLE_TRUNCATED);
            if (d > 0)
                for (int f = 0; f < ref.nflows; f++)
                    u[f] = dv[f] / d;
            else
                random_direction(o, i, restarts++, ref.nflows, u);
            again = 1;
        }
        if (again) {
            bad = restart_twin(&twin, &ref, dR, u, &d, dw);
            fsle_begin(&c, acc, j->kR, t, s, d);
        }
    }
    fsle_end(&c, acc, FSLE_TRUNCATED);
    bad = bad || rr.oom;
    ref.ops->free(&ref);
    twin.ops->free(&twin);
    chaos_rec_free(&rr);
    return bad ? -1 : 0;
}

static int task(void *ctx, size_t i, struct wp_out *out)
{
    const struct job *j = ctx;
    struct payload res;
    memset(&res, 0, sizeof res);
    double *u = malloc((3 * (size_t)j->base[i].nflows + 1) * sizeof *u); /* their windows */
    int bad =
        !u || (j->chain ? chain(j, i, &res.acc, u) : probe(j->o, i, &j->base[i], &res.probe, u));
    free(u);
    return bad || wp_out_put(out, &res, sizeof res) ? -1 : 0;
}

static int check(const struct scenario *sc, const struct fsle_opts *o, tc_time spacing, char *err,
                 size_t len)
{
    const struct fsle_grid *g = &o->grid;
    if (o->bases < 1 || o->skip < 0 || spacing <= 0 || o->horizon < 1 || o->max_events < 1) {
        snprintf(err, len, "bases, spacing, horizon and max-events must be positive");
        return EXP_BADINPUT;
    }
    if (!(g->delta0 > 0) || !(g->ratio > 1)) {
        snprintf(err, len, "--delta0 must be positive and --ratio above 1");
        return EXP_BADINPUT;
    }
    if (g->n < 1 || g->n >= FSLE_MAX || !isfinite(fsle_delta(g, g->n))) {
        snprintf(err, len, "--thresholds: N in 1..%d with delta0 ratio^N finite", FSLE_MAX - 1);
        return EXP_BADINPUT;
    }
    if (o->plateau_lo < 0 || o->plateau_hi < 0 ||
        (o->plateau_hi > 0 && !(o->plateau_hi > o->plateau_lo))) {
        snprintf(err, len, "--plateau LO:HI needs 0 <= LO < HI");
        return EXP_BADINPUT;
    }
    return exp_check_bases(sc, o->bases, o->skip, spacing, err, len);
}

/* The typical distance between two states of the attractor: RMS of |w_i - w_(i+h)| over the
 * reference's loss events after skip, h half of them. */
static double attractor_size(const struct chaos_rec *r, tc_time skip)
{
    size_t first = 0;
    while (first < r->n && r->t[first] < skip)
        first++;
    size_t h = (r->n - first) / 2;
    double s = 0;
    for (size_t i = first; i + h < r->n && h > 0; i++)
        for (int f = 0; f < r->nflows; f++) {
            double x = r->w[i * (size_t)r->nflows + f] - r->w[(i + h) * (size_t)r->nflows + f];
            s += x * x;
        }
    return h > 0 ? sqrt(s / (double)h) : NAN;
}

/* The probe's collapsing fractions, fresh exponents and the cell. */
static void probe_statistics(const struct fsle_opts *o, struct fsle_result *r)
{
    const struct fsle_grid *g = &o->grid;
    const struct fsle_probe *p = &r->probe;
    for (int k = 0; k < g->n; k++) {
        r->pcollapse[k] = p->n[k] > 0 ? p->collapsed[k] / p->n[k] : NAN;
        r->fresh[k] = p->escaped[k] <= 0 ? NAN
                      : p->tau[k] > 0    ? log(g->ratio) * p->escaped[k] / p->tau[k]
                                         : INFINITY;
    }
    /* the cell: the scale at which a fresh perturbation stops collapsing more often than not */
    r->cell = NAN;
    for (int k = 1; k < g->n && isfinite(r->pcollapse[0]) && r->pcollapse[0] >= 0.5; k++) {
        if (!isfinite(r->pcollapse[k]) || r->pcollapse[k] >= 0.5) continue;
        double p0 = r->pcollapse[k - 1], p1 = r->pcollapse[k];
        r->cell = fsle_delta(g, k - 1) * pow(g->ratio, (p0 - 0.5) / (p0 - p1));
        break;
    }
}

/* Where the chain restarts: --renorm, or the smallest threshold from which at most 10 % of the
 * fresh perturbations collapse (a chain renormalised inside the cell would mostly collapse and
 * measure little); at most delta_n-1. */
static int renorm_level(const struct fsle_opts *o, const struct fsle_result *r)
{
    const struct fsle_grid *g = &o->grid;
    for (int k = 0; k < g->n - 1; k++)
        if (o->renorm > 0 ? fsle_delta(g, k) >= o->renorm * (1 - 1e-12)
                          : r->probe.n[k] > 0 && r->pcollapse[k] <= 0.1)
            return k;
    return g->n - 1;
}

static void statistics(const struct fsle_opts *o, struct fsle_result *r, struct fsle_acc *acc,
                       int m)
{
    const struct fsle_grid *g = &o->grid;
    for (int k = 0; k < g->n; k++) {
        fsle_estimate(g, acc, m, k, k, 0, &r->est[k]);
        fsle_estimate(g, acc, m, k, k, 1, &r->est_s[k]);
    }
    /* the whole cycle from delta_kR, its restart included */
    fsle_estimate(g, acc, m, r->kR, g->n - 1, 0, &r->cycle);
    /* the plateau: from one ratio above the cell, and never the interval right after a
     * renormalisation (where the twin starts as a fresh perturbation and waits), to a tenth of
     * the attractor's size (growth saturates above); or the user's scales */
    int user = o->plateau_hi > 0;
    double lo = user ? o->plateau_lo
                     : fmax(isfinite(r->cell) ? r->cell * g->ratio : 0, fsle_delta(g, r->kR + 1));
    double hi = user ? o->plateau_hi : r->attractor / 10;
    r->plo = r->phi = -1;
    for (int k = r->kR; k < g->n; k++)
        if (fsle_delta(g, k) >= lo * (1 - 1e-12) && fsle_delta(g, k + 1) <= hi * (1 + 1e-12)) {
            if (r->plo < 0) r->plo = k;
            r->phi = k;
        }
    fsle_estimate(g, acc, m, r->plo, r->plo < 0 ? -1 : r->phi, 0, &r->plateau);
    fsle_estimate(g, acc, m, r->plo, r->plo < 0 ? -1 : r->phi, 1, &r->plateau_s);
}

int fsle_run(const struct scenario *sc, const struct fsle_opts *o, const struct exp_ctl *ctl,
             struct fsle_result *r, char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    chaos_rec_init(&r->rec, sc->nflows);
    r->duration = sc->duration;
    tc_time spacing = o->spacing;
    if (spacing == 0 && o->bases > 0 && sc->duration > o->skip)
        spacing = (sc->duration - o->skip) / o->bases;
    r->spacing = spacing;
    int rc = check(sc, o, spacing, err, len);
    if (rc) return rc;
    r->nbases = o->bases;
    r->base = calloc((size_t)o->bases, sizeof *r->base);
    struct chaos_engine *bases = calloc((size_t)o->bases, sizeof *bases);
    struct fsle_acc *acc = calloc((size_t)o->bases, sizeof *acc);
    if (!bases || !r->base || !acc) {
        free(bases), free(acc);
        snprintf(err, len, "out of memory");
        return EXP_FAIL;
    }
    rc = exp_reference(ctl, sc, o->skip, spacing, o->bases, &r->rec, bases, &r->engine, err, len);
    if (rc) {
        free(bases), free(acc);
        return rc;
    }
    /* pass 1: the cell probe; pass 2: the chain, renormalised where the probe says fresh
     * perturbations no longer collapse */
    struct job job = {o, bases, spacing, sc->duration, 0, 0};
    struct wp pool = {0};
    struct wp_opts wo;
    int m = 0, prc = WP_DONE;
    for (int pass = 0; pass < 2 && prc == WP_DONE; pass++) {
        job.chain = pass;
        if (pass) job.kR = r->kR = renorm_level(o, r);
        exp_pool_opts(ctl, pass ? "fsle" : "fsle cells", &wo);
        prc = wp_run(&pool, (size_t)o->bases, task, &job, &wo);
        if (prc == WP_FAILED) break;
        for (long i = 0; i < o->bases; i++) {
            const struct wp_result *res = &pool.res[i];
            struct fsle_base *b = &r->base[i];
            b->t0 = tc_to_s(o->skip + (tc_time)i * spacing);
            if (!res->done || res->status != 0 || res->n != sizeof(struct payload)) continue;
            const struct payload *pl = (const struct payload *)(const void *)res->data;
            if (pass) {
                b->done = 1;
                b->acc = pl->acc;
                acc[m++] = b->acc;
                fsle_add(&r->all, &b->acc, o->grid.n);
                r->done++;
                continue;
            }
            b->probe = pl->probe;
            for (int k = 0; k < o->grid.n; k++) {
                r->probe.n[k] += b->probe.n[k];
                r->probe.collapsed[k] += b->probe.collapsed[k];
                r->probe.escaped[k] += b->probe.escaped[k];
                r->probe.tau[k] += b->probe.tau[k];
                r->probe.tau_s[k] += b->probe.tau_s[k];
                r->probe.growth[k] += b->probe.growth[k];
            }
        }
        if (!pass) probe_statistics(o, r);
        wp_free(&pool);
    }
    for (long i = 0; i < o->bases; i++)
        bases[i].ops->free(&bases[i]);
    free(bases);
    if (prc == WP_FAILED) {
        snprintf(err, len, "%s", pool.err);
        wp_free(&pool), free(acc);
        return EXP_FAIL;
    }
    r->complete = prc == WP_DONE;
    r->attractor = attractor_size(&r->rec, o->skip);
    statistics(o, r, acc, m);
    free(acc);
    rc = exp_entropies(sc, &r->rec, o->skip, o->anadir, o->anarender, &r->ent, err, len);
    if (rc) return rc;
    r->K1 = r->ent.ok[1] ? r->ent.K[1] : NAN;
    r->K1_se = r->ent.ok[1] ? r->ent.se[1] : NAN;
    return EXP_OK;
}

void fsle_free(struct fsle_result *r)
{
    chaos_rec_free(&r->rec);
    free(r->base);
    memset(r, 0, sizeof *r);
}

static int write_curve(const char *path, const struct fsle_opts *o, const struct fsle_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "k,delta,delta_next,entered,grown,collapsed,truncated,tau_events,tau_events_se,"
                "lambda,lambda_se,lambda_growth,lambda_growth_se,tau_s,lambda_per_s,"
                "lambda_per_s_se,probes,probe_collapse_fraction,probe_escaped,probe_lambda\n");
    for (int k = 0; k < o->grid.n; k++) {
        const struct fsle_est *e = &r->est[k], *es = &r->est_s[k];
        const struct fsle_acc *a = &r->all;
        fprintf(fp,
                "%d,%.10g,%.10g,%.0f,%.0f,%.0f,%.0f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                "%.10g,%.10g,%.0f,%.10g,%.0f,%.10g\n",
                k, fsle_delta(&o->grid, k), fsle_delta(&o->grid, k + 1), a->entered[k], a->grown[k],
                a->collapsed[k], a->truncated[k], e->tau, e->tau_se, e->lambda, e->se, e->lambda_g,
                e->se_g, es->tau, es->lambda, es->se, r->probe.n[k], r->pcollapse[k],
                r->probe.escaped[k], r->fresh[k]);
    }
    return exp_close(fp);
}

static int write_bases(const char *path, const struct fsle_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "base,time_s,done,loss_events,cycles,complete,collapsed,truncated\n");
    for (long i = 0; i < r->nbases; i++) {
        const struct fsle_base *b = &r->base[i];
        double col = 0, tr = 0;
        for (int k = 0; k < FSLE_MAX; k++)
            col += b->acc.collapsed[k], tr += b->acc.truncated[k];
        fprintf(fp, "%ld,%.9f,%d,%.0f,%.0f,%.0f,%.0f,%.0f\n", i, b->t0, b->done, b->acc.steps,
                b->acc.cycles, b->acc.complete, col, tr);
    }
    return exp_close(fp);
}

static int write_script(const char *dir, const struct fsle_opts *o, const struct fsle_result *r)
{
    FILE *fp = chaos_gp_begin(dir, "fsle", "finite-size Lyapunov exponent lambda(delta), and K1");
    if (!fp) return -1;
    double top = 0;
    for (int k = 0; k < o->grid.n; k++)
        if (isfinite(r->est[k].lambda_g) && r->est[k].lambda_g > top) top = r->est[k].lambda_g;
    if (isfinite(r->K1) && r->K1 > top) top = r->K1;
    fprintf(fp,
            "set title \"finite-size Lyapunov exponent of the loss map\"\n"
            "set xlabel \"separation delta (packets)\"\nset ylabel \"lambda(delta) per loss "
            "event\"\nset logscale x\nset key top right\nset xrange [%.10g:%.10g]\n"
            "set yrange [0:%.10g]\nset y2label \"fraction collapsing into the cell\"\n"
            "set y2range [0:1]\nset y2tics\nset ytics nomirror\n",
            o->grid.delta0 / o->grid.ratio, fsle_delta(&o->grid, o->grid.n) * o->grid.ratio,
            top > 0 ? 1.3 * top : 1);
    if (isfinite(r->cell))
        fprintf(fp,
                "set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead lc rgb \"#cc0000\" dt 2\n"
                "set label 1 \"cell %.2g\" at %.10g, graph 0.95 left offset 0.5,0\n",
                r->cell, r->cell, r->cell, r->cell);
    if (isfinite(r->attractor))
        fprintf(fp,
                "set arrow 2 from %.10g, graph 0 to %.10g, graph 1 nohead lc rgb \"#0000cc\" dt 2\n"
                "set label 2 \"attractor %.3g\" at %.10g, graph 0.05 right offset -0.5,0\n",
                r->attractor, r->attractor, r->attractor, r->attractor);
    /* each interval drawn at the geometric middle of its two thresholds */
    double mid = sqrt(o->grid.ratio);
    fprintf(fp,
            "plot \"fsle.csv\" skip 1 using ($2*%.10g):12:13 with yerrorbars pt 7 ps 0.7 title "
            "\"lambda(delta) = <ln(d'/d)> / <tau>\", \"fsle.csv\" skip 1 using ($2*%.10g):10:11 "
            "with yerrorbars pt 6 ps 0.7 title \"ln r / <tau> (clipped)\", \"fsle.csv\" skip 1 "
            "using ($2*%.10g):20 with "
            "points pt 4 ps 0.7 title \"fresh perturbations: ln r / <tau>\", \"fsle.csv\" skip 1 "
            "using 2:18 axes x1y2 with linespoints lc rgb \"#888888\" dt 3 title \"fresh "
            "perturbations collapsing (right axis)\"",
            mid, mid, mid);
    if (isfinite(r->K1))
        fprintf(fp, ", %.10g with lines lw 1.5 dt 2 lc rgb \"#000000\" title \"K1 = %.3f\"", r->K1,
                r->K1);
    if (isfinite(r->plateau.lambda_g))
        fprintf(fp,
                ", (x >= %.10g && x <= %.10g ? %.10g : 1/0) with lines lw 2 title "
                "\"plateau %.3f\"",
                fsle_delta(&o->grid, r->plo), fsle_delta(&o->grid, r->phi + 1), r->plateau.lambda_g,
                r->plateau.lambda_g);
    fputc('\n', fp);
    return chaos_gp_end(fp);
}

static json_t *jest(const struct fsle_est *e)
{
    return json_pack("{s:o, s:o, s:o, s:o, s:o, s:o}", "lambda", exp_jreal(e->lambda), "se",
                     exp_jreal(e->se), "lambda_growth", exp_jreal(e->lambda_g), "growth_se",
                     exp_jreal(e->se_g), "tau", exp_jreal(e->tau), "tau_se", exp_jreal(e->tau_se));
}

static int write_json(const char *path, const struct scenario *sc, const struct fsle_opts *o,
                      const struct fsle_result *r, int rendered, const char *notice)
{
    const struct fsle_grid *g = &o->grid;
    json_t *j = exp_json_head("lyapunov --fsle", r->engine, sc);
    json_object_set_new(j, "duration_s", json_real(tc_to_s(r->duration)));
    json_object_set_new(j, "loss_events", json_integer((json_int_t)r->rec.n));
    json_object_set_new(j, "bases",
                        json_pack("{s:I, s:I, s:f, s:f, s:I, s:I}", "requested",
                                  (json_int_t)o->bases, "done", (json_int_t)r->done, "first_s",
                                  tc_to_s(o->skip), "stretch_s", tc_to_s(r->spacing), "max_events",
                                  (json_int_t)o->max_events, "horizon", (json_int_t)o->horizon));
    json_object_set_new(j, "thresholds",
                        json_pack("{s:f, s:f, s:i, s:f}", "delta0", g->delta0, "ratio", g->ratio,
                                  "intervals", g->n, "delta_max", fsle_delta(g, g->n)));
    json_object_set_new(j, "cycles",
                        json_pack("{s:f, s:f, s:f}", "begun", r->all.cycles, "complete",
                                  r->all.complete, "loss_events", r->all.steps));
    json_t *per = json_array();
    for (int k = 0; k < g->n; k++) {
        json_t *e = jest(&r->est[k]);
        json_object_set_new(e, "delta", json_real(fsle_delta(g, k)));
        json_object_set_new(e, "entered", json_real(r->all.entered[k]));
        json_object_set_new(e, "grown", json_real(r->all.grown[k]));
        json_object_set_new(e, "collapsed", json_real(r->all.collapsed[k]));
        json_object_set_new(e, "truncated", json_real(r->all.truncated[k]));
        json_object_set_new(e, "crossed_in_one_step", json_boolean(isinf(r->est[k].lambda)));
        json_object_set_new(e, "per_s", jest(&r->est_s[k]));
        json_object_set_new(e, "probe",
                            json_pack("{s:f, s:f, s:f, s:o, s:o}", "n", r->probe.n[k], "collapsed",
                                      r->probe.collapsed[k], "escaped", r->probe.escaped[k],
                                      "collapse_fraction", exp_jreal(r->pcollapse[k]), "lambda",
                                      exp_jreal(r->fresh[k])));
        json_array_append_new(per, e);
    }
    json_object_set_new(j, "intervals", per);
    json_object_set_new(j, "cell", exp_jreal(r->cell));
    json_object_set_new(j, "cell_definition",
                        json_string("the scale where the fraction of fresh perturbations (the "
                                    "probes) collapsing into the reference's cell before growing "
                                    "by the ratio falls below 1/2 (log-interpolated); null: not "
                                    "within the thresholds"));
    json_object_set_new(j, "attractor_size", exp_jreal(r->attractor));
    json_object_set_new(j, "renormalised_to",
                        json_pack("{s:f, s:i, s:b}", "delta", fsle_delta(g, r->kR), "k", r->kR,
                                  "automatic", !(o->renorm > 0)));
    json_t *cy = jest(&r->cycle);
    json_object_set_new(cy, "definition",
                        json_string("ln(delta_n/delta_kR) / <loss events from delta_kR to "
                                    "delta_n>: a whole cycle, the wait after the restart "
                                    "included"));
    json_object_set_new(j, "cycle", cy);
    json_t *pl = jest(&r->plateau);
    json_object_set_new(pl, "from_delta",
                        r->plo >= 0 ? json_real(fsle_delta(g, r->plo)) : json_null());
    json_object_set_new(pl, "to_delta",
                        r->plo >= 0 ? json_real(fsle_delta(g, r->phi + 1)) : json_null());
    json_object_set_new(pl, "automatic", json_boolean(!(o->plateau_hi > 0)));
    json_object_set_new(pl, "per_s", jest(&r->plateau_s));
    json_object_set_new(j, "plateau", pl);
    json_object_set_new(j, "K1", exp_jK1(&r->ent));
    json_object_set_new(j, "plateau_minus_K1", exp_jreal(r->plateau.lambda_g - r->K1));
    json_object_set_new(j, "figures", exp_jfigures(rendered, notice));
    json_object_set_new(j, "complete", json_boolean(r->complete));
    return exp_json_write(path, j);
}

int fsle_write(const char *dir, const struct scenario *sc, const struct fsle_opts *o,
               const struct fsle_result *r, int render, char *notice, size_t len)
{
    char path[4200];
#define P(name) (snprintf(path, sizeof path, "%s/%s", dir, name), path)
    int bad = write_curve(P("fsle.csv"), o, r) != 0;
    bad |= write_bases(P("fsle_bases.csv"), r) != 0;
    bad |= exp_write_losses(P("losses.csv"), sc, &r->rec, 0, r->rec.n) != 0;
    bad |= write_script(dir, o, r) != 0;
    static const char *const figs[] = {"fsle", NULL};
    int rendered = !bad && exp_render(dir, figs, render, notice, len);
    bad |= write_json(P("fsle.json"), sc, o, r, rendered, notice) != 0;
#undef P
    return bad ? -1 : 0;
}

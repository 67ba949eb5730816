/* exp_butterfly.c: the butterfly experiment (exp_butterfly.h). */
#include "chaos/exp_butterfly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/ana.h"
#include "core/jstr.h"

void butterfly_defaults(struct butterfly_opts *o)
{
    memset(o, 0, sizeof *o);
    o->at = 120 * TC_S;
    o->until = 400 * TC_S;
    o->dt = TC_S / 10;
    o->delta = 0.01;
    o->depart = 1.0;
}

static void effective_dw(const struct butterfly_opts *o, int n, double *dw)
{
    for (int f = 0; f < n; f++)
        dw[f] = o->nflows_set ? o->dw[f] : o->delta;
}

/* First index where the loss streams differ (time, flow or seqno), or -1. */
static long first_difference(const struct chaos_rec *a, const struct chaos_rec *b)
{
    size_t n = a->n < b->n ? a->n : b->n;
    for (size_t i = 0; i < n; i++)
        if (a->t[i] != b->t[i] || a->flow[i] != b->flow[i] || a->seqno[i] != b->seqno[i])
            return (long)i;
    return a->n == b->n ? -1 : (long)n;
}

static int check(const struct scenario *sc, const struct butterfly_opts *o, tc_time until,
                 char *err, size_t len)
{
    if (o->dt <= 0) {
        snprintf(err, len, "--dt: must be positive");
        return EXP_BADINPUT;
    }
    if (o->at < 0 || o->at >= until) {
        snprintf(err, len, "--at %g s must be before --until/the end, %g s", tc_to_s(o->at),
                 tc_to_s(until));
        return EXP_BADINPUT;
    }
    if ((until - o->at) / o->dt > 100000000) {
        snprintf(err, len, "--dt: too many samples");
        return EXP_BADINPUT;
    }
    (void)sc;
    return EXP_OK;
}

/* sample_all with its per-flow scratch: dw the perturbation, mean the reference's sums. */
static int scan(const struct butterfly_opts *o, const struct exp_ctl *ctl, struct chaos_engine *ref,
                struct butterfly_result *r, const double *dw, double *mean)
{
    struct chaos_engine twin;
    int n = r->nflows, have_twin = 0;
    size_t cap = (size_t)(r->until / o->dt) + 2, N = (size_t)n;
    r->t = malloc(cap * sizeof *r->t);
    r->w_ref = malloc(cap * N * sizeof *r->w_ref);
    r->w_twin = malloc(cap * N * sizeof *r->w_twin);
    r->dist = malloc(cap * sizeof *r->dist);
    r->dw = malloc(cap * N * sizeof *r->dw);
    if (!r->t || !r->w_ref || !r->w_twin || !r->dist || !r->dw) return EXP_FAIL;
    r->complete = 1;
    r->first_div = cap;
    long nmean = 0;
    for (tc_time t = 0;; t += o->dt) {
        if (t > r->until) t = r->until;
        if (exp_cancelled(ctl)) {
            r->complete = 0;
            break;
        }
        if (!have_twin && t >= o->at) {
            ref->ops->run(ref, o->at);
            if (ref->ops->clone(&twin, ref) != 0) return EXP_FAIL;
            if (chaos_rec_copy(&r->twin, &r->ref) != 0) { /* out of memory: the clone is ours */
                twin.ops->free(&twin);
                return EXP_FAIL;
            }
            have_twin = 1;
            r->losses_before = r->ref.n;
            twin.ops->attach(&twin, &r->twin);
            twin.ops->perturb(&twin, dw);
        }
        ref->ops->run(ref, t);
        if (have_twin) twin.ops->run(&twin, t);
        const struct chaos_engine *tw = have_twin ? &twin : ref;
        size_t k = r->ns++;
        double *wr = r->w_ref + k * N, *wt = r->w_twin + k * N;
        r->t[k] = t;
        ref->ops->windows(ref, wr);
        tw->ops->windows(tw, wt);
        if (t >= o->at) {
            if (r->first_div == cap) r->first_div = k;
            double d = chaos_eng_distance(ref, tw, r->dw + k * N);
            r->dist[k] = d;
            r->dmax = d > r->dmax ? d : r->dmax;
            for (int f = 0; f < n; f++)
                mean[f] += wr[f];
            nmean++;
        }
        exp_progress(ctl, r->ns, cap - 1);
        if (t >= r->until) break;
    }
    if (have_twin) twin.ops->free(&twin);
    if (r->first_div == cap) r->first_div = r->ns;
    int dom = 0;
    for (int f = 1; f < n; f++)
        if (mean[f] > mean[dom]) dom = f;
    r->dom = dom;
    r->mean_dom = nmean ? mean[dom] / (double)nmean : NAN;
    r->t_depart = NAN;
    for (size_t k = r->first_div; k < r->ns; k++)
        if (fabs(r->dw[k * N + (size_t)dom]) > o->depart) {
            r->t_depart = tc_to_s(r->t[k]);
            break;
        }
    r->first = first_difference(&r->ref, &r->twin);
    r->t_first = NAN;
    if (r->first >= 0) { /* the earlier of the two differing events */
        size_t i = (size_t)r->first;
        tc_time a = i < r->ref.n ? r->ref.t[i] : TC_NEVER;
        tc_time b = i < r->twin.n ? r->twin.t[i] : TC_NEVER;
        r->t_first = tc_to_s(a < b ? a : b);
    }
    return r->ref.oom || r->twin.oom ? EXP_FAIL : EXP_OK;
}

static int sample_all(const struct butterfly_opts *o, const struct exp_ctl *ctl,
                      struct chaos_engine *ref, struct butterfly_result *r)
{
    int n = r->nflows;
    double *dw = malloc(2 * (size_t)n * sizeof *dw + 1), *mean = dw + n;
    if (!dw) return EXP_FAIL;
    effective_dw(o, n, dw);
    for (int f = 0; f < n; f++)
        mean[f] = 0;
    int rc = scan(o, ctl, ref, r, dw, mean);
    free(dw);
    return rc;
}

int butterfly_run(const struct scenario *sc, const struct butterfly_opts *o,
                  const struct exp_ctl *ctl, struct butterfly_result *r, char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    r->nflows = sc->nflows;
    chaos_rec_init(&r->ref, sc->nflows);
    chaos_rec_init(&r->twin, sc->nflows);
    r->until = o->until > sc->duration ? sc->duration : o->until;
    int rc = check(sc, o, r->until, err, len);
    if (rc) return rc;
    struct chaos_engine ref;
    if ((rc = exp_engine(ctl, sc, &ref, err, len)) != 0) return rc;
    r->engine = ref.ops->name;
    ref.ops->attach(&ref, &r->ref);
    rc = sample_all(o, ctl, &ref, r);
    ref.ops->free(&ref);
    if (rc) snprintf(err, len, "out of memory");
    return rc;
}

void butterfly_free(struct butterfly_result *r)
{
    free(r->t);
    free(r->w_ref);
    free(r->w_twin);
    free(r->dist);
    free(r->dw);
    chaos_rec_free(&r->ref);
    chaos_rec_free(&r->twin);
    memset(r, 0, sizeof *r);
}

/* NAME SUFFIX as a gnuplot string (ana_gp_str), sized from the name: names have any length.
 * NULL out of memory; the caller frees. */
static char *gp_quote(const char *name, const char *suffix)
{
    size_t len = strlen(name) + strlen(suffix) + 1;
    char *text = malloc(len), *q = malloc(ANA_GP_STR_LEN(len));
    if (text && q) {
        snprintf(text, len, "%s%s", name, suffix);
        ana_gp_str(q, ANA_GP_STR_LEN(len), text);
    } else {
        free(q);
        q = NULL;
    }
    free(text);
    return q;
}

int butterfly_write_trajectories(const char *path, const struct butterfly_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    size_t N = (size_t)r->nflows;
    fprintf(fp, "time");
    for (size_t f = 0; f < N; f++)
        fprintf(fp, ",w%zu_ref", f + 1);
    for (size_t f = 0; f < N; f++)
        fprintf(fp, ",w%zu_twin", f + 1);
    fputc('\n', fp);
    for (size_t k = 0; k < r->ns; k++) {
        fprintf(fp, "%.9f", tc_to_s(r->t[k]));
        for (size_t f = 0; f < N; f++)
            fprintf(fp, ",%.17g", r->w_ref[k * N + f]);
        for (size_t f = 0; f < N; f++)
            fprintf(fp, ",%.17g", r->w_twin[k * N + f]);
        fputc('\n', fp);
    }
    return exp_close(fp);
}

int butterfly_write_divergence(const char *path, const struct butterfly_result *r)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    size_t N = (size_t)r->nflows;
    fprintf(fp, "time,dist");
    for (size_t f = 0; f < N; f++)
        fprintf(fp, ",dw%zu", f + 1);
    fputc('\n', fp);
    for (size_t k = r->first_div; k < r->ns; k++) {
        fprintf(fp, "%.9f,%.17g", tc_to_s(r->t[k]), r->dist[k]);
        for (size_t f = 0; f < N; f++)
            fprintf(fp, ",%.17g", r->dw[k * N + f]);
        fputc('\n', fp);
    }
    return exp_close(fp);
}

int butterfly_write_scripts(const char *dir, const struct scenario *sc,
                            const struct butterfly_opts *o, const struct butterfly_result *r)
{
    FILE *fp = chaos_gp_begin(dir, "butterfly", "paper Fig. 2b: reference and perturbed windows");
    if (!fp) return -1;
    int n = sc->nflows, dom = r->dom;
    double t_first = r->t_first, t_depart = r->t_depart;
    fprintf(fp,
            "set title \"butterfly effect: +%g packets at t = %g s\"\nset xlabel \"time (s)\"\n"
            "set ylabel \"cwnd (packets)\"\nset key top left\n"
            "set arrow 1 from %g, graph 0 to %g, graph 1 nohead lc rgb \"#000000\" dt 2\n"
            "set label 1 \"perturbation\" at %g, graph 0.97 left offset 0.5,0\n",
            o->delta, tc_to_s(o->at), tc_to_s(o->at), tc_to_s(o->at), tc_to_s(o->at));
    fprintf(fp, "plot ");
    for (int f = 0; f < n; f++) {
        char *q = gp_quote(sc->flows[f].name, ""),
             *qp = gp_quote(sc->flows[f].name, " (perturbed)");
        if (q && qp)
            fprintf(fp,
                    "%s\"trajectories.csv\" skip 1 using 1:%d with lines lw 1.5 lc %d title %s, "
                    "\"trajectories.csv\" skip 1 using 1:%d with lines lw 1 dt 2 lc %d title %s",
                    f ? ", " : "", 2 + f, f + 1, q, 2 + n + f, f + 1, qp);
        free(q);
        free(qp);
        if (!q || !qp) {
            fclose(fp);
            return -1;
        }
    }
    fputc('\n', fp);
    if (chaos_gp_end(fp) != 0) return -1;
    fp = chaos_gp_begin(dir, "divergence", "distance of the twins' windows, log scale");
    if (!fp) return -1;
    fprintf(fp, "set title \"|dw(t)| between the twins\"\nset xlabel \"time (s)\"\n"
                "set ylabel \"|dw| (packets)\"\nset logscale y\nset key bottom right\n");
    if (isfinite(t_first))
        fprintf(fp,
                "set arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead lc rgb \"#cc0000\" dt 2\n"
                "set label 1 \"first differing loss\" at %.9g, graph 0.05 left offset 0.5,0\n",
                t_first, t_first, t_first);
    if (isfinite(t_depart)) {
        char *q = gp_quote(sc->flows[dom].name, " departs");
        if (!q) {
            fclose(fp);
            return -1;
        }
        fprintf(fp,
                "set arrow 2 from %.9g, graph 0 to %.9g, graph 1 nohead lc rgb \"#0000cc\" dt 2\n"
                "set label 2 %s at %.9g, graph 0.12 left offset 0.5,0\n",
                t_depart, t_depart, q, t_depart);
        free(q);
    }
    fprintf(fp, "plot \"divergence.csv\" skip 1 using 1:($2 > 0 ? $2 : 1/0) with lines lw 1.5 "
                "title \"|dw|\"");
    fprintf(fp,
            ", \"divergence.csv\" skip 1 using 1:(abs(column(%d)) > 0 ? abs(column(%d)) : 1/0) "
            "with lines lw 1 title \"|dw_%d| (dominant)\"\n",
            3 + dom, 3 + dom, dom + 1);
    return chaos_gp_end(fp);
}

static json_t *loss_json(const struct chaos_rec *r, size_t i)
{
    if (i >= r->n) return json_null();
    return json_pack("{s:o, s:i, s:i}", "time_s", json_real(tc_to_s(r->t[i])), "flow",
                     r->flow[i] + 1, "seqno", (int)r->seqno[i]);
}

int butterfly_write_json(const char *path, const struct scenario *sc,
                         const struct butterfly_opts *o, const struct butterfly_result *r,
                         int rendered, const char *notice)
{
    json_t *j = exp_json_head("butterfly", r->engine, sc);
    json_object_set_new(j, "at_s", json_real(tc_to_s(o->at)));
    json_object_set_new(j, "until_s", json_real(tc_to_s(r->until)));
    json_object_set_new(j, "dt_s", json_real(tc_to_s(o->dt)));
    json_object_set_new(j, "delta", json_real(o->delta));
    json_t *pf = json_array();
    for (int f = 0; f < r->nflows; f++) {
        double dw = o->nflows_set ? o->dw[f] : o->delta; /* as effective_dw */
        if (dw != 0 || o->delta == 0) json_array_append_new(pf, json_integer(f + 1));
    }
    json_object_set_new(j, "perturbed_flows", pf);
    json_object_set_new(j, "losses_before_perturbation",
                        json_integer((json_int_t)r->losses_before));
    json_object_set_new(
        j, "losses",
        json_pack("{s:I, s:I}", "reference", (json_int_t)r->ref.n, "twin", (json_int_t)r->twin.n));
    if (r->first >= 0)
        json_object_set_new(j, "first_differing_loss",
                            json_pack("{s:I, s:I, s:o, s:o}", "index", (json_int_t)r->first,
                                      "event", (json_int_t)r->first + 1, "reference",
                                      loss_json(&r->ref, (size_t)r->first), "twin",
                                      loss_json(&r->twin, (size_t)r->first)));
    else
        json_object_set_new(j, "first_differing_loss", json_null());
    json_object_set_new(j, "dominant_flow",
                        json_pack("{s:i, s:o, s:o, s:o, s:o}", "flow", r->dom + 1, "name",
                                  tc_jstr(sc->flows[r->dom].name), "mean_cwnd",
                                  exp_jreal(r->mean_dom), "depart_threshold", json_real(o->depart),
                                  "departs_s", exp_jreal(r->t_depart)));
    json_object_set_new(j, "max_distance", json_real(r->dmax));
    json_object_set_new(j, "figures", exp_jfigures(rendered, notice));
    json_object_set_new(j, "complete", json_boolean(r->complete));
    return exp_json_write(path, j);
}

int butterfly_write(const char *dir, const struct scenario *sc, const struct butterfly_opts *o,
                    const struct butterfly_result *r, int render, char *notice, size_t len)
{
    char path[4200];
#define P(name) (snprintf(path, sizeof path, "%s/%s", dir, name), path)
    int bad = butterfly_write_trajectories(P("trajectories.csv"), r) != 0;
    bad |= butterfly_write_divergence(P("divergence.csv"), r) != 0;
    bad |= exp_write_losses(P("losses_ref.csv"), sc, &r->ref, 0, r->ref.n) != 0;
    bad |= exp_write_losses(P("losses_twin.csv"), sc, &r->twin, 0, r->twin.n) != 0;
    bad |= butterfly_write_scripts(dir, sc, o, r) != 0;
    static const char *const figs[] = {"butterfly", "divergence", NULL};
    int rendered = !bad && exp_render(dir, figs, render, notice, len);
    bad |= butterfly_write_json(P("butterfly.json"), sc, o, r, rendered, notice) != 0;
#undef P
    return bad ? -1 : 0;
}

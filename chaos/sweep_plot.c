/* sweep_plot.c: the sweep's figures, from DIR/results.json, into DIR/figures/ (an atomic,
 * guarded directory): the data as CSV beside gnuplot scripts that use the analysis toolkit's
 * header (ana_gp_begin: PNG and SVG), rendered unless told not to.
 *
 *   1 axis:  invariants.gp   K0, K1, K2, D0, D2 and the winner's share against the axis, mean
 *                            +- ensemble sd (the fit's se for a single run), packet level and
 *                            model on the same axes: a bifurcation-style diagram
 *   2 axes:  k1_ENGINE.gp    heat map of K1 over the grid, one per engine
 *            validity.gp     heat map of the model's relative K1 error (model - packet)/packet in
 *                            per cent: where the model can stand in for the packet level
 * Other sweeps (no axis, more than two) get no figures (the notice says so). */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/ana.h"
#include "chaos/sweep.h"
#include "core/outdir.h"

static const char *const qn[] = {"K0", "K1", "K2", "D0", "D2", "winner_share"};
#define NQN 6

static double num(json_t *j)
{
    return json_is_number(j) ? json_number_value(j) : NAN;
}

static void cell(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, ",%.10g", v);
    else
        fputs(",nan", fp);
}

/* x position of axis value i: the number when every value is one, else the index */
static int numeric(const struct sw_axis *a)
{
    for (int i = 0; i < a->n; i++)
        if (!isfinite(a->num[i])) return 0;
    return 1;
}

static double pos(const struct sw_axis *a, int i)
{
    return numeric(a) ? a->num[i] : i;
}

static void tics(FILE *fp, const char *which, const struct sw_axis *a, int force)
{
    if (numeric(a) && !force) return;
    int step = a->n > 12 ? (a->n + 11) / 12 : 1;
    fprintf(fp, "set %stics (", which);
    char q[ANA_GP_STR_LEN(sizeof a->text[0])];
    for (int i = 0; i < a->n; i += step)
        fprintf(fp, "%s%s %d", i ? ", " : "", ana_gp_str(q, sizeof q, a->text[i]), i);
    fprintf(fp, ")\n");
}

/* data.csv: point, x[, y], then per engine and quantity mean and error bar (the ensemble's sd,
 * else the fit's se, else 0 for a mean without either) */
static int write_data(const struct sw_plan *p, json_t *res, const char *dir, double *relmax,
                      int *have)
{
    *relmax = 0;
    for (int k = 0; k < NQN; k++)
        have[k] = 0;
    char path[4300];
    snprintf(path, sizeof path, "%s/data.csv", dir);
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const struct sw_spec *s = p->spec;
    fputs("point,x,y", fp);
    for (int e = 0; e < p->nengines; e++)
        for (int k = 0; k < NQN; k++)
            fprintf(fp, ",%s_%s,%s_%s_err", sw_engine_names[p->engine[e]], qn[k],
                    sw_engine_names[p->engine[e]], qn[k]);
    fputs(",rel_K1_pct\n", fp);
    size_t i;
    json_t *pt;
    json_array_foreach(json_object_get(res, "points"), i, pt)
    {
        size_t point = (size_t)json_integer_value(json_object_get(pt, "point"));
        fprintf(fp, "%zu", point);
        for (int a = 0; a < 2; a++)
            cell(fp, a < s->naxes ? (s->naxes == 1 ? pos(&s->axes[a], sw_point_index(p, point, a))
                                                   : sw_point_index(p, point, a))
                                  : NAN);
        json_t *eng = json_object_get(pt, "engines");
        for (int e = 0; e < p->nengines; e++) {
            json_t *r = json_object_get(eng, sw_engine_names[p->engine[e]]);
            for (int k = 0; k < NQN; k++) {
                json_t *q = json_object_get(r, qn[k]);
                double sd = num(json_object_get(q, "sd")), se = num(json_object_get(q, "se"));
                double mean = num(json_object_get(q, "mean"));
                cell(fp, mean);
                have[k] |= isfinite(mean);
                /* a value without a known error (one member, no fit: the winner's share) has a
                 * bar of 0: a NaN bar would make gnuplot drop the point */
                cell(fp, isfinite(sd) ? sd : isfinite(se) ? se : isfinite(mean) ? 0 : NAN);
            }
        }
        json_t *vs = json_object_get(json_object_get(eng, "model"), "vs_packet");
        double rel = 100 * num(json_object_get(vs, "rel_K1"));
        cell(fp, rel);
        if (isfinite(rel) && fabs(rel) > *relmax) *relmax = fabs(rel);
        fputc('\n', fp);
        if (s->naxes == 2 && sw_point_index(p, point, 1) == s->axes[1].n - 1) fputc('\n', fp);
    }
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

/* column of engine e's quantity k in data.csv (1-based) */
static int col(int e, int k)
{
    return 4 + 2 * (e * NQN + k);
}

/* have[k]: quantity k has a value at some point, for some engine */
static int one_axis(const struct sw_plan *p, const char *dir, const int *have)
{
    const struct sw_axis *a = &p->spec->axes[0];
    FILE *fp = ana_gp_begin(dir, "invariants",
                            "entropies, dimensions and the winner's share "
                            "along the sweep's axis (packet level and model)");
    if (!fp) return -1;
    fputs(
        "if (fmt eq \"png\") { set terminal pngcairo size 1200,1100 noenhanced font \"sans,10\" } "
        "else { set terminal svg size 1200,1100 noenhanced font \"sans,10\" }\n"
        "set output \"invariants.\".fmt\n",
        fp);
    char key[ANA_GP_STR_LEN(sizeof a->key)];
    ana_gp_str(key, sizeof key, a->key);
    fprintf(fp, "set multiplot layout 3,2 title %s\nset key top left\nset grid\n", key);
    int logx = numeric(a) && a->num[0] > 0 && a->num[a->n - 1] / a->num[0] >= 20;
    if (logx) fputs("set logscale x\n", fp);
    double lo = pos(a, 0), hi = pos(a, a->n - 1), pad = logx ? 1.08 : 0;
    if (lo > hi) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    if (logx)
        fprintf(fp, "set xrange [%.10g:%.10g]\n", lo / pad, hi * pad);
    else if (hi > lo)
        fprintf(fp, "set xrange [%.10g:%.10g]\n", lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo));
    tics(fp, "x", a, 0);
    fprintf(fp, "set xlabel %s\n", key);
    for (int k = 0; k < NQN; k++) {
        fprintf(fp, "set ylabel \"%s\"\n", k == NQN - 1 ? "winner's share" : qn[k]);
        if (!have[k]) { /* nothing measured (e.g. D0 of short runs): an empty frame, since a
                         * plot without a single point would abort the whole script */
            fputs("set yrange [0:1]\nplot -1 notitle\nset autoscale y\n", fp);
            continue;
        }
        fputs("plot ", fp);
        for (int e = 0; e < p->nengines; e++)
            fprintf(fp,
                    "%s\"data.csv\" skip 1 using 2:%d:%d with yerrorlines pt %d lc %d title "
                    "\"%s\"",
                    e ? ", " : "", col(e, k), col(e, k) + 1, 7 - 2 * e, e + 1,
                    sw_engine_names[p->engine[e]]);
        fputc('\n', fp);
    }
    fputs("unset multiplot\n", fp);
    return ana_gp_end(fp);
}

static void heat_head(FILE *fp, const struct sw_plan *p)
{
    const struct sw_spec *s = p->spec;
    tics(fp, "x", &s->axes[0], 1);
    tics(fp, "y", &s->axes[1], 1);
    char x[ANA_GP_STR_LEN(sizeof s->axes[0].key)], y[sizeof x];
    fprintf(fp,
            "set xlabel %s\nset ylabel %s\nset xrange [-0.5:%d.5]\nset yrange "
            "[-0.5:%d.5]\nunset key\n",
            ana_gp_str(x, sizeof x, s->axes[0].key), ana_gp_str(y, sizeof y, s->axes[1].key),
            s->axes[0].n - 1, s->axes[1].n - 1);
}

static int two_axes(const struct sw_plan *p, const char *dir, double relmax, const char **names,
                    int *n)
{
    if (!(relmax > 0)) relmax = 1;
    for (int e = 0; e < p->nengines; e++) {
        char name[32], what[128];
        snprintf(name, sizeof name, "k1_%s", sw_engine_names[p->engine[e]]);
        snprintf(what, sizeof what, "K1 over the sweep's grid (%s)", sw_engine_names[p->engine[e]]);
        FILE *fp = ana_gp_begin(dir, name, what);
        if (!fp) return -1;
        heat_head(fp, p);
        fprintf(fp,
                "set title \"K1 (%s)\"\nset palette rgb 33,13,10\nset cblabel \"K1\"\n"
                "plot \"data.csv\" skip 1 using 2:3:(0.5):(0.5):%d with boxxyerror fs solid 1.0 "
                "noborder fc palette, \"data.csv\" skip 1 using 2:3:(sprintf(\"%%.3f\", $%d)) "
                "with labels font \",8\"\n",
                sw_engine_names[p->engine[e]], col(e, 1), col(e, 1));
        if (ana_gp_end(fp)) return -1;
        names[(*n)++] = e ? "k1_model" : p->engine[0] == SW_MODEL ? "k1_model" : "k1_packet";
    }
    if (p->nengines == 2) {
        FILE *fp = ana_gp_begin(dir, "validity",
                                "the model's validity map: relative K1 error over the grid");
        if (!fp) return -1;
        heat_head(fp, p);
        int rc = col(p->nengines, 0); /* rel_K1_pct follows the engines' columns */
        fprintf(fp,
                "set title \"model vs packet level: (K1 model - K1 packet) / K1 packet, %%\"\n"
                "set palette defined (-1 \"blue\", 0 \"white\", 1 \"red\")\n"
                "set cbrange [-%.10g:%.10g]\nset cblabel \"%%\"\n"
                "plot \"data.csv\" skip 1 using 2:3:(0.5):(0.5):%d with boxxyerror fs solid 1.0 "
                "noborder fc palette, \"data.csv\" skip 1 using 2:3:(sprintf(\"%%.0f\", $%d)) "
                "with labels font \",8\"\n",
                relmax, relmax, rc, rc);
        if (ana_gp_end(fp)) return -1;
        names[(*n)++] = "validity";
    }
    return 0;
}

int sw_plot(const struct sw_plan *p, const char *dir, int render, char *notice, size_t len)
{
    notice[0] = '\0';
    const struct sw_spec *s = p->spec;
    if (s->naxes < 1 || s->naxes > 2) {
        snprintf(notice, len, "no figures for a sweep with %d axes (1 or 2 have figures)",
                 s->naxes);
        return 0;
    }
    char path[4300];
    snprintf(path, sizeof path, "%s/results.json", dir);
    json_t *res = json_load_file(path, 0, NULL);
    if (!res) return -1;
    snprintf(path, sizeof path, "%s/figures", dir);
    struct outdir od;
    if (outdir_begin(&od, path) != 0) {
        json_decref(res);
        snprintf(notice, len, "%s", od.why);
        return -1;
    }
    const char *names[4];
    double relmax;
    int have[NQN];
    int n = 0, rc = write_data(p, res, od.tmp, &relmax, have);
    json_decref(res);
    if (rc == 0 && s->naxes == 1) {
        rc = one_axis(p, od.tmp, have);
        names[n++] = "invariants";
    } else if (rc == 0) {
        rc = two_axes(p, od.tmp, relmax, names, &n);
    }
    int rendered = 0;
    if (rc == 0 && render) rendered = ana_gp_render(od.tmp, names, n, notice, len);
    if (rc == 0 && !render) snprintf(notice, len, "figures not rendered (--no-render)");
    if (rc != 0 || outdir_commit(&od) != 0) {
        outdir_abort(&od);
        return -1;
    }
    return rendered;
}

/* ana_json.c: analysis.json: every number with its error and the window it was fitted over.
 * Keys keep insertion order and reals a fixed precision, so equal inputs give equal bytes. */
#include "core/jstr.h"
#include "analysis/ana.h"
#include "version.h"

#include <jansson.h>
#include <math.h>
#include <stdio.h>

static json_t *num(double x)
{
    return isfinite(x) ? json_real(x) : json_null();
}

static json_t *range_i(int a, int b)
{
    return json_pack("[ii]", a, b);
}

/* A fitted slope: value and standard error, intercept, window, how the window was chosen. */
static json_t *fit_obj(const struct ana_fit *f, const char *vname, double scale)
{
    if (!f->ok)
        return json_pack("{s:n,s:o,s:s}", vname, "fit_n", range_i(f->lo, f->hi), "note",
                         "window too short to fit");
    json_t *o = json_object();
    json_object_set_new(o, vname, num(f->f.slope * scale));
    json_object_set_new(o, "se", num(f->f.se_slope * scale));
    json_object_set_new(o, "intercept", num(f->f.intercept));
    json_object_set_new(o, "intercept_se", num(f->f.se_intercept));
    json_object_set_new(o, "rms_residual", num(f->f.rms));
    json_object_set_new(o, "points", json_integer((json_int_t)f->f.npts));
    json_object_set_new(o, "window", json_string(f->user ? "user" : "auto"));
    return o;
}

static const char *est_name(int est)
{
    return est == SYM_EST_SLOPE ? "slope" : "plateau";
}

/* An entropy: fit_obj's keys (the reported estimator), then how it was obtained and the
 * alternatives, so the choice can be judged: the plateau of h(n), the slope of H(n) over the
 * same window, and the slope over the paper's window n = 1..12. */
static void entropy_extra(json_t *o, const struct ana_fit *f, const char *vname)
{
    json_object_set_new(o, "estimator", json_string(est_name(f->est)));
    json_object_set_new(o, "search_n", range_i(f->search_lo, f->search_hi));
    json_object_set_new(o, "plateau_found",
                        f->plateau_found < 0 ? json_null() : json_boolean(f->plateau_found));
    if (f->ok) {
        const struct sym_est *e = &f->e;
        int pl = f->est == SYM_EST_PLATEAU;
        json_object_set_new(o, "window_spread", num(e->spread));
        json_object_set_new(o, "se_window", num(f->se_window));
        json_object_set_new(o, "se_boot", num(f->se_boot));
        /* every reasonable window: what the choice of window can move the value by */
        const struct sym_spread *ws = &f->ws;
        json_t *x = json_object();
        json_object_set_new(x, "search_n", range_i(f->search_lo, f->search_hi));
        json_object_set_new(x, "count", json_integer(ws->windows));
        json_object_set_new(x, "min", num(ws->min));
        json_object_set_new(x, "min_n", range_i(ws->at_min.lo, ws->at_min.hi));
        json_object_set_new(x, "max", num(ws->max));
        json_object_set_new(x, "max_n", range_i(ws->at_max.lo, ws->at_max.hi));
        json_object_set_new(x, "max_dev", num(f->ws_dev));
        json_object_set_new(x, "relative_spread", num((ws->max - ws->min) / fabs(f->f.slope)));
        json_object_set_new(x, "covered",
                            ws->windows ? json_boolean(f->ws_dev <= f->f.se_slope) : json_null());
        json_object_set_new(o, "windows", x);
        x = json_object();
        json_object_set_new(x, vname, num(e->plateau));
        json_object_set_new(x, "spread", num(e->spread));
        json_object_set_new(x, "se_boot", num(pl ? f->se_boot : f->alt_se_boot));
        json_object_set_new(o, "plateau", x);
        x = json_object();
        json_object_set_new(x, vname, num(e->slope.slope));
        json_object_set_new(x, "se", num(e->slope.se_slope));
        json_object_set_new(x, "intercept", num(e->slope.intercept));
        json_object_set_new(x, "intercept_se", num(e->slope.se_intercept));
        json_object_set_new(x, "rms_residual", num(e->slope.rms));
        json_object_set_new(x, "se_boot", num(pl ? f->alt_se_boot : f->se_boot));
        json_object_set_new(o, "slope", x);
    }
    json_t *p = json_object();
    json_object_set_new(p, "fit_n", range_i(1, f->paper_hi));
    json_object_set_new(p, vname, f->paper_ok ? num(f->paper.slope) : json_null());
    json_object_set_new(p, "se", f->paper_ok ? num(f->paper.se_slope) : json_null());
    json_object_set_new(p, "se_boot", num(f->paper_se_boot));
    json_object_set_new(o, "paper_window", p);
}

static json_t *symbols_obj(const struct ana_opts *o, const struct ana_result *r)
{
    json_t *s = json_object();
    json_object_set_new(s, "symbols", json_integer((json_int_t)r->m));
    json_object_set_new(s, "letters", json_integer(r->L));
    json_object_set_new(s, "nmax", json_integer(r->nb));
    json_t *N = json_array(), *un = json_array(), *ws = json_array(), *wr = json_array();
    for (int n = 1; n <= r->nb; n++) {
        json_array_append_new(N, json_integer((json_int_t)r->blocks[n - 1].distinct));
        json_array_append_new(un, num(sym_unseen(&r->blocks[n - 1])));
        json_array_append_new(ws, json_boolean(sym_well_sampled(&r->blocks[n - 1], 0)));
        json_array_append_new(wr, json_boolean(sym_well_sampled(&r->blocks[n - 1], 1)));
    }
    json_object_set_new(s, "N", N);
    json_object_set_new(s, "unseen_chao1", un);
    json_object_set_new(s, "well_sampled", ws);
    json_object_set_new(s, "well_sampled_rare", wr);
    json_t *kn = json_object();
    for (int k = 0; k < o->nq; k++) {
        char key[32];
        snprintf(key, sizeof key, "%g", o->q[k]);
        json_t *a = json_array();
        for (int n = 1; n <= r->nb; n++)
            json_array_append_new(a, num(r->blocks[n - 1].renyi[k]));
        json_object_set_new(kn, key, a);
    }
    json_object_set_new(s, "Kq_n", kn);
    /* h(n) = H(n+1) - H(n), n = 1..nmax-1: "lnN" for K0, then every q */
    json_t *hn = json_object();
    for (int i = 0; i < o->nq + 2; i++) {
        int k = i == 0 ? SYM_H_LNN : i == 1 ? SYM_H_CHAO1 : i - 2;
        char key[32];
        if (k < 0)
            snprintf(key, sizeof key, "%s", k == SYM_H_CHAO1 ? "lnN_chao1" : "lnN");
        else
            snprintf(key, sizeof key, "%g", o->q[k]);
        json_t *a = json_array();
        for (int n = 1; n < r->nb; n++)
            json_array_append_new(
                a, num(sym_block_h(&r->blocks[n], k) - sym_block_h(&r->blocks[n - 1], k)));
        json_object_set_new(hn, key, a);
    }
    json_object_set_new(s, "h_n", hn);
    return s;
}

static json_t *topo_obj(const struct ana_result *r)
{
    json_t *t = fit_obj(&r->k0, "K0", 1);
    json_object_set_new(t, "words",
                        json_string(r->k0.k == SYM_H_CHAO1 ? "seen + unseen (Chao1)" : "seen"));
    json_object_set_new(t, "fit_n", range_i(r->k0.lo, r->k0.hi));
    if (r->k0.ok) {
        double A = exp(r->k0.f.intercept);
        json_object_set_new(t, "growth", num(exp(r->k0.f.slope)));
        json_object_set_new(t, "growth_se", num(exp(r->k0.f.slope) * r->k0.f.se_slope));
        json_object_set_new(t, "prefactor", num(A));
        json_object_set_new(t, "prefactor_se", num(A * r->k0.f.se_intercept));
        json_object_set_new(t, "D0_symbolic", num(r->k0.f.slope / log(r->L)));
    }
    entropy_extra(t, &r->k0, "K0");
    return t;
}

static json_t *renyi_obj(const struct ana_opts *o, const struct ana_result *r)
{
    json_t *a = json_array();
    for (int k = 0; k < o->nq; k++) {
        json_t *e = fit_obj(&r->kq[k], "Kq", 1);
        json_object_set_new(e, "q", num(o->q[k]));
        json_object_set_new(e, "fit_n", range_i(r->kq[k].lo, r->kq[k].hi));
        if (r->kq[k].ok && r->L > 1) {
            json_object_set_new(e, "Dq", num(r->kq[k].f.slope / log(r->L)));
            json_object_set_new(e, "Dq_se", num(r->kq[k].f.se_slope / log(r->L)));
        }
        entropy_extra(e, &r->kq[k], "Kq");
        json_array_append_new(a, e);
    }
    return a;
}

static json_t *sat_obj(const struct ana_result *r)
{
    if (!r->sat.detected) return json_pack("{s:b}", "detected", 0);
    const struct fit_line *f = &r->sat.lin;
    return json_pack("{s:b,s:o,s:o,s:o,s:o,s:o}", "detected", 1, "fit_n",
                     range_i(r->sat.from_n, r->sat.to_n), "slope", num(f->slope), "slope_se",
                     num(f->se_slope), "intercept", num(f->intercept), "intercept_se",
                     num(f->se_intercept));
}

static int find_q(const struct ana_opts *o, double q)
{
    for (int k = 0; k < o->nq; k++)
        if (o->q[k] == q) return k;
    return -1;
}

static json_t *period_obj(const struct ana_opts *o, const struct ana_result *r)
{
    const struct sym_period *p = &r->period;
    json_t *j = json_object();
    json_object_set_new(j, "found", json_boolean(p->found));
    json_object_set_new(j, "min_match", json_integer((json_int_t)o->min_match));
    if (!p->found) return j;
    json_object_set_new(j, "period", json_integer((json_int_t)p->period));
    json_object_set_new(j, "transient", json_integer((json_int_t)p->transient));
    json_object_set_new(j, "periodic_symbols", json_integer((json_int_t)p->tail));
    json_object_set_new(j, "repetitions", num((double)p->tail / (double)p->period));
    /* Grebogi-Ott-Yorke: N ~ (8/pi l^2)^(K0/K2) */
    int k2 = find_q(o, 2);
    if (r->k0.ok && k2 >= 0 && r->kq[k2].ok && r->kq[k2].f.slope > 0) {
        double K0 = r->k0.f.slope, K2 = r->kq[k2].f.slope;
        double lg = sym_goy_log10_cells((double)p->period, K0, K2), e = K0 / K2;
        json_object_set_new(j, "cells_goy",
                            json_pack("{s:o,s:o,s:o}", "N", num(pow(10, lg)), "log10_N", num(lg),
                                      "exponent_K0_over_K2", num(e)));
    } else {
        json_object_set_new(j, "cells_goy", json_null());
    }
    return j;
}

static json_t *section_obj(const struct ana_result *r)
{
    json_t *s = json_object();
    json_object_set_new(s, "points", json_integer((json_int_t)r->m));
    json_object_set_new(s, "loss_surface",
                        r->has_Q ? json_pack("{s:o,s:s}", "Q", num(r->Q), "source", r->Q_source)
                                 : json_null());
    json_object_set_new(s, "sum_w",
                        json_pack("{s:o,s:o,s:o,s:o}", "mean", num(r->sums.sum_mean), "sd",
                                  num(r->sums.sum_sd), "min", num(r->sums.sum_min), "max",
                                  num(r->sums.sum_max)));
    return s;
}

static json_t *dim_fit(const struct ana_result *r, const struct ana_fit *f, const char *name)
{
    json_t *d = fit_obj(f, name, 1);
    json_object_set_new(d, "fit_scales", range_i(f->lo, f->hi));
    json_object_set_new(d, "plateau_found",
                        f->plateau_found < 0 ? json_null() : json_boolean(f->plateau_found));
    json_object_set_new(d, "se_fit", num(f->se_fit));
    json_object_set_new(d, "se_window", num(f->se_window));
    json_object_set_new(d, "se_boot", num(f->se_boot));
    int ok = f->lo >= 0 && f->hi < r->nscales && f->hi >= f->lo;
    json_object_set_new(d, "fit_eps",
                        ok ? json_pack("[oo]", num(r->scales[f->hi].eps), num(r->scales[f->lo].eps))
                           : json_null());
    return d;
}

static json_t *dims_obj(const struct ana_result *r)
{
    if (r->pdim < 1 || r->nscales == 0) return json_null();
    json_t *d = json_object();
    json_object_set_new(d, "projected_dim", json_integer(r->pdim));
    json_object_set_new(d, "extent", num(r->extent));
    json_t *e = json_array(), *n = json_array(), *s2 = json_array();
    for (int k = 0; k < r->nscales; k++) {
        json_array_append_new(e, num(r->scales[k].eps));
        json_array_append_new(n, num(r->scales[k].boxes));
        json_array_append_new(s2, num(r->scales[k].s2));
    }
    json_t *nm = json_array(), *na = json_array(), *l0 = json_array(), *l2 = json_array();
    for (int k = 0; k < r->nscales; k++) {
        json_array_append_new(nm, num(r->scales[k].boxes_mean));
        json_array_append_new(na, json_integer((json_int_t)r->scales[k].boxes_anchored));
        json_array_append_new(l0, k ? num(frac_local_slope(r->scales, k, 0)) : json_null());
        json_array_append_new(l2, k ? num(frac_local_slope(r->scales, k, 2)) : json_null());
    }
    json_object_set_new(d, "grids", json_integer(FRAC_GRIDS));
    json_object_set_new(d, "eps", e);
    json_object_set_new(d, "N", n);
    json_object_set_new(d, "S2", s2);
    json_object_set_new(d, "N_mean", nm);
    json_object_set_new(d, "N_anchored", na);
    json_object_set_new(d, "local_D0", l0);
    json_object_set_new(d, "local_D2", l2);
    json_object_set_new(d, "D0", dim_fit(r, &r->d0, "D0"));
    json_object_set_new(d, "D2", dim_fit(r, &r->d2, "D2"));
    return d;
}

int ana_write_json(const char *path, const struct ana_opts *o, const struct ana_input *in,
                   const struct ana_result *r)
{
    json_t *j = json_object();
    json_object_set_new(j, "program", json_string("tcpchaos analyze"));
    json_object_set_new(j, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(j, "engine", tc_jstr(in->engine));
    json_object_set_new(j, "scenario", tc_jstr(in->scenario));
    json_object_set_new(j, "events",
                        json_pack("{s:I,s:I,s:I,s:o}", "total", (json_int_t)r->events, "skipped",
                                  (json_int_t)r->skipped, "used", (json_int_t)r->m, "skip_s",
                                  num(o->skip)));
    json_object_set_new(j, "words", symbols_obj(o, r));
    json_object_set_new(j, "topological_entropy", topo_obj(r));
    json_object_set_new(j, "renyi", renyi_obj(o, r));
    json_object_set_new(j, "saturation", sat_obj(r));
    json_object_set_new(j, "multifractal",
                        json_pack("{s:i,s:I,s:s}", "n", r->mf_n, "words", (json_int_t)r->mf_words,
                                  "file", "multifractal.csv"));
    json_object_set_new(j, "period", period_obj(o, r));
    json_object_set_new(j, "section", section_obj(r));
    json_object_set_new(j, "dimensions", dims_obj(r));
    json_t *bt = json_object();
    json_object_set_new(bt, "method", json_string("moving-block"));
    json_object_set_new(bt, "replicates", json_integer(r->boot.replicates));
    json_object_set_new(bt, "seed", json_integer((json_int_t)r->boot.seed));
    json_object_set_new(
        bt, "words",
        r->boot.replicates
            ? json_pack("{s:I,s:i}", "block", (json_int_t)r->boot.block, "word_len", r->boot.len)
            : json_null());
    json_object_set_new(bt, "points",
                        r->boot.points_block
                            ? json_pack("{s:I}", "block", (json_int_t)r->boot.points_block)
                            : json_null());
    json_object_set_new(j, "bootstrap", bt);
    json_object_set_new(j, "figures",
                        json_pack("{s:b,s:s}", "rendered", r->rendered, "notice", r->notice));
    int rc =
        json_dump_file(j, path, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(10));
    json_decref(j);
    return rc;
}

/* exp_orbit.c: the orbit experiment (exp_orbit.h). */
#include "chaos/exp_orbit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/workers.h"

void orbit_exp_defaults(struct orbit_exp_opts *o)
{
    memset(o, 0, sizeof *o);
    o->ics = 5;
    o->find.max_events = 200000;
    o->find.hash_bits = 64;
    o->find.int_clock = 1;
    o->anarender = 1;
}

int orbit_ic_scenario(const struct scenario *base, int k, struct scenario *sc)
{
    if (scenario_copy(sc, base)) return -1; /* its flows are changed: not the base's */
    if (k == 0) return 0;
    for (int f = 0; f < sc->nflows; f++) {
        sc->flows[f].start += (tc_time)((k * (2 * f + 3)) % 17) * (TC_S / 10);
        sc->flows[f].tcp.windowInit_ = 1 + k % 4;
    }
    return 0;
}

struct job {
    const struct scenario *base;
    const struct orbit_opts *find;
};

/* What a worker sends back: the result's numbers, then the loss record's arrays. */
struct wire {
    int32_t found, confirmed, oom, nflows;
    uint64_t first_point, points, transient, period, collisions, state_words, n;
    int64_t t_first, t_period;
};

static int put_rec(struct wp_out *out, const struct chaos_rec *r)
{
    size_t n = r->n, nf = (size_t)r->nflows;
    return wp_out_put(out, r->t, n * sizeof *r->t) ||
           wp_out_put(out, r->flow, n * sizeof *r->flow) ||
           wp_out_put(out, r->dir, n * sizeof *r->dir) ||
           wp_out_put(out, r->seqno, n * sizeof *r->seqno) ||
           wp_out_put(out, r->w, n * nf * sizeof *r->w);
}

static int task(void *ctx, size_t k, struct wp_out *out)
{
    const struct job *j = ctx;
    struct scenario *sc = malloc(sizeof *sc);
    if (!sc) return -1;
    if (orbit_ic_scenario(j->base, (int)k, sc)) {
        free(sc);
        return -1;
    }
    struct orbit_result r;
    int rc = orbit_find(sc, j->find, &r);
    struct wire w = {r.found,  r.confirmed, r.oom || rc != 0, r.rec.nflows, r.first_point,
                     r.points, r.transient, r.period,         r.collisions, r.state_words,
                     r.rec.n,  r.t_first,   r.t_period};
    int bad = wp_out_put(out, &w, sizeof w) || put_rec(out, &r.rec);
    orbit_result_free(&r);
    scenario_free(sc);
    free(sc);
    return bad ? -1 : 0;
}

static int unpack(const struct wp_result *res, struct orbit_ic *ic)
{
    struct wire w;
    if (!res->done || res->status != 0 || res->n < sizeof w) return -1;
    memcpy(&w, res->data, sizeof w);
    size_t n = w.n, nf = (size_t)w.nflows;
    const struct chaos_rec *z = &ic->rec; /* the record's element sizes (put_rec's layout) */
    size_t sf = sizeof *z->flow, sd = sizeof *z->dir;
    size_t need = sizeof w + n * (8 + sf + sd + 4 + 8 * nf);
    if (res->n != need) return -1;
    ic->found = w.found;
    ic->confirmed = w.confirmed;
    ic->n = n;
    ic->first_point = w.first_point;
    ic->points = w.points;
    ic->transient = w.transient;
    ic->period = w.period;
    ic->collisions = w.collisions;
    ic->state_words = w.state_words;
    ic->t_first = w.t_first;
    ic->t_period = w.t_period;
    const unsigned char *p = res->data + sizeof w;
    chaos_rec_init(&ic->rec, (int)nf);
    ic->rec.t = malloc((n ? n : 1) * 8);
    ic->rec.flow = malloc((n ? n : 1) * sf);
    ic->rec.dir = malloc((n ? n : 1) * sd);
    ic->rec.seqno = malloc((n ? n : 1) * 4);
    ic->rec.w = malloc((n ? n : 1) * 8 * nf);
    if (!ic->rec.t || !ic->rec.flow || !ic->rec.dir || !ic->rec.seqno || !ic->rec.w) return -1;
    memcpy(ic->rec.t, p, n * 8), p += n * 8;
    memcpy(ic->rec.flow, p, n * sf), p += n * sf;
    memcpy(ic->rec.dir, p, n * sd), p += n * sd;
    memcpy(ic->rec.seqno, p, n * 4), p += n * 4;
    memcpy(ic->rec.w, p, n * 8 * nf);
    ic->rec.n = ic->rec.cap = n;
    return 0;
}

static int same_word(const struct orbit_ic *a, const struct orbit_ic *b)
{
    if (!a->found || !b->found || a->period != b->period) return 0;
    size_t l = a->period;
    const int32_t *x = a->rec.flow + a->transient, *y = b->rec.flow + b->transient;
    for (size_t k = 0; k < l; k++)
        if (x[(a->rot + k) % l] != y[(b->rot + k) % l]) return 0;
    return 1;
}

static size_t rotation(const struct orbit_ic *ic)
{
    return orbit_least_rotation(ic->rec.flow + ic->transient, ic->period);
}

/* Entropies for GOY from condition 0's loss stream, transient and cycle together. A failure
 * of the toolkit is reported (ana_err) but does not fail the experiment. */
static int entropies(const struct scenario *sc, const struct orbit_exp_opts *o,
                     struct orbit_exp_result *r)
{
    memset(&r->ent, 0, sizeof r->ent);
    if (!r->have) {
        r->ent.K[0] = r->ent.K[2] = NAN;
        return 0;
    }
    if (r->ic[0].rec.n <= 1) return 0;
    char dir[4200];
    if (exp_anadir(o->anadir, "analysis", dir, sizeof dir) != 0) return -1;
    if (chaos_entropies(&r->ic[0].rec, 0, r->ic[0].rec.n, sc->name, dir, o->anarender, &r->ent,
                        r->ana_err, sizeof r->ana_err) == 0)
        r->have_ent = r->ent.ok[0] && r->ent.ok[2];
    else if (!r->ana_err[0])
        snprintf(r->ana_err, sizeof r->ana_err, "failed");
    if (!o->anadir) exp_tmpdir_remove(dir);
    return 0;
}

static void summarise(struct orbit_exp_result *r)
{
    double lsum = 0;
    r->same_period = r->same_cycle = 1;
    for (long k = 0; k < r->nics; k++) {
        const struct orbit_ic *ic = &r->ic[k];
        if (!ic->found) {
            r->same_period = r->same_cycle = 0;
            continue;
        }
        lsum += (double)ic->period;
        r->nfound++;
        r->same_period &= ic->period == r->ic[0].period;
        r->same_cycle &= ic->cls == 0;
    }
    const struct chaos_entropies *e = &r->ent;
    r->l_mean = r->nfound ? lsum / r->nfound : NAN;
    double cells = 8.0 / M_PI * r->l_mean * r->l_mean;
    r->expo = r->have_ent ? e->K[0] / e->K[2] : NAN;
    r->N = r->have_ent && r->nfound ? pow(cells, r->expo) : NAN;
    r->expo_w = r->have_ent && e->ok0w ? e->K0w / e->K[2] : NAN;
    r->N_w = isfinite(r->expo_w) && r->nfound ? pow(cells, r->expo_w) : NAN;
}

int orbit_exp_run(const struct scenario *sc, const struct orbit_exp_opts *o,
                  const struct exp_ctl *ctl, struct orbit_exp_result *r, char *err, size_t len)
{
    if (r) memset(r, 0, sizeof *r);
    if (ctl && ctl->model) {
        snprintf(err, len,
                 "--model: exact recurrence is not meaningful for the fluid+phase model: its "
                 "windows are continuous (real-valued, coupled through the queue), so its state "
                 "practically never repeats exactly; use butterfly, lyapunov or basin --model, "
                 "or orbit on the packet level");
        return EXP_BADINPUT;
    }
    if (o->ics < 1 || o->ics > ORBIT_MAX_ICS || o->find.max_events < 1 || o->find.hash_bits < 1 ||
        o->find.hash_bits > 64) {
        snprintf(err, len, "ics must be in [1, %d], max_events >= 1, hash_bits in [1, 64]",
                 ORBIT_MAX_ICS);
        return EXP_BADINPUT;
    }
    struct job job = {sc, &o->find};
    struct wp pool;
    struct wp_opts wo;
    exp_pool_opts(ctl, "orbit", &wo);
    int prc = wp_run(&pool, (size_t)o->ics, task, &job, &wo);
    if (prc == WP_FAILED) {
        snprintf(err, len, "%s", pool.err);
        wp_free(&pool);
        return EXP_FAIL;
    }
    r->nics = o->ics;
    r->ic = calloc((size_t)o->ics, sizeof *r->ic);
    if (!r->ic) {
        wp_free(&pool);
        snprintf(err, len, "out of memory");
        return EXP_FAIL;
    }
    r->complete = prc == WP_DONE;
    for (long k = 0; k < o->ics; k++) {
        struct orbit_ic *ic = &r->ic[k];
        ic->ok = unpack(&pool.res[k], ic) == 0;
        if (!ic->ok && pool.res[k].done) {
            ic->failed = 1;
            r->complete = 0;
        }
        ic->found &= ic->ok;
        r->have |= ic->ok;
        ic->cls = (int)k;
        if (ic->found) {
            ic->rot = rotation(ic);
            for (long q = 0; q < k; q++)
                if (same_word(&r->ic[q], ic)) {
                    ic->cls = (int)q;
                    break;
                }
        }
    }
    wp_free(&pool);
    if (entropies(sc, o, r) != 0) {
        snprintf(err, len, "cannot create the analysis directory");
        return EXP_FAIL;
    }
    summarise(r);
    return EXP_OK;
}

void orbit_exp_free(struct orbit_exp_result *r)
{
    for (long k = 0; k < r->nics && r->ic; k++)
        chaos_rec_free(&r->ic[k].rec);
    free(r->ic);
    memset(r, 0, sizeof *r);
}

int orbit_exp_write_tables(const char *orbits, const char *words, const struct orbit_exp_result *r)
{
    FILE *fc = fopen(orbits, "w");
    FILE *fw = fopen(words, "w");
    int bad = !fc || !fw;
    if (fc && fw) {
        fprintf(fc, "ic,found,confirmed,transient_losses,transient_s,period_losses,"
                    "period_instants,period_s,same_cycle_as_ic,hash_collisions\n");
        fprintf(fw, "ic,period,word\n");
        for (long k = 0; k < r->nics; k++) {
            const struct orbit_ic *ic = &r->ic[k];
            if (!ic->found) {
                fprintf(fc, "%ld,0,0,nan,nan,nan,nan,nan,nan,%zu\n", k, ic->collisions);
                continue;
            }
            fprintf(fc, "%ld,1,%d,%zu,%.9f,%zu,%zu,%.9f,%d,%zu\n", k, ic->confirmed, ic->transient,
                    tc_to_s(ic->t_first), ic->period, ic->points, tc_to_s(ic->t_period), ic->cls,
                    ic->collisions);
            /* the cycle's word: one digit per loss up to 9 flows, else flows joined by '-'
             * (multifractal.csv's word; docs/formats.md) */
            int sep = ic->rec.nflows > 9;
            fprintf(fw, "%ld,%zu,", k, ic->period);
            for (size_t q = 0; q < ic->period; q++)
                fprintf(fw, sep && q ? "-%d" : "%d", ic->rec.flow[ic->transient + q] + 1);
            fputc('\n', fw);
        }
    }
    if (fc) bad |= exp_close(fc) != 0;
    if (fw) bad |= exp_close(fw) != 0;
    return bad ? -1 : 0;
}

int orbit_exp_write_section(const char *path, const struct orbit_ic *ic)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const struct chaos_rec *r = &ic->rec;
    fprintf(fp, "time,flow");
    for (int f = 0; f < r->nflows; f++)
        fprintf(fp, ",w%d", f + 1);
    fprintf(fp, ",periodic\n");
    size_t end = ic->found ? ic->transient + ic->period : r->n;
    for (size_t i = 0; i < end && i < r->n; i++) {
        fprintf(fp, "%.9f,%d", tc_to_s(r->t[i]), r->flow[i] + 1);
        for (int f = 0; f < r->nflows; f++)
            fprintf(fp, ",%.17g", r->w[i * (size_t)r->nflows + (size_t)f]);
        fprintf(fp, ",%d\n", ic->found && i >= ic->transient);
    }
    return exp_close(fp);
}

int orbit_exp_write_script(const char *dir, const struct orbit_ic *ic)
{
    FILE *fp = chaos_gp_begin(dir, "orbit", "the periodic orbit of condition 0 on the section");
    if (!fp) return -1;
    int pc = 3 + ic->rec.nflows, two = ic->rec.nflows > 1; /* the 'periodic' column */
    fprintf(fp,
            "set title \"periodic orbit (condition 0): period %zu loss events, transient %zu\"\n"
            "set xlabel \"%s\"\nset ylabel \"%s\"\nset key top right\n",
            ic->period, ic->transient, two ? "w1 at loss events (packets)" : "time (s)",
            two ? "w2 at loss events (packets)" : "w1 at loss events (packets)");
    const char *x = two ? "$3" : "$1", *y = two ? "4" : "3";
    fprintf(fp,
            "plot \"section.csv\" skip 1 using (column(%d)==0 ? %s : 1/0):%s with points pt 7 "
            "ps 0.2 lc rgb \"#bbbbbb\" title \"transient\", \"section.csv\" skip 1 using "
            "(column(%d)==1 ? %s : 1/0):%s with points pt 7 ps 0.5 lc rgb \"#cc0000\" title "
            "\"periodic orbit\"\n",
            pc, x, y, pc, x, y);
    return chaos_gp_end(fp);
}

static json_t *ic_json(const struct scenario *base, int k, const struct orbit_ic *ic)
{
    struct scenario *sc = malloc(sizeof *sc);
    if (!sc) return NULL;
    if (orbit_ic_scenario(base, k, sc)) {
        free(sc);
        return NULL;
    }
    json_t *start = json_array(), *winit = json_array();
    for (int f = 0; f < sc->nflows; f++) {
        json_array_append_new(start, json_real(tc_to_s(sc->flows[f].start)));
        json_array_append_new(winit, json_real(sc->flows[f].tcp.windowInit_));
    }
    scenario_free(sc);
    free(sc);
    json_t *j =
        json_pack("{s:i, s:o, s:o, s:b, s:b, s:I}", "ic", k, "start_s", start, "windowInit", winit,
                  "found", ic->found, "confirmed", ic->confirmed, "loss_events", (json_int_t)ic->n);
    if (ic->found) {
        json_object_set_new(j, "transient",
                            json_pack("{s:I, s:I, s:f}", "losses", (json_int_t)ic->transient,
                                      "instants", (json_int_t)ic->first_point + 1, "seconds",
                                      tc_to_s(ic->t_first)));
        json_object_set_new(j, "period",
                            json_pack("{s:I, s:I, s:f}", "losses", (json_int_t)ic->period,
                                      "instants", (json_int_t)ic->points, "seconds",
                                      tc_to_s(ic->t_period)));
        json_object_set_new(j, "same_cycle_as_ic", json_integer(ic->cls));
    } else {
        json_object_set_new(j, "transient", json_null());
        json_object_set_new(j, "period", json_null());
        json_object_set_new(j, "same_cycle_as_ic", json_null());
    }
    json_object_set_new(j, "hash_collisions", json_integer((json_int_t)ic->collisions));
    json_object_set_new(j, "state_words", json_integer((json_int_t)ic->state_words));
    return j;
}

int orbit_exp_write_json(const char *path, const struct scenario *sc,
                         const struct orbit_exp_opts *o, const struct orbit_exp_result *r,
                         int rendered, const char *notice)
{
    json_t *j = exp_json_head("orbit", NULL, sc);
    json_object_set_new(j, "clock", json_string(o->find.int_clock ? "integer" : "ns2"));
    json_object_set_new(j, "max_events", json_integer((json_int_t)o->find.max_events));
    json_object_set_new(j, "hash_bits", json_integer(o->find.hash_bits));
    json_t *ics = json_array();
    for (long k = 0; k < r->nics; k++)
        json_array_append_new(ics, ic_json(sc, (int)k, &r->ic[k]));
    json_object_set_new(j, "ics", ics);
    json_object_set_new(j, "found", json_integer(r->nfound));
    json_object_set_new(j, "period_independent_of_ic",
                        json_boolean(r->nfound == r->nics && r->same_period));
    json_object_set_new(j, "same_cycle_for_all_ics",
                        json_boolean(r->nfound == r->nics && r->same_cycle));
    const struct chaos_entropies *e = &r->ent;
    json_t *g = json_object();
    json_object_set_new(g, "l_mean", exp_jreal(r->l_mean));
    json_object_set_new(g, "K0", exp_jreal(e->K[0]));
    json_object_set_new(g, "K0_se", exp_jreal(e->se[0]));
    json_object_set_new(g, "K2", exp_jreal(e->K[2]));
    json_object_set_new(g, "K2_se", exp_jreal(e->se[2]));
    json_object_set_new(g, "fit_n", json_pack("[i, i]", e->lo[0], e->hi[0]));
    json_object_set_new(g, "exponent_K0_over_K2", exp_jreal(r->expo));
    json_object_set_new(g, "N", exp_jreal(r->N));
    json_object_set_new(g, "log10_N", exp_jreal(r->N > 0 ? log10(r->N) : NAN));
    json_object_set_new(g, "K2_fit_n", json_pack("[i, i]", e->lo[2], e->hi[2]));
    json_object_set_new(g, "K0_over_K2_window", exp_jreal(e->K0w));
    json_object_set_new(g, "K0_over_K2_window_se", exp_jreal(e->K0w_se));
    json_object_set_new(g, "N_same_window", exp_jreal(r->N_w));
    json_object_set_new(g, "log10_N_same_window", exp_jreal(r->N_w > 0 ? log10(r->N_w) : NAN));
    json_object_set_new(g, "entropies_from",
                        json_string("condition 0, every loss event (analysis/)"));
    json_object_set_new(j, "cells_goy", g);
    json_object_set_new(j, "figures", exp_jfigures(rendered, notice));
    json_object_set_new(j, "complete", json_boolean(r->complete));
    return exp_json_write(path, j);
}

int orbit_exp_write(const char *dir, const struct scenario *sc, const struct orbit_exp_opts *o,
                    const struct orbit_exp_result *r, int render, char *notice, size_t len)
{
    char path[4200], words[4200];
#define P(name) (snprintf(path, sizeof path, "%s/%s", dir, name), path)
    snprintf(words, sizeof words, "%s/words.csv", dir);
    int bad = orbit_exp_write_tables(P("orbits.csv"), words, r) != 0, rendered = 0;
    notice[0] = 0;
    if (r->have && r->ic[0].rec.n) {
        const struct orbit_ic *ic = &r->ic[0];
        bad |= exp_write_losses(P("losses.csv"), sc, &ic->rec, 0, ic->rec.n) != 0;
        bad |= orbit_exp_write_section(P("section.csv"), ic) != 0;
        bad |= orbit_exp_write_script(dir, ic) != 0;
        static const char *const figs[] = {"orbit", NULL};
        if (!bad || !render) rendered = exp_render(dir, figs, render, notice, len);
    }
    bad |= orbit_exp_write_json(P("orbit.json"), sc, o, r, rendered, notice) != 0;
#undef P
    return bad ? -1 : 0;
}

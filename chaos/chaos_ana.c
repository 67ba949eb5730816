/* chaos_ana.c: a loss record through the analysis pipeline (chaos_ana.h). */
#include "chaos/chaos_ana.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/ana.h"
#include "engine/trace.h"

int chaos_entropies(const struct chaos_rec *r, size_t from, size_t to, const char *scenario,
                    const char *dir, int render, struct chaos_entropies *e, char *err,
                    size_t errlen)
{
    memset(e, 0, sizeof *e);
    if (to > r->n) to = r->n;
    size_t n = to > from ? to - from : 0;
    struct ana_input in = {.nflows = r->nflows, .n = n};
    snprintf(in.engine, sizeof in.engine, "packet");
    snprintf(in.scenario, sizeof in.scenario, "%s", scenario);
    in.time = malloc((n ? n : 1) * sizeof *in.time);
    in.sym = malloc((n ? n : 1) * sizeof *in.sym);
    /* the section (D0, D2) only where losses.csv would carry it by default: above
     * TRACE_WIDE_MAX flows a box count in nflows - 1 dimensions means nothing at any length of
     * run, and the copy would be n * nflows doubles */
    int wide = trace_wide(r->nflows, WIN_AUTO);
    in.w = wide ? malloc((n ? n : 1) * (size_t)r->nflows * sizeof *in.w) : NULL;
    struct ana_result *res = calloc(1, sizeof *res);
    int rc = -1;
    if (!in.time || !in.sym || (wide && !in.w) || !res) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        in.time[i] = tc_to_s(r->t[from + i]);
        in.sym[i] = (uint32_t)r->flow[from + i];
    }
    if (wide) memcpy(in.w, r->w + from * (size_t)r->nflows, n * (size_t)r->nflows * sizeof *in.w);
    struct ana_opts o;
    ana_opts_default(&o);
    o.render = render;
    if (ana_run(&o, &in, dir, res, err, errlen) != 0) goto done;
    e->symbols = res->m;
    snprintf(e->notice, sizeof e->notice, "%s", res->notice);
    const struct ana_fit *f[3] = {&res->k0, NULL, NULL};
    for (int k = 0; k < o.nq; k++) {
        if (o.q[k] == 1) f[1] = &res->kq[k];
        if (o.q[k] == 2) f[2] = &res->kq[k];
    }
    for (int i = 0; i < 3; i++) {
        e->K[i] = e->se[i] = NAN;
        if (f[i] && f[i]->ok) {
            e->ok[i] = 1;
            e->K[i] = f[i]->f.slope;
            e->se[i] = f[i]->f.se_slope;
            e->lo[i] = f[i]->lo;
            e->hi[i] = f[i]->hi;
        }
    }
    if (e->ok[2]) {
        struct sym_window w = {e->lo[2], e->hi[2], 0};
        struct fit_line fl;
        if (sym_fit_window(res->blocks, res->nb, -1, w, &fl) == 0) {
            e->ok0w = 1;
            e->K0w = fl.slope;
            e->K0w_se = fl.se_slope;
        }
    }
    rc = 0;
done:
    free(in.time);
    free(in.sym);
    free(in.w);
    free(res);
    return rc;
}

/* cmp_json.c: the comparison of two run directories as JSON (cmp_report.h), via jansson. */
#include "analysis/cmp_report.h"
#include "core/jstr.h"

#include <jansson.h>
#include <math.h>

static json_t *jnum(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}
static json_t *jval(struct rundir_val v)
{
    return v.have ? json_real(v.v) : json_null();
}

static json_t *row_json(const struct cmp_row *r)
{
    json_t *o = json_object();
    int both = r->have_a && r->have_b;
    json_object_set_new(o, "a", r->have_a ? jnum(r->a) : json_null());
    json_object_set_new(o, "b", r->have_b ? jnum(r->b) : json_null());
    json_object_set_new(o, "diff", both ? jnum(r->b - r->a) : json_null());
    json_object_set_new(o, "rel_diff", both ? jnum(cmp_rel(r->a, r->b)) : json_null());
    return o;
}

static json_t *first_json(const struct rundir *a, const struct rundir *b, long i)
{
    json_t *o = json_object();
    json_object_set_new(o, "index", i < 0 ? json_null() : json_integer(i + 1));
    for (int s = 0; s < 2; s++) {
        const struct rundir *r = s ? b : a;
        json_t *e = json_null();
        if (i >= 0 && i < r->nloss) {
            e = json_object();
            json_object_set_new(e, "time", json_real(r->loss[i].time));
            json_object_set_new(e, "flow", json_integer(r->loss[i].flow));
            json_object_set_new(e, "seqno", json_integer(r->loss[i].seqno));
        }
        json_object_set_new(o, s ? "b" : "a", e);
    }
    return o;
}

static json_t *invariants(const struct rundir *a, const struct rundir *b)
{
    json_t *an = json_object();
    for (int i = 0; i < RD_NANA; i++) {
        json_t *x = json_object();
        int both = a->ana[i].have && b->ana[i].have;
        json_object_set_new(x, "a", jval(a->ana[i]));
        json_object_set_new(x, "a_err", jval(a->ana_err[i]));
        json_object_set_new(x, "b", jval(b->ana[i]));
        json_object_set_new(x, "b_err", jval(b->ana_err[i]));
        json_object_set_new(x, "rel_diff",
                            both ? jnum(cmp_rel(a->ana[i].v, b->ana[i].v)) : json_null());
        json_object_set_new(an, rundir_ana_names[i], x);
    }
    return an;
}

int cmp_write_json(FILE *fp, const struct cmp_result *c)
{
    const struct rundir *a = c->a, *b = c->b;
    json_t *o = json_object(), *fl = json_array(), *w = json_object(), *jw = json_array();
    json_object_set_new(o, "a", tc_jstr(a->path));
    json_object_set_new(o, "b", tc_jstr(b->path));
    json_object_set_new(o, "losses_a", json_integer(a->nloss));
    json_object_set_new(o, "losses_b", json_integer(b->nloss));
    struct cmp_row rows[CMP_FLOW_ROWS];
    for (int k = 1; k <= c->nflows; k++) {
        json_t *f = json_object();
        json_object_set_new(f, "flow", json_integer(k));
        cmp_flow_rows(c, k, rows);
        for (int i = 0; i < CMP_FLOW_ROWS; i++)
            json_object_set_new(f, rows[i].name, row_json(&rows[i]));
        json_array_append_new(fl, f);
    }
    json_object_set_new(o, "flows", fl);
    json_object_set_new(w, "a", c->winner_a ? json_integer(c->winner_a) : json_null());
    json_object_set_new(w, "b", c->winner_b ? json_integer(c->winner_b) : json_null());
    json_object_set_new(w, "same", json_boolean(c->winner_a == c->winner_b && c->winner_a));
    json_object_set_new(o, "winner", w);
    json_object_set_new(o, "first_difference", first_json(a, b, c->first));
    json_object_set_new(o, "invariants", invariants(a, b));
    for (int n = 1; n <= CMP_MAX_WORD; n++) {
        json_t *x = json_object();
        json_object_set_new(x, "n", json_integer(n));
        json_object_set_new(x, "jsd_bits", jnum(c->jsd[n]));
        json_array_append_new(jw, x);
    }
    json_object_set_new(o, "word_jsd", jw);
    json_object_set_new(o, "poincare_energy_distance", jnum(c->energy));
    int rc = json_dumpf(o, fp, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    fprintf(fp, "\n");
    json_decref(o);
    return rc != 0 || ferror(fp) ? -1 : 0;
}

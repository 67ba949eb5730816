/* chaos_eng_model.c: the fluid+phase model as a chaos engine (chaos_engine.h). A clone is a
 * model_copy; an instant is one slot; loss events are recorded at the bottleneck. */
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos_engine.h"
#include "model/model.h"

struct eng_model {
    struct model m;
    struct chaos_rec *rec;
    int dir; /* the bottleneck's link direction, for the records */
};

static struct eng_model *M(const struct chaos_engine *e)
{
    return e->impl;
}

static void on_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    struct eng_model *em = ctx;
    chaos_rec_push(em->rec, t, flow, em->dir, seqno, w);
}

static void em_attach(struct chaos_engine *e, struct chaos_rec *r)
{
    struct eng_model *em = M(e);
    em->rec = r;
    em->m.hooks = (struct model_hooks){0};
    if (r) em->m.hooks = (struct model_hooks){.ctx = em, .loss = on_loss};
}

static int em_clone(struct chaos_engine *dst, const struct chaos_engine *src)
{
    struct eng_model *em = malloc(sizeof *em);
    if (!em) return -1;
    *em = *M(src);
    if (model_copy(&em->m, &M(src)->m) != 0) {
        free(em);
        return -1;
    }
    *dst = *src;
    dst->impl = em;
    em_attach(dst, NULL);
    return 0;
}

static void em_free(struct chaos_engine *e)
{
    if (e->impl) model_free(&M(e)->m);
    free(e->impl);
    e->impl = NULL;
}

static void em_perturb(struct chaos_engine *e, const double *dw)
{
    model_perturb(&M(e)->m, dw);
}

static int64_t slot_of(const struct model *m, tc_time t)
{
    if (t >= m->su.end_ns) return m->su.end;
    return t / m->su.tau_ns;
}

static int em_run(struct chaos_engine *e, tc_time until)
{
    struct model *m = &M(e)->m;
    model_run(m, slot_of(m, until));
    return m->n >= m->su.end;
}

static int em_next_loss(struct chaos_engine *e, const struct chaos_rec *r, tc_time until)
{
    struct model *m = &M(e)->m;
    size_t n0 = r->n;
    int64_t last = slot_of(m, until);
    while (m->n < m->su.end && m->n <= last) {
        model_run(m, m->n + 1);
        if (r->n > n0) return 0;
    }
    return 1;
}

static tc_time em_now(const struct chaos_engine *e)
{
    return M(e)->m.n * M(e)->m.su.tau_ns;
}

static void em_windows(const struct chaos_engine *e, double *w)
{
    model_windows(&M(e)->m, M(e)->m.n, w);
}

static int em_same(const struct chaos_engine *a, const struct chaos_engine *b)
{
    return model_same_state(&M(a)->m, &M(b)->m);
}

static uint64_t em_halvings(const struct chaos_engine *e, int f)
{
    const struct flow_stats *st = &M(e)->m.f[f].st;
    return st->fast_retransmits + st->timeouts;
}

static tc_time em_next_time(const struct chaos_engine *e)
{
    const struct model *m = &M(e)->m;
    return m->n >= m->su.end ? TC_NEVER : (m->n + 1) * m->su.tau_ns;
}

static const struct chaos_eng_ops model_ops = {
    "model",      em_clone, em_free,    em_attach, em_perturb,  em_run,
    em_next_loss, em_now,   em_windows, em_same,   em_halvings, em_next_time,
};

int chaos_eng_open_model(struct chaos_engine *e, const struct scenario *sc, char *err, size_t len)
{
    struct model_params p;
    struct model_setup su;
    char why[1024];
    if (model_params_parse(&p, sc, why, sizeof why) != 0) {
        snprintf(err, len, "%s", why);
        return -1;
    }
    if (model_setup(&su, sc, &p, why, sizeof why) != 0) {
        snprintf(err, len, "--model: %s", why);
        return -1;
    }
    struct eng_model *em = malloc(sizeof *em);
    int rc = em ? model_init(&em->m, &su, &p) : -1;
    model_setup_free(&su);
    if (rc != 0) {
        free(em);
        snprintf(err, len, "out of memory");
        return -2;
    }
    em->rec = NULL;
    em->dir = 2 * su.bn.link + su.bn.dir;
    *e = (struct chaos_engine){&model_ops, sc->nflows, em};
    return 0;
}

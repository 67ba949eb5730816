/* chaos_eng_sim.c: the packet simulator as a chaos engine (chaos_engine.h). */
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos_engine.h"
#include "core/state.h"

static struct sim *S(const struct chaos_engine *e)
{
    return e->impl;
}

static int es_clone(struct chaos_engine *dst, const struct chaos_engine *src)
{
    struct sim *s = malloc(sizeof *s);
    if (!s || sim_clone(s, S(src)) != 0) {
        free(s);
        return -1;
    }
    memset(&s->hooks, 0, sizeof s->hooks);
    *dst = *src;
    dst->impl = s;
    return 0;
}

static void es_free(struct chaos_engine *e)
{
    if (!e->impl) return;
    sim_free(S(e));
    free(e->impl);
    e->impl = NULL;
}

static void es_attach(struct chaos_engine *e, struct chaos_rec *r)
{
    if (r)
        chaos_rec_attach(r, S(e));
    else
        memset(&S(e)->hooks, 0, sizeof S(e)->hooks);
}

static void es_perturb(struct chaos_engine *e, const double *dw)
{
    chaos_perturb(S(e), dw);
}

static int es_run(struct chaos_engine *e, tc_time until)
{
    return sim_run(S(e), until);
}

static int es_next_loss(struct chaos_engine *e, const struct chaos_rec *r, tc_time until)
{
    return chaos_next_loss(S(e), r, until);
}

static tc_time es_now(const struct chaos_engine *e)
{
    return S(e)->now;
}

static void es_windows(const struct chaos_engine *e, double *w)
{
    for (int f = 0; f < e->nflows; f++)
        w[f] = sim_cwnd(S(e), f);
}

static int es_same(const struct chaos_engine *a, const struct chaos_engine *b)
{
    struct state_buf sa, sb;
    state_buf_init(&sa);
    state_buf_init(&sb);
    int same =
        state_serialize(S(a), &sa) == 0 && state_serialize(S(b), &sb) == 0 && state_equal(&sa, &sb);
    state_buf_free(&sa);
    state_buf_free(&sb);
    return same;
}

static uint64_t es_halvings(const struct chaos_engine *e, int f)
{
    return chaos_halvings(S(e), f);
}

static tc_time es_next_time(const struct chaos_engine *e)
{
    const struct event *top = sched_top(&S(e)->sched);
    return S(e)->stopped || !top ? TC_NEVER : top->time;
}

static const struct chaos_eng_ops sim_ops = {
    "packet",     es_clone, es_free,    es_attach, es_perturb,  es_run,
    es_next_loss, es_now,   es_windows, es_same,   es_halvings, es_next_time,
};

int chaos_eng_open_sim(struct chaos_engine *e, const struct scenario *sc)
{
    struct sim *s = malloc(sizeof *s);
    if (!s || sim_init(s, sc) != 0) {
        free(s);
        return -2;
    }
    *e = (struct chaos_engine){&sim_ops, sc->nflows, s};
    return 0;
}

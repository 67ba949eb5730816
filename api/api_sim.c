/* api_sim.c: simulations of the public API (include/tcpchaos.h): a chaos engine (packet or
 * model) with its loss record and the observers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos.h"
#include "api/api_impl.h"
#include "engine/sim.h"
#include "model/model.h"
#include "net/link.h"

/* The loss observer sees the record's new entries when the call that made them returns to
 * us, before it returns to the caller: the same order and values as during the run. */
static void report(tc_sim *s)
{
    if (!s->on_loss) {
        s->reported = s->rec.n;
        return;
    }
    for (; s->reported < s->rec.n; s->reported++) {
        size_t i = s->reported;
        s->on_loss(s->loss_ctx, tc_to_s(s->rec.t[i]), s->rec.flow[i] + 1, (long)s->rec.seqno[i],
                   s->rec.w + i * (size_t)s->rec.nflows);
    }
}

static void on_cwnd(void *ctx, const struct sim *sim, int f)
{
    tc_sim *s = ctx; /* hooks.ctx is &s->rec, the first member */
    if (s->on_cwnd) s->on_cwnd(s->cwnd_ctx, tc_to_s(sim->now), f + 1, sim_cwnd(sim, f));
}

static void attach(tc_sim *s)
{
    s->e.ops->attach(&s->e, &s->rec);
    if (s->engine == TC_PACKET) {
        struct sim *sim = s->e.impl;
        sim->hooks.cwnd = s->on_cwnd ? on_cwnd : NULL;
    }
}

tc_sim *tc_sim_new(const tc_scenario *sc, int engine, tc_error *err)
{
    if (!sc || (engine != TC_PACKET && engine != TC_MODEL))
        return api_fail(err, TC_EINPUT, "no scenario, or an unknown engine %d", engine), NULL;
    tc_sim *s = calloc(1, sizeof *s);
    if (!s || !(s->scen = api_scen_new(&sc->sc))) {
        free(s);
        return api_fail(err, TC_ENOMEM, "out of memory"), NULL;
    }
    s->engine = engine;
    char why[1200];
    int rc = chaos_eng_open(&s->e, &s->scen->sc, engine == TC_MODEL, why, sizeof why);
    if (rc != 0) {
        api_scen_put(s->scen);
        free(s);
        api_fail(err, rc == -1 ? TC_EINPUT : TC_ENOMEM, "%s: %s", sc->sc.name, why);
        return NULL;
    }
    chaos_rec_init(&s->rec, sc->sc.nflows);
    attach(s);
    api_ok(err);
    return s;
}

tc_sim *tc_sim_clone(const tc_sim *src, tc_error *err)
{
    tc_sim *s = calloc(1, sizeof *s);
    if (!s) return api_fail(err, TC_ENOMEM, "out of memory"), NULL;
    if (src->e.ops->clone(&s->e, &src->e) != 0) {
        free(s);
        return api_fail(err, TC_ENOMEM, "out of memory"), NULL;
    }
    if (chaos_rec_copy(&s->rec, &src->rec) != 0) {
        s->e.ops->free(&s->e);
        free(s);
        return api_fail(err, TC_ENOMEM, "out of memory"), NULL;
    }
    s->scen = src->scen; /* the clone's struct sim points to the same scenario */
    atomic_fetch_add(&s->scen->refs, 1);
    s->engine = src->engine;
    s->reported = s->rec.n;
    attach(s);
    api_ok(err);
    return s;
}

void tc_sim_free(tc_sim *s)
{
    if (!s) return;
    s->e.ops->free(&s->e);
    chaos_rec_free(&s->rec);
    api_scen_put(s->scen);
    free(s);
}

static tc_time ticks(double t)
{
    if (!(t < 9.2e9)) return TC_NEVER; /* +inf, NaN and beyond int64 ns: to the end */
    return t <= 0 ? 0 : (tc_time)llround(t * 1e9);
}

int tc_sim_run(tc_sim *s, double until)
{
    int ended = s->e.ops->run(&s->e, ticks(until));
    report(s);
    return ended || s->e.ops->next_time(&s->e) == TC_NEVER;
}

int tc_sim_step(tc_sim *s)
{
    tc_time t = s->e.ops->next_time(&s->e);
    if (t == TC_NEVER) return 1;
    int ended = s->e.ops->run(&s->e, t);
    report(s);
    return ended || s->e.ops->next_time(&s->e) == TC_NEVER;
}

int tc_sim_next_loss(tc_sim *s)
{
    int ended = s->e.ops->next_loss(&s->e, &s->rec, TC_NEVER);
    report(s);
    return ended;
}

double tc_sim_now(const tc_sim *s)
{
    return tc_to_s(s->e.ops->now(&s->e));
}

int tc_sim_engine(const tc_sim *s)
{
    return s->engine;
}

int tc_sim_nflows(const tc_sim *s)
{
    return s->e.nflows;
}

void tc_sim_windows(const tc_sim *s, double *w)
{
    s->e.ops->windows(&s->e, w);
}

int tc_sim_queue(const tc_sim *s, int d, int *waiting, int *limit)
{
    const struct scenario *sc = &s->scen->sc;
    if (d < 0 || d >= 2 * sc->nlinks) return TC_EINPUT;
    if (s->engine == TC_PACKET) {
        const struct sim *sim = s->e.impl;
        if (waiting) *waiting = link_waiting(&sim->dirs[d]);
        if (limit) *limit = sim->dirs[d].limit;
        return TC_OK;
    }
    struct sc_bottleneck b;
    char why[256];
    if (scenario_bottleneck(sc, &b, why, sizeof why) != 0 || d != 2 * b.link + b.dir)
        return TC_EUNSUPPORTED;
    const struct model *m = s->e.impl; /* struct eng_model starts with its struct model */
    if (waiting) *waiting = (int)m->qlen;
    if (limit) *limit = b.B;
    return TC_OK;
}

int tc_sim_perturb(tc_sim *s, const double *dw)
{
    for (int f = 0; f < s->e.nflows; f++)
        if (!isfinite(dw[f])) return TC_EINPUT;
    s->e.ops->perturb(&s->e, dw);
    return TC_OK;
}

int tc_sim_perturb_flow(tc_sim *s, int flow, double dw)
{
    if (flow < 1 || flow > s->e.nflows || !isfinite(dw)) return TC_EINPUT;
    double *v = calloc((size_t)s->e.nflows, sizeof *v);
    if (!v) return TC_ENOMEM;
    v[flow - 1] = dw;
    s->e.ops->perturb(&s->e, v);
    free(v);
    return TC_OK;
}

size_t tc_sim_nlosses(const tc_sim *s)
{
    return s->rec.n;
}

int tc_sim_losses(const tc_sim *s, size_t from, size_t n, double *time, int *flow, long *seqno,
                  double *w)
{
    const struct chaos_rec *r = &s->rec;
    if (from > r->n || n > r->n - from) return TC_EINPUT;
    size_t N = (size_t)r->nflows;
    for (size_t i = 0; i < n; i++) {
        if (time) time[i] = tc_to_s(r->t[from + i]);
        if (flow) flow[i] = r->flow[from + i] + 1;
        if (seqno) seqno[i] = r->seqno[from + i];
    }
    if (w && n) memcpy(w, r->w + from * N, n * N * sizeof *w);
    return r->oom ? TC_ENOMEM : TC_OK;
}

int tc_sim_on_loss(tc_sim *s, tc_loss_fn fn, void *ctx)
{
    s->on_loss = fn;
    s->loss_ctx = ctx;
    s->reported = s->rec.n;
    return TC_OK;
}

int tc_sim_on_cwnd(tc_sim *s, tc_cwnd_fn fn, void *ctx)
{
    if (s->engine != TC_PACKET) return fn ? TC_EUNSUPPORTED : TC_OK;
    s->on_cwnd = fn;
    s->cwnd_ctx = ctx;
    attach(s);
    return TC_OK;
}

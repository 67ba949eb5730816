/* sim.c (engine): building a simulation from a scenario, the event loop, cloning. */
#include "engine/sim.h"

#include <stdlib.h>
#include <string.h>

#include "core/rng.h"
#include "core/rng_lcg.h"
#include "net/node.h"
#include "net/queue.h"
#include "tcp/agents.h"
#include "tcp/sink.h"
#include "tcp/tcp.h"

static int64_t gcd64(int64_t a, int64_t b)
{
    while (b) {
        int64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* The latest time, s, any event of the run can be computed for: the end, plus the longest of
 * one RTO, one full queue's drain and delay, one sample interval (each bounded at parse time by
 * the time limit, core/time.h). Every exact time in ticks stays below horizon * div. */
static double horizon_s(const struct scenario *sc)
{
    double ahead = 20; /* rtt_timeout's floor: 2 * tcpTick_ <= 20 s */
    for (int f = 0; f < sc->nflows; f++)
        if (sc->flows[f].tcp.maxrto_ > ahead) ahead = sc->flows[f].tcp.maxrto_;
    for (int l = 0; l < sc->nlinks; l++)
        for (int d = 0; d < 2; d++) {
            double q = (sc->links[l].limit[d] + 1.0) * 8 * 131070 / sc->links[l].rate_bps[d] +
                       tc_to_s(sc->links[l].delay[d]);
            if (q > ahead) ahead = q;
        }
    if (tc_to_s(sc->cwnd_dt) > ahead) ahead = tc_to_s(sc->cwnd_dt);
    return tc_to_s(sc->duration) + ahead;
}

/* Ticks per ns that make every packet's serialisation time a whole number of ticks: a packet of
 * b bytes takes 8e9*b/rate ns, so rate/gcd(rate, 8e9) ticks per ns suffice for every b. 1 for
 * the usual rates (1, 10, 100 Mb/s...). Time then stays exact: no rounding ever accumulates.
 * If the scenario's rates need more than 2^20 ticks per ns, or the run would not fit in int64
 * ticks, fall back to 1 (serialisation times rounded to the nearest ns; docs/ns2-compatibility.md).
 */
static int64_t ticks_per_ns(const struct scenario *sc)
{
    int64_t div = 1;
    for (int l = 0; l < sc->nlinks; l++)
        for (int d = 0; d < 2; d++) {
            int64_t r = sc->links[l].rate_bps[d];
            int64_t need = r / gcd64(r, 8000000000LL);
            div = div / gcd64(div, need) * need;
            if (div > (1 << 20)) return 1;
        }
    if ((double)div * horizon_s(sc) * 1e9 > 4e18) return 1;
    return div;
}

/* The agent types of a flow (tcp/agents.c): its sender's and its receiver's ns-2 classes. */
static const struct agent_type *flow_agent(const struct sc_flow *fl, int role)
{
    return agent_type_find(
        role == AGENT_SENDER ? tcp_type_class(fl->tcp.type) : sink_type_class(fl->sink.type), role);
}

static int agent_new(struct sim *s, int f, int role, double boot)
{
    const struct agent_type *ty = flow_agent(&s->sc->flows[f], role);
    struct agent *a = &s->agents[agent_of(f, role)];
    if (!ty) return -1;
    a->ops = ty->ops;
    if (!(a->st = calloc(1, ty->ops->size))) return -1;
    return ty->init(s, a->st, f, &s->sc->flows[f], boot, ty->arg);
}

int sim_init(struct sim *s, const struct scenario *sc)
{
    memset(s, 0, sizeof *s);
    s->sc = sc;
    s->end = sc->duration;
    s->ndirs = 2 * sc->nlinks;
    s->nflows = sc->nflows;
    if (sched_init(&s->sched) || pool_init(&s->pool, 1024)) goto oom;
    if (!(s->route = calloc(1, sizeof *s->route)) || route_compute(s->route, sc)) goto oom;
    s->sched.div = ticks_per_ns(sc);
    s->dirs = calloc((size_t)s->ndirs, sizeof *s->dirs);
    s->pend = calloc((size_t)s->ndirs + 1, sizeof *s->pend);
    s->agents = calloc((size_t)s->nflows * 2, sizeof *s->agents);
    s->flow_drops = calloc((size_t)s->nflows, sizeof *s->flow_drops);
    if (!s->dirs || !s->agents || !s->flow_drops || !s->pend) goto oom;
    for (int l = 0; l < sc->nlinks; l++) {
        const struct sc_link *lk = &sc->links[l];
        for (int dir = 0; dir < 2; dir++) {
            struct linkdir *ld = &s->dirs[2 * l + dir];
            if (link_init(ld, dir ? lk->b : lk->a, dir ? lk->a : lk->b, lk->rate_bps[dir],
                          lk->delay[dir], lk->limit[dir], &lk->queue[dir]))
                goto oom;
            s->rng_live |= queue_conf_ops(&lk->queue[dir])->random;
            if ((ld->ev = sched_event(&s->sched, EV_DELIVER, 2 * l + dir)) < 0) goto oom;
        }
    }
    /* boot_time_ unset (< 0): what ns-2.35 draws from its default RNG for each agent */
    double *ticks = malloc(sizeof *ticks * (size_t)(2 * sc->nflows));
    if (!ticks) goto oom;
    double *drawn = ticks + sc->nflows;
    for (int f = 0; f < sc->nflows; f++)
        ticks[f] = sc->flows[f].tcp.tcpTick_;
    /* (ns-2.1b5 drew them from its LCG16807 generator instead: core/rng_lcg.h) */
    int rc = sc->rng == RNG_LCG16807
                 ? rng_lcg_boot_times_seeded((uint32_t)sc->seed, sc->nflows, ticks, drawn)
                 : rng_ns2_boot_times_seeded((uint32_t)sc->seed, sc->nflows, ticks, drawn);
    /* the same stream, past those draws: two per agent (creation, `$ns run`) */
    if (rc == 0) rc = rng_seed_ns2(&s->rng, (uint32_t)sc->seed);
    for (int k = 0; k < 2 * sc->nflows && rc == 0; k++)
        (void)rng_u01(&s->rng);
    for (int f = 0; f < sc->nflows && rc == 0; f++) {
        const struct sc_flow *fl = &sc->flows[f];
        double boot = fl->tcp.boot_time_ >= 0 ? fl->tcp.boot_time_ : drawn[f];
        int ev_start, ev_stop;
        if (agent_new(s, f, AGENT_SENDER, boot) || agent_new(s, f, AGENT_RECEIVER, 0) ||
            (ev_start = sched_event(&s->sched, EV_START, agent_of(f, AGENT_SENDER))) < 0 ||
            (ev_stop = sched_event(&s->sched, EV_STOP, agent_of(f, AGENT_SENDER))) < 0) {
            rc = -1;
            break;
        }
        /* The FTP starts and stops, all "scheduled" at time 0 before anything else, as the
         * $ns at ... lines of an ns-2 script are. */
        sched_at(&s->sched, ev_start, fl->start, tc_to_s(fl->start), 0);
        if (fl->stop >= 0) sched_at(&s->sched, ev_stop, fl->stop, tc_to_s(fl->stop), 0);
    }
    free(ticks);
    if (rc != 0) goto oom;
    if ((s->ev_end = sched_event(&s->sched, EV_END, 0)) < 0 ||
        (s->ev_sample = sched_event(&s->sched, EV_SAMPLE, 0)) < 0)
        goto oom;
    sched_at(&s->sched, s->ev_end, sc->duration, tc_to_s(sc->duration), 0);
    return 0;
oom:
    sim_free(s);
    return -1;
}

static void agents_free(struct agent *ag, int n)
{
    if (!ag) return;
    for (int i = 0; i < n; i++)
        if (ag[i].st) {
            ag[i].ops->free(ag[i].st);
            free(ag[i].st);
        }
    free(ag);
}

void sim_free(struct sim *s)
{
    if (s->dirs)
        for (int d = 0; d < s->ndirs; d++)
            link_free(&s->dirs[d]);
    agents_free(s->agents, 2 * s->nflows);
    free(s->dirs);
    free(s->pend);
    free(s->flow_drops);
    if (s->route) route_free(s->route);
    free(s->route);
    pool_free(&s->pool);
    sched_free(&s->sched);
    memset(s, 0, sizeof *s);
}

static int agents_clone(struct sim *d, const struct sim *src)
{
    int n = 2 * src->nflows;
    if (!(d->agents = calloc((size_t)n, sizeof *d->agents))) return -1;
    for (int i = 0; i < n; i++) {
        const struct agent *a = &src->agents[i];
        d->agents[i].ops = a->ops;
        if (!(d->agents[i].st = malloc(a->ops->size))) return -1;
        if (a->ops->clone(d->agents[i].st, a->st) != 0) {
            free(d->agents[i].st);
            d->agents[i].st = NULL;
            return -1;
        }
    }
    return 0;
}

int sim_clone(struct sim *d, const struct sim *src)
{
    *d = *src;
    d->dirs = calloc((size_t)src->ndirs, sizeof *d->dirs);
    d->pend = malloc(sizeof *d->pend * (size_t)(src->ndirs + 1));
    d->flow_drops = malloc(sizeof *d->flow_drops * (size_t)(src->nflows + 1));
    d->route = calloc(1, sizeof *d->route);
    d->agents = NULL;
    d->sched.ev = NULL;
    d->sched.heap = NULL;
    d->pool.pk = NULL;
    int bad = !d->dirs || !d->route || !d->pend || !d->flow_drops;
    if (!bad) bad = route_clone(d->route, src->route);
    if (!bad) {
        memcpy(d->pend, src->pend, sizeof *d->pend * (size_t)src->npend);
        memcpy(d->flow_drops, src->flow_drops, sizeof *d->flow_drops * (size_t)src->nflows);
        bad = sched_clone(&d->sched, &src->sched) || pool_clone(&d->pool, &src->pool);
        for (int i = 0; i < src->ndirs && !bad; i++)
            bad = link_clone(&d->dirs[i], &src->dirs[i]);
        if (!bad) bad = agents_clone(d, src);
    }
    if (bad) {
        sim_free(d);
        return -1;
    }
    return 0;
}

void sim_flow_stats(const struct sim *s, int f, struct agent_stats *st)
{
    memset(st, 0, sizeof *st);
    for (int role = 0; role < 2; role++) {
        const struct agent *a = &s->agents[agent_of(f, role)];
        if (a->ops->stats) a->ops->stats(s, a->st, st);
    }
}

void sim_sample_every(struct sim *s, tc_time dt)
{
    s->sample_dt = dt;
    sched_at(&s->sched, s->ev_sample, s->now, tc_to_s(s->now), s->now);
}

/* Packet pkt arrived over a link at node n: forwarded (net/node.h), or handed to its agent
 * through the agent's table. The two agent types of the paper's runs are called directly when
 * they are the ones in the table (as Linux's INDIRECT_CALL_2): the same function, a direct
 * call the compiler can inline on the per-packet path; any other type takes the table. */
static inline void arrive(struct sim *s, int n, int32_t pkt, int dst, int32_t size)
{
    if (dst != n) { /* forwarded by the node's route (net/node.h), the packet left unread */
        link_forward(s, route_next(s->route, n, dst), pkt, dst, size);
        return;
    }
    const struct packet *p = &s->pool.pk[pkt];
    const struct agent *a =
        &s->agents[agent_of(p->flow, p->type == PKT_DATA ? AGENT_RECEIVER : AGENT_SENDER)];
    if (a->ops == &tcp_sink_agent)
        sink_recv(s, a->st, pkt);
    else if (a->ops == &tcp_reno_agent)
        tcp_reno_recv(s, a->st, pkt);
    else
        a->ops->recv(s, a->st, pkt);
}

static void dispatch(struct sim *s, int kind, int owner, int id)
{
    switch (kind) {
    case EV_DELIVER: {
        int dst;
        int32_t size;
        int32_t pkt = link_deliver(s, owner, &dst, &size);
        arrive(s, s->dirs[owner].to, pkt, dst, size);
        break;
    }
    case EV_TIMER: {
        const struct agent *a = &s->agents[owner];
        a->ops->timer(s, a->st, id);
        break;
    }
    case EV_START: {
        const struct agent *a = &s->agents[owner];
        if (a->ops->start) a->ops->start(s, a->st);
        break;
    }
    case EV_STOP: {
        const struct agent *a = &s->agents[owner];
        if (a->ops->stop) a->ops->stop(s, a->st);
        break;
    }
    case EV_SAMPLE: {
        if (s->hooks.sample) s->hooks.sample(s->hooks.ctx, s);
        tc_time next = tc_time_add(s->now, s->sample_dt);
        sched_at(&s->sched, s->ev_sample, next, tc_to_s(next), s->now);
        break;
    }
    case EV_END:
        s->stopped = 1;
        break;
    }
}

int sim_run(struct sim *s, tc_time until)
{
    if (until > s->end) until = s->end; /* nothing runs after the end */
    const int64_t div = s->sched.div;
    const int64_t last = (until + 1) * div - 1; /* the last tick at or before until */
    while (!s->stopped) {
        /* The next event (the heap's root) with its exact time in ticks, if not after until */
        int id = s->sched.n ? (int)s->sched.heap[0].id : -1;
        int64_t ticks = id >= 0 ? s->sched.heap[0].ticks : 0;
        if (ticks > last) id = -1;
        const struct event *e = id >= 0 ? &s->sched.ev[id] : NULL;
        if (s->npend) {
            /* ns-2's intr_ of the direction with the earliest line-free instant (s->pend is a
             * heap by key, net/link.c), in its place among the events (core/order.h); on a
             * full tie it comes second: ns-2 schedules it right after the same packet's
             * delivery */
            int d = s->pend[0];
            const struct ev_key *k = &s->dirs[d].free_key;
            int first = !e ? k->ticks <= last
                        : k->ticks != ticks
                            ? k->ticks < ticks
                            : ev_tie_before(k->clk, k->stamp, k->seq, e->clk, e->stamp, e->seq);
            if (first) {
                s->now = div == 1 ? k->ticks : k->ticks / div;
                s->now_sub = (int32_t)(k->ticks - s->now * div);
                s->now_clk = k->clk;
                s->cur_stamp = k->stamp;
                s->cur_seq = k->seq;
                s->events++;
                link_free_line(s, d); /* (it moves or removes the key) */
                continue;
            }
        }
        if (!e) break;
        sched_next(&s->sched);                /* id: the root */
        int kind = e->kind, owner = e->owner; /* the handler may re-arm it */
        s->now = e->time;
        s->now_sub = e->sub;
        s->now_clk = s->int_clock ? sim_ticks_clk(s, ticks) : e->clk;
        s->cur_stamp = e->stamp;
        s->cur_seq = e->seq;
        s->events++;
        dispatch(s, kind, owner, id);
        sched_done(&s->sched);
    }
    /* (a line-free instant at the end time itself was run above: until is inclusive) */
    if (!s->stopped && until > s->now) {
        s->now = until < s->end ? until : s->end;
        s->now_sub = 0;
        s->now_clk = tc_to_s(s->now);
    }
    return s->stopped != 0;
}

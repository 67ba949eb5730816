/* sim.c: building a simulation from a scenario, the event loop, packet forwarding, cloning. */
#include "core/sim.h"

#include <stdlib.h>
#include <string.h>

#include "core/rng.h"

int32_t sim_new_packet(struct sim *s)
{
    int32_t i = pool_get(&s->pool);
    if (i < 0) {
        s->stopped = -1; /* out of memory: end the run, reported by the caller */
        return -1;
    }
    struct packet *p = &s->pool.pk[i];
    p->flags = 0;
    p->uid = s->uid++; /* every other field is set by the sender */
    return i;
}

void sim_send(struct sim *s, int node, int32_t pkt)
{
    sim_node_recv(s, node, pkt);
}

void sim_node_recv(struct sim *s, int n, int32_t pkt)
{
    const struct packet *p = &s->pool.pk[pkt];
    if (p->dst == n) {
        if (p->type == PKT_DATA)
            sink_recv(s, &s->sink[p->flow], pkt);
        else
            tcp_recv(s, &s->tcp[p->flow], pkt);
        return;
    }
    int d = route_next(&s->route, n, p->dst);
    link_accept(s, d, pkt);
}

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

int sim_init(struct sim *s, const struct scenario *sc)
{
    memset(s, 0, sizeof *s);
    s->sc = sc;
    s->ndirs = 2 * sc->nlinks;
    s->nflows = sc->nflows;
    if (sched_init(&s->sched) || pool_init(&s->pool, 1024) || route_compute(&s->route, sc))
        goto oom;
    s->sched.div = ticks_per_ns(sc);
    s->dirs = calloc((size_t)s->ndirs, sizeof *s->dirs);
    s->pend = calloc((size_t)s->ndirs + 1, sizeof *s->pend);
    s->tcp = calloc((size_t)s->nflows, sizeof *s->tcp);
    s->sink = calloc((size_t)s->nflows, sizeof *s->sink);
    if (!s->dirs || !s->tcp || !s->sink || !s->pend) goto oom;
    for (int l = 0; l < sc->nlinks; l++) {
        const struct sc_link *lk = &sc->links[l];
        for (int dir = 0; dir < 2; dir++) {
            struct linkdir *ld = &s->dirs[2 * l + dir];
            if (link_init(ld, dir ? lk->b : lk->a, dir ? lk->a : lk->b, lk->rate_bps[dir],
                          lk->delay[dir], lk->limit[dir]))
                goto oom;
            if ((ld->ev = sched_event(&s->sched, EV_DELIVER, 2 * l + dir)) < 0) goto oom;
        }
    }
    /* boot_time_ unset (< 0): what ns-2.35 draws from its default RNG for each agent */
    double ticks[SC_MAX_FLOWS], drawn[SC_MAX_FLOWS];
    for (int f = 0; f < sc->nflows; f++)
        ticks[f] = sc->flows[f].tcp.tcpTick_;
    if (rng_ns2_boot_times_seeded((uint32_t)sc->seed, sc->nflows, ticks, drawn) != 0) goto oom;
    for (int f = 0; f < sc->nflows; f++) {
        const struct sc_flow *fl = &sc->flows[f];
        double boot = fl->tcp.boot_time_ >= 0 ? fl->tcp.boot_time_ : drawn[f];
        struct tcp *t = &s->tcp[f];
        tcp_init(t, f, fl->src, fl->dst, &fl->tcp, boot);
        if (sink_init(&s->sink[f], f, fl->dst, fl->src, fl->sink_packetSize_)) goto oom;
        if ((t->ev_rtx = sched_event(&s->sched, EV_RTX, f)) < 0 ||
            (t->ev_start = sched_event(&s->sched, EV_START, f)) < 0 ||
            (t->ev_stop = sched_event(&s->sched, EV_STOP, f)) < 0)
            goto oom;
    }
    /* Initial windows, then the FTP starts in flow order, all "scheduled" at time 0 before
     * anything else, as the $ns at ... lines of an ns-2 script are. */
    for (int f = 0; f < sc->nflows; f++)
        s->tcp[f].cc->init(s, &s->tcp[f]);
    for (int f = 0; f < sc->nflows; f++) {
        sched_at(&s->sched, s->tcp[f].ev_start, sc->flows[f].start, tc_to_s(sc->flows[f].start), 0);
        if (sc->flows[f].stop >= 0)
            sched_at(&s->sched, s->tcp[f].ev_stop, sc->flows[f].stop, tc_to_s(sc->flows[f].stop),
                     0);
    }
    if ((s->ev_end = sched_event(&s->sched, EV_END, 0)) < 0 ||
        (s->ev_sample = sched_event(&s->sched, EV_SAMPLE, 0)) < 0)
        goto oom;
    sched_at(&s->sched, s->ev_end, sc->duration, tc_to_s(sc->duration), 0);
    return 0;
oom:
    sim_free(s);
    return -1;
}

void sim_free(struct sim *s)
{
    if (s->dirs)
        for (int d = 0; d < s->ndirs; d++)
            link_free(&s->dirs[d]);
    if (s->sink)
        for (int f = 0; f < s->nflows; f++)
            sink_free(&s->sink[f]);
    free(s->dirs);
    free(s->pend);
    free(s->tcp);
    free(s->sink);
    route_free(&s->route);
    pool_free(&s->pool);
    sched_free(&s->sched);
    memset(s, 0, sizeof *s);
}

int sim_clone(struct sim *d, const struct sim *src)
{
    *d = *src;
    d->dirs = calloc((size_t)src->ndirs, sizeof *d->dirs);
    d->pend = malloc(sizeof *d->pend * (size_t)(src->ndirs + 1));
    d->tcp = malloc(sizeof *d->tcp * (size_t)src->nflows);
    d->sink = calloc((size_t)src->nflows, sizeof *d->sink);
    d->route.next = malloc(sizeof *d->route.next * (size_t)(src->route.n * src->route.n + 1));
    d->sched.ev = NULL;
    d->sched.heap = NULL;
    d->pool.pk = NULL;
    int bad = !d->dirs || !d->tcp || !d->sink || !d->route.next || !d->pend;
    if (!bad) {
        memcpy(d->pend, src->pend, sizeof *d->pend * (size_t)src->npend);
        memcpy(d->route.next, src->route.next,
               sizeof *d->route.next * (size_t)(src->route.n * src->route.n));
        memcpy(d->tcp, src->tcp, sizeof *d->tcp * (size_t)src->nflows);
        bad = sched_clone(&d->sched, &src->sched) || pool_clone(&d->pool, &src->pool);
        for (int i = 0; i < src->ndirs && !bad; i++)
            bad = link_clone(&d->dirs[i], &src->dirs[i]);
        for (int f = 0; f < src->nflows && !bad; f++)
            bad = sink_clone(&d->sink[f], &src->sink[f]);
    }
    if (bad) {
        sim_free(d);
        return -1;
    }
    return 0;
}

void sim_sample_every(struct sim *s, tc_time dt)
{
    s->sample_dt = dt;
    sched_at(&s->sched, s->ev_sample, s->now, tc_to_s(s->now), s->now);
}

static void dispatch(struct sim *s, const struct event *e)
{
    switch (e->kind) {
    case EV_DELIVER:
        link_deliver(s, e->owner);
        break;
    case EV_RTX:
        tcp_rtx_fired(s, &s->tcp[e->owner]);
        break;
    case EV_START:
        tcp_start(s, &s->tcp[e->owner]);
        break;
    case EV_STOP:
        tcp_stop(s, &s->tcp[e->owner]);
        break;
    case EV_SAMPLE:
        if (s->hooks.sample) s->hooks.sample(s->hooks.ctx, s);
        {
            tc_time next = tc_time_add(s->now, s->sample_dt);
            sched_at(&s->sched, s->ev_sample, next, tc_to_s(next), s->now);
        }
        break;
    case EV_END:
        s->stopped = 1;
        break;
    }
}

/* a < b for a line-free key and an event (core/order.h); on a full tie the line-free comes
 * second (ns-2 schedules it right after the same packet's delivery) */
static int free_before_event(const struct sim *s, const struct ev_key *a, const struct event *b)
{
    struct ev_key bk = sched_key(&s->sched, b);
    return ev_before(a, &bk);
}

/* The earliest pending line-free instant that comes before event `next` (or, with no next,
 * at or before `until`): its direction, or -1. There are rarely more than one or two. */
static int next_free(const struct sim *s, const struct event *next, tc_time until, struct ev_key *k)
{
    int best = -1;
    for (int i = 0; i < s->npend; i++) {
        const struct ev_key *c = &s->dirs[s->pend[i]].free_key;
        if (best < 0 || ev_before(c, k)) {
            best = s->pend[i];
            *k = *c;
        }
    }
    if (best < 0) return -1;
    if (next ? !free_before_event(s, k, next) : k->ticks > (until + 1) * s->sched.div - 1)
        return -1;
    return best;
}

int sim_run(struct sim *s, tc_time until)
{
    if (until > s->sc->duration) until = s->sc->duration; /* nothing runs after the end */
    while (!s->stopped) {
        const struct event *top = sched_top(&s->sched);
        if (top && top->time > until) top = NULL;
        struct ev_key k;
        int d = next_free(s, top, until, &k);
        if (d >= 0) { /* ns-2's intr_ of direction d, in its place among the events */
            s->now = k.ticks / s->sched.div;
            s->now_sub = (int32_t)(k.ticks - s->now * s->sched.div);
            s->now_clk = k.clk;
            s->cur_stamp = k.stamp;
            s->cur_seq = k.seq;
            s->events++;
            link_free_line(s, d);
            continue;
        }
        if (!top) break;
        int id = sched_next(&s->sched);
        struct event e = s->sched.ev[id]; /* a copy: the handler may re-arm it */
        s->now = e.time;
        s->now_sub = e.sub;
        s->now_clk = s->int_clock ? sim_ticks_clk(s, e.time * s->sched.div + e.sub) : e.clk;
        s->cur_stamp = e.stamp;
        s->cur_seq = e.seq;
        s->events++;
        dispatch(s, &e);
        sched_done(&s->sched);
    }
    /* (a line-free instant at the end time itself was run above: until is inclusive) */
    if (!s->stopped && until > s->now) {
        s->now = until < s->sc->duration ? until : s->sc->duration;
        s->now_sub = 0;
        s->now_clk = tc_to_s(s->now);
    }
    return s->stopped != 0;
}

/* red.c: ns-2.35's Queue/RED (queue/red.cc, REDQueue), decision for decision and draw for draw.
 *
 * What ns-2 does, and where it shows here:
 * - Parameters are fixed at `$ns run` (REDQueue::reset with link_ set by `$q link`, which
 *   Simulator::simplex-link calls): ptc_ = bandwidth / (8 mean_pktsize_); q_weight_ 0, -1, -2
 *   and thresh_/maxthresh_ 0 ask for the automatic settings (initialize_params); red_init.
 * - Every arrival runs the average (an EWMA over the packets or bytes waiting, the one on the
 *   line not counted); one arriving to an idle queue first decays it as if
 *   int(ptc * (now - idletime_)) packets of an empty queue had arrived. ns-2's idle_ is 1 exactly
 *   while the line is free (deque() finding nothing at the line-free event sets it and
 *   idletime_ to that instant), so the idle time is the end of the last packet's serialisation.
 * - Drops: forced when the queue is full (qlen >= limit_, in bytes limit_ * mean_pktsize_) or,
 *   unless use_mark_p_, when the average passes maxthresh_ (2 maxthresh_ with gentle_);
 *   otherwise an early drop with the count-spaced probability, one Random::uniform() draw from
 *   ns-2's default RNG per decision (struct sim's rng: shared by every RED queue, after the TCP
 *   agents' boot_time_ draws). The victim is always the arrival (drop_tail_; drop_front_ and
 *   drop_rand_ are refused), so the link's FIFO ring holds RED as it holds DropTail.
 * Not modelled, refused with the reason: setbit_ (ECN marks: no agent here reacts to them),
 * adaptive_ and feng_adaptive_ (Adaptive RED), cautious_, summarystats_. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/rng.h"
#include "core/sim.h"
#include "core/state.h"
#include "net/link.h"
#include "net/queue.h"

struct red {
    /* fixed at reset */
    double ptc, q_w, th_min, th_max, v_a, v_b, v_c, v_d, cur_max_p;
    int mean_pktsize, bytes, qib, wait, gentle, use_mark_p, ns1_compat, qlim;
    /* dynamic (ns-2's edv_ and idletime_) */
    double v_ave;
    int count, count_bytes, old;
    int64_t qbytes;     /* bytes waiting: q_->byteLength() */
    int64_t idle_ticks; /* end of the last dequeued packet's serialisation (0 before any) */
    double idletime;    /* the same instant in ns-2's clock: idletime_ when the line is free */
};

#define RP(n, t)                                                                                   \
    {                                                                                              \
#n, t, offsetof(struct queue_conf, red) + offsetof(struct red_params, n)                   \
    }
static const struct queue_param red_params_table[] = {
    RP(bytes_, QP_BOOL),        RP(queue_in_bytes_, QP_BOOL),
    RP(thresh_, QP_DBL),        RP(maxthresh_, QP_DBL),
    RP(mean_pktsize_, QP_INT),  RP(idle_pktsize_, QP_INT),
    RP(q_weight_, QP_DBL),      RP(wait_, QP_BOOL),
    RP(linterm_, QP_DBL),       RP(mark_p_, QP_DBL),
    RP(use_mark_p_, QP_BOOL),   RP(setbit_, QP_BOOL),
    RP(gentle_, QP_BOOL),       RP(drop_tail_, QP_BOOL),
    RP(drop_front_, QP_BOOL),   RP(drop_rand_, QP_BOOL),
    RP(ns1_compat_, QP_BOOL),   RP(summarystats_, QP_BOOL),
    RP(adaptive_, QP_INT),      RP(cautious_, QP_INT),
    RP(feng_adaptive_, QP_INT), RP(alpha_, QP_DBL),
    RP(beta_, QP_DBL),          RP(interval_, QP_DBL),
    RP(targetdelay_, QP_DBL),   RP(top_, QP_DBL),
    RP(bottom_, QP_DBL),
};
/* bound or set by ns-2.35 but without effect there, or state rather than parameters */
static const char *const red_refused[] = {
    "thresh_queue_", "maxthresh_queue_", "doubleq_", "dqthresh_",
    "ave_",          "prob1_",           "curq_",    "cur_max_p_",
};

/* ns-2.35 tcl/lib/ns-default.tcl, as `ns` prints them (Queue/RED set ...) */
static void red_defaults(struct queue_conf *c)
{
    struct red_params *p = &c->red;
    p->bytes_ = 1, p->queue_in_bytes_ = 1, p->thresh_ = 0, p->maxthresh_ = 0;
    p->mean_pktsize_ = 500, p->idle_pktsize_ = 100, p->q_weight_ = -1, p->wait_ = 1;
    p->linterm_ = 10, p->mark_p_ = 0.1, p->use_mark_p_ = 1, p->setbit_ = 0, p->gentle_ = 1;
    p->drop_tail_ = 1, p->drop_front_ = 0, p->drop_rand_ = 0, p->ns1_compat_ = 0;
    p->summarystats_ = 0, p->adaptive_ = 0, p->cautious_ = 0, p->feng_adaptive_ = 0;
    p->alpha_ = 0.01, p->beta_ = 0.9, p->interval_ = 0.5, p->targetdelay_ = 0.005;
    p->top_ = 0.5, p->bottom_ = 0;
}

static int red_check(const struct queue_conf *c, const char **field, char *why, int len)
{
    const struct red_params *p = &c->red;
#define NO(cond, name, ...)                                                                        \
    do {                                                                                           \
        if (cond) {                                                                                \
            *field = name;                                                                         \
            snprintf(why, (size_t)len, __VA_ARGS__);                                               \
            return -1;                                                                             \
        }                                                                                          \
    } while (0)
    NO(p->setbit_, "setbit_", "true (ECN marking) is not modelled: no agent here reacts to marks");
    NO(p->drop_front_ || p->drop_rand_, p->drop_front_ ? "drop_front_" : "drop_rand_",
       "true is not modelled: a forced drop of a queued packet (only the arrival, drop_tail_)");
    NO(p->adaptive_ != 0, "adaptive_", "only 0 is modelled (Adaptive RED is not)");
    NO(p->feng_adaptive_ != 0, "feng_adaptive_", "only 0 is modelled (Adaptive RED is not)");
    NO(p->cautious_ != 0, "cautious_", "only 0 is modelled");
    NO(p->summarystats_, "summarystats_", "true is not modelled (ns-2's printed statistics)");
    NO(p->mean_pktsize_ < 1 || p->mean_pktsize_ > 65535, "mean_pktsize_", "must be in 1..65535");
    NO(p->idle_pktsize_ < 1 || p->idle_pktsize_ > 65535, "idle_pktsize_", "must be in 1..65535");
    NO(!(p->q_weight_ == 0 || p->q_weight_ == -1 || p->q_weight_ == -2 ||
         (p->q_weight_ > 0 && p->q_weight_ <= 1)),
       "q_weight_", "must be in (0, 1], or 0, -1 or -2 (ns-2's automatic settings)");
    NO(!(p->thresh_ >= 0 && p->thresh_ < 1e9), "thresh_", "must be in [0, 1e9) (0: automatic)");
    NO(!(p->maxthresh_ >= 0 && p->maxthresh_ < 1e9), "maxthresh_",
       "must be in [0, 1e9) (0: automatic)");
    NO(!(p->linterm_ >= 1 && p->linterm_ < 1e9), "linterm_", "must be in [1, 1e9) (1/max_p)");
    NO(!(p->targetdelay_ >= 0 && p->targetdelay_ <= 1e9), "targetdelay_", "must be in [0, 1e9] s");
#undef NO
    return 0;
}

/* REDQueue::reset() after `$q link` (bandwidth and delay known): initialize_params, then the
 * thresholds in the queue's unit and the drop-probability line. */
static int red_init(void *q, const struct queue_conf *c, const struct linkdir *l)
{
    struct red *r = q;
    const struct red_params *p = &c->red;
    memset(r, 0, sizeof *r);
    r->mean_pktsize = p->mean_pktsize_;
    r->ptc = (double)l->rate_bps / (8.0 * p->mean_pktsize_);
    double q_w = p->q_weight_, lo = p->thresh_, hi = p->maxthresh_;
    if (q_w == 0.0) {
        q_w = 1.0 - exp(-1.0 / r->ptc);
    } else if (q_w == -1.0) { /* an RTT of 3 (delay + 1/ptc), at least 100 ms */
        double rtt = 3.0 * (l->delay_clk + 1.0 / r->ptc);
        if (rtt < 0.1) rtt = 0.1;
        q_w = 1.0 - exp(-1.0 / (10 * rtt * r->ptc));
    } else if (q_w == -2.0) {
        q_w = 1.0 - exp(-10.0 / r->ptc);
    }
    if (lo == 0) { /* 5 packets, or half the target queue if larger */
        lo = 5.0;
        double target = p->targetdelay_ * r->ptc;
        if (lo < target / 2.0) lo = target / 2.0;
    }
    if (hi == 0) hi = 3.0 * lo;
    r->q_w = q_w;
    r->qib = p->queue_in_bytes_;
    r->th_min = r->qib ? lo * p->mean_pktsize_ : lo;
    r->th_max = r->qib ? hi * p->mean_pktsize_ : hi;
    double diff = r->th_max - r->th_min;
    if (diff == 0) diff = 1.0; /* as ns-2 */
    r->v_a = 1.0 / diff;
    r->cur_max_p = 1.0 / p->linterm_;
    r->v_b = -r->th_min / diff;
    if (p->gentle_) {
        r->v_c = (1.0 - r->cur_max_p) / r->th_max;
        r->v_d = 2.0 * r->cur_max_p - 1.0;
    }
    r->bytes = p->bytes_, r->wait = p->wait_, r->gentle = p->gentle_;
    r->use_mark_p = p->use_mark_p_, r->ns1_compat = p->ns1_compat_;
    r->qlim = r->qib ? l->limit * p->mean_pktsize_ : l->limit;
    return 0; /* idle since `$ns run` (time 0): idletime 0 */
}

/* REDQueue::calculate_p_new and modify_p */
static double drop_p(const struct red *r, int size)
{
    double p;
    if (r->gentle && r->v_ave >= r->th_max)
        p = r->v_c * r->v_ave + r->v_d;
    else if (!r->gentle && r->v_ave >= r->th_max)
        p = 1.0;
    else
        p = (r->v_a * r->v_ave + r->v_b) * r->cur_max_p;
    if (p > 1.0) p = 1.0;
    double count1 = r->bytes ? (double)(r->count_bytes / r->mean_pktsize) : (double)r->count;
    if (r->wait) {
        if (count1 * p < 1.0)
            p = 0.0;
        else if (count1 * p < 2.0)
            p /= (2.0 - count1 * p);
        else
            p = 1.0;
    } else {
        if (count1 * p < 1.0)
            p /= (1.0 - count1 * p);
        else
            p = 1.0;
    }
    if (r->bytes && p < 1.0) p = (p * size) / r->mean_pktsize;
    if (p > 1.0) p = 1.0;
    return p;
}

/* REDQueue::enque: 1 keeps the arrival, 0 drops it. */
static int red_admit(struct sim *s, struct linkdir *l, void *q, const struct packet *pk,
                     int waiting)
{
    struct red *r = q;
    int m = 0;
    if (waiting == 0 && !link_busy(s, l)) {
        double x = r->ptc * (s->now_clk - r->idletime);
        /* int(x) as ns-2 (x86-64) computes it: out of range gives INT_MIN, no decay */
        m = x < 2147483648.0 ? (int)x : INT_MIN;
    }
    int qlen = r->qib ? (int)r->qbytes : waiting;
    /* REDQueue::estimator with m + 1 arrivals; a zero average stays zero (1 - q_w >= 0) */
    double a = r->v_ave;
    for (int64_t k = (int64_t)m + 1; --k >= 1 && a != 0.0;)
        a *= 1.0 - r->q_w;
    a *= 1.0 - r->q_w;
    a += r->q_w * qlen;
    r->v_ave = a;
    ++r->count;
    r->count_bytes += pk->size;
    int drop = 0; /* 1 forced, 2 early */
    if (a >= r->th_min && qlen > 1) {
        if (!r->use_mark_p &&
            ((!r->gentle && a >= r->th_max) || (r->gentle && a >= 2 * r->th_max))) {
            drop = 1;
        } else if (r->old == 0) { /* the average just crossed thresh_ */
            r->count = 1;
            r->count_bytes = pk->size;
            r->old = 1;
        } else {
            double p = drop_p(r, pk->size);
            if (rng_u01(&s->rng) <= p) { /* Random::uniform() */
                r->count = 0;
                r->count_bytes = 0;
                drop = 2;
            }
        }
    } else {
        r->old = 0;
    }
    if (qlen >= r->qlim) drop = 1;
    if (drop == 1 && !r->ns1_compat) {
        r->count = 0;
        r->count_bytes = 0;
    }
    if (drop) return 0;
    r->qbytes += pk->size;
    return 1;
}

static void red_dequeued(struct sim *s, struct linkdir *l, void *q, const struct packet *p,
                         const struct lentry *e)
{
    struct red *r = q;
    r->qbytes -= p->size;
    r->idle_ticks = lentry_end(s, l, e);
    r->idletime = lentry_end_clk(s, l, e);
}

static void red_walk(const void *q, struct state_walk *w)
{
    const struct red *r = q;
    state_put_d(w, r->v_ave);
    state_put_i(w, r->count);
    state_put_i(w, r->count_bytes);
    state_put_i(w, r->old);
    state_put_i(w, r->qbytes);
    state_key_tc(w, r->idle_ticks, r->idletime);
}

const struct queue_ops red_ops = {
    .name = "Queue/RED",
    .size = sizeof(struct red),
    .fifo = 1,
    .admit = red_admit,
    .dequeued = red_dequeued,
    .walk = red_walk,
    .init = red_init,
    .random = 1,
    .group = "red",
    .params = red_params_table,
    .nparams = sizeof red_params_table / sizeof red_params_table[0],
    .refused = red_refused,
    .nrefused = sizeof red_refused / sizeof red_refused[0],
    .defaults = red_defaults,
    .check = red_check,
};

/* reno_cc.c: Reno's window rules, all in one place. Each function is ns-2.35's behaviour for
 * windowOption_ 1 (TcpAgent::opencwnd, ::slowdown, ::initial_window), matched deliberately:
 *
 *   new ACK      cwnd_ < ssthresh_ ? cwnd_ += 1 : cwnd_ += increase_num_ / cwnd_
 *   3 dupacks    ssthresh_ = int(w/2); cwnd_ = w/2 where w = windowd() (precisionReduce_ true)
 *                                      or int(int(cwnd_)/2) (precisionReduce_ false, ns-2b5)
 *   timeout      ssthresh_ = int(w/2); cwnd_ = 1
 *
 * with ssthresh_ >= 2 always, and maxcwnd_/max_ssthresh_ limits when set. */
#include <math.h>

#include "core/sim.h"
#include "tcp/tcp.h"

static double initial_window(const struct tcp *t)
{
    if (t->p.windowInitOption_ == 2) { /* RFC 3390 by segment size, as ns-2 */
        if (t->p.packetSize_ <= 1095) return 4.0;
        return t->p.packetSize_ < 2190 ? 3.0 : 2.0;
    }
    return t->wnd_init;
}

void tcp_cc_init(struct sim *s, struct tcp *t)
{
    /* TcpAgent::reset + set_initial_window: with a SYN exchange and delayed growth the first
     * window is one packet; ssthresh_ starts at the receiver window. */
    tcp_set_cwnd(s, t, (t->p.syn_ && t->p.delay_growth_) ? 1.0 : initial_window(t));
    t->ssthresh = (int)t->p.window_;
    if (t->p.max_ssthresh_ > 0 && t->p.max_ssthresh_ < t->ssthresh)
        t->ssthresh = t->p.max_ssthresh_;
}

void tcp_cc_syn_acked(struct sim *s, struct tcp *t)
{
    tcp_set_cwnd(s, t, initial_window(t));
}

static double limited_slow_start(double cwnd, int max_ssthresh, double increment)
{
    int round = (int)(cwnd / ((double)max_ssthresh / 2.0));
    double inc1 = round > 0 ? 1.0 / round : 0.0;
    return increment < inc1 ? inc1 : increment;
}

void tcp_cc_on_newack(struct sim *s, struct tcp *t)
{
    double w = t->cwnd;
    if (w < t->ssthresh) {
        w += 1; /* slow start */
    } else {
        double inc = t->p.increase_num_ / w; /* congestion avoidance: ~1 packet per RTT */
        if ((t->last_cwnd_action == CWND_ACTION_NONE ||
             t->last_cwnd_action == CWND_ACTION_TIMEOUT) &&
            t->p.max_ssthresh_ > 0)
            inc = limited_slow_start(w, t->p.max_ssthresh_, inc);
        w += inc;
    }
    if (t->p.maxcwnd_ && (int)w > t->p.maxcwnd_) w = t->p.maxcwnd_;
    tcp_set_cwnd(s, t, w);
}

/* ns-2 TcpAgent::slowdown for the flag combinations the variants use. */
void tcp_slowdown(struct sim *s, struct tcp *t, int how)
{
    int slowstart = t->cwnd < t->ssthresh;
    double halfwin, decreasewin;
    if (t->p.precisionReduce_) {
        halfwin = tcp_windowd(t) / 2;
        decreasewin = t->p.decrease_num_ * tcp_windowd(t);
    } else {
        halfwin = (double)(tcp_window(t) / 2);
        decreasewin = (double)(int)(t->p.decrease_num_ * tcp_window(t));
    }
    if (how & CLOSE_SSTHRESH_HALF) {
        if (t->first_decrease || slowstart || t->last_cwnd_action == CWND_ACTION_TIMEOUT)
            t->ssthresh = (int)halfwin;
        else
            t->ssthresh = (int)decreasewin;
    }
    if (how & CLOSE_CWND_HALF) {
        if (t->first_decrease || slowstart || t->p.decrease_num_ == 0.5)
            tcp_set_cwnd(s, t, halfwin);
        else
            tcp_set_cwnd(s, t, decreasewin);
    } else if (how & CLOSE_CWND_RESTART) {
        tcp_set_cwnd(s, t, 1.0); /* int(wnd_restart_), which ns-2 fixes at 1 */
    } else if (how & CLOSE_CWND_ONE) {
        tcp_set_cwnd(s, t, 1.0);
    }
    if (t->ssthresh < 2) t->ssthresh = 2;
    if (how & (CLOSE_CWND_HALF | CLOSE_CWND_RESTART | CLOSE_CWND_ONE)) t->cong_action = 1;
    t->first_decrease = 0;
}

static void cc_on_dupack_loss(struct sim *s, struct tcp *t)
{
    tcp_slowdown(s, t, CLOSE_SSTHRESH_HALF | CLOSE_CWND_HALF);
}

void tcp_cc_on_timeout(struct sim *s, struct tcp *t)
{
    tcp_slowdown(s, t, CLOSE_SSTHRESH_HALF | CLOSE_CWND_RESTART);
}

void tcp_cc_on_idle_timeout(struct sim *s, struct tcp *t)
{
    tcp_slowdown(s, t, CLOSE_CWND_ONE | NO_OUTSTANDING_DATA);
}

const struct tcp_cc_ops reno_cc = {
    .name = "Reno",
    .init = tcp_cc_init,
    .syn_acked = tcp_cc_syn_acked,
    .on_newack = tcp_cc_on_newack,
    .on_dupack_loss = cc_on_dupack_loss,
    .on_timeout = tcp_cc_on_timeout,
    .on_idle_timeout = tcp_cc_on_idle_timeout,
};

/* rtt.c: the retransmission-timeout estimator exactly as ns-2.35 computes it: RTT samples in
 * integer ticks of tcpTick_ taken against a tick clock offset by boot_time_, smoothed in fixed
 * point (t_srtt_ = 8*srtt, t_rttvar_ = 4*rttvar), RTO = srtt + 4*rttvar, clamped per RFC 2988. */
#include <math.h>

#include "tcp/tcp.h"

void rtt_init(struct tcp *t)
{
    t->t_rtt = 0;
    t->t_srtt = (int)(t->p.srtt_init_ / t->p.tcpTick_) << t->p.T_SRTT_BITS;
    t->t_rttvar = (int)(t->p.rttvar_init_ / t->p.tcpTick_) << t->p.T_RTTVAR_BITS;
    t->t_rtxcur = t->p.rtxcur_init_;
    t->t_backoff = 1;
}

void rtt_update(struct tcp *t, double now, double tao)
{
    const double tick = t->p.tcpTick_;
    /* ns-2: the sample is counted in ticks of a clock that started at boot_time_, in ns-2's
     * double clock, so that int() truncates exactly where ns-2's does */
    double sendtime = now - tao + t->boot_time;
    double tickoff = fmod(sendtime, tick);
    t->t_rtt = (int)((tao + tickoff) / tick);
    if (t->t_rtt < 1) t->t_rtt = 1;
    const int sb = t->p.T_SRTT_BITS, vb = t->p.T_RTTVAR_BITS;
    if (t->t_srtt != 0) {
        short delta = (short)(t->t_rtt - (t->t_srtt >> sb)); /* ns-2 keeps it a short */
        if ((t->t_srtt += delta) <= 0) t->t_srtt = 1;
        if (delta < 0) delta = (short)-delta;
        delta = (short)(delta - (t->t_rttvar >> vb));
        if ((t->t_rttvar += delta) <= 0) t->t_rttvar = 1;
    } else {
        t->t_srtt = t->t_rtt << sb;
        t->t_rttvar = t->t_rtt << (vb - 1);
    }
    t->t_rtxcur = (((t->t_rttvar << (t->p.rttvar_exp_ + (sb - vb))) + t->t_srtt) >> sb) * tick;
}

double rtt_timeout(const struct tcp *t)
{
    double timeout;
    if (t->p.rfc2988_) {
        if (t->t_rtxcur < t->p.minrto_)
            timeout = t->p.minrto_ * t->t_backoff;
        else
            timeout = t->t_rtxcur * t->t_backoff;
    } else {
        timeout = t->t_rtxcur * t->t_backoff;
        if (timeout < t->p.minrto_) timeout = t->p.minrto_;
    }
    if (timeout > t->p.maxrto_) timeout = t->p.maxrto_;
    if (timeout < 2.0 * t->p.tcpTick_) timeout = 2.0 * t->p.tcpTick_;
    return timeout;
}

void rtt_backoff(struct tcp *t)
{
    if (t->t_backoff < 64 || (t->p.rfc2988_ && rtt_timeout(t) < t->p.maxrto_)) t->t_backoff <<= 1;
    if (t->t_backoff > 8) {
        /* backed off this far: ns-2 folds srtt into the variance */
        t->t_rttvar += t->t_srtt >> t->p.T_SRTT_BITS;
        t->t_srtt = 0;
    }
}

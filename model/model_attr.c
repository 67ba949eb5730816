/* model_attr.c: the attributed packet process of the paper's section "Toward chaos aware
 * modeling". A flow in congestion avoidance sends one packet each time w crosses a multiple of
 * 1/[w], and two when w also crosses an integer. Writing it as a cumulative count makes the
 * per-slot test ([w(n+1)[w(n)]] != [w(n)[w(n)]]) and any skipped stretch add up exactly. */
#include "model/model_impl.h"

int64_t model_attr_count(enum model_mode md, double w)
{
    if (w < 1) w = 1;
    int64_t m = (int64_t)w; /* w >= 1: truncation is the integer part */
    double fl = (double)m;
    if (md == MF_SS) return 2 * m;
    /* band j (j <= w < j+1) holds j sends at multiples j + k/j, k = 1..j-1, and the two at j+1
     * ... i.e. bands 1..m-1 hold (j + 1) packets each: (m-1)(m+2)/2 before band m. */
    return (m - 1) * (m + 2) / 2 + (int64_t)((w - fl) * (double)m);
}

int64_t model_attr_sends(enum model_mode md, double w0, double w1)
{
    if (md != MF_SS && md != MF_CA) return 0;
    int64_t d = model_attr_count(md, w1) - model_attr_count(md, w0);
    return d > 0 ? d : 0;
}

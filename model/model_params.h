/* model_params.h: the fluid+phase model's switches, read from the scenario's `model` group
 * (or --set model.KEY=VALUE). A preset fills every switch first; single keys then override it.
 *   preset    "best" (default) or "paper" (the paper's model exactly, every switch off)
 *   winner    "largest-delay" | "phase" | an explicit order "tcp3,tcp1,tcp2" (names or 1-based)
 *   overflow  k >= 0: slots with b >= B - k may overflow (free-space rule); 0 = only b = B
 *   queue     near the surface (b >= B - overflow) track the buffer as a discrete queue fed by
 *             the attributed packets (one departure per slot) instead of the fluid b
 *   notify    halve about one RTT after the drop instead of in the drop slot
 *   rtt       "paper" (b from sum w, T0 + Ti) | "exact" (rate-weighted queue, ACK-clock loop)
 *   recovery  no window growth during fast recovery (one RTT after the halving)
 *   timeouts  Reno timeouts: >= 2 drops in a window (or too few dupacks) -> cwnd 1, slow start
 *   slow_start flows start in slow start at windowInit_ (else in congestion avoidance)
 *   backoff   the timer doubles when a flow loses again within an RTT of its last timeout
 *   rto       timeout delay after the partial ACK, in RTTs (RTO / RTT)
 *   fast      event-driven fast path (results are identical either way)
 *   macro     slots per integration node */
#ifndef TC_MODEL_PARAMS_H
#define TC_MODEL_PARAMS_H

#include "net/scenario.h"

enum model_winner { MW_LARGEST_DELAY, MW_PHASE, MW_ORDER };
enum model_rtt { MR_PAPER, MR_EXACT };

struct model_params {
    enum model_winner winner;
    int order_key; /* MW_ORDER: index in sc->model[] of the winner setting (the order) */
    int overflow;
    int queue;
    int notify;
    enum model_rtt rtt;
    int recovery;
    int timeouts;
    int slow_start;
    int backoff;
    double rto;
    int fast;
    int macro;
};

void model_params_preset(struct model_params *p, int paper);
/* Interpret sc->model[]. 0, or -1 with "FILE:LINE: model.KEY: what" in err. */
int model_params_parse(struct model_params *p, const struct scenario *sc, char *err, int len);
/* The order "tcp3,tcp1,2" of a winner setting: order[r] = the flow of rank r (order has
 * sc->nflows entries). 0, -1 if it does not name every flow once, -2 out of memory. */
int model_params_order(const struct scenario *sc, const char *v, int *order);

#endif

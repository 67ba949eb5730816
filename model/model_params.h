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

/* The fluid model is for the paper's Fig. 1 class (a few flows on one bottleneck): its state is
 * fixed-size so that a model is copied by value (chaos experiments clone it). model_setup
 * refuses a scenario with more flows, naming the limit; the packet engine has none. */
#define MODEL_MAX_FLOWS 64
#define MODEL_NAME_MAX 256

enum model_winner { MW_LARGEST_DELAY, MW_PHASE, MW_ORDER };
enum model_rtt { MR_PAPER, MR_EXACT };

struct model_params {
    enum model_winner winner;
    int order[MODEL_MAX_FLOWS]; /* MW_ORDER: flow indices, first wins */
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
/* "phase", "largest-delay" or the order as names, for messages and summary.json */
const char *model_winner_name(const struct model_params *p, const struct scenario *sc, char *buf,
                              int len);

#endif

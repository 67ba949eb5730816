/* model_setup.h: what the model derives from a scenario once, before it runs: the slot, the
 * buffer, the loss-surface constants, each flow's ACK-clock loop delay, arrival phase and winner
 * rank (model_setup.c; docs/model.md "Parameters come from the scenario"). */
#ifndef TC_MODEL_SETUP_H
#define TC_MODEL_SETUP_H

#include <stdint.h>

#include "model/model_params.h"
#include "net/scenario.h"

/* Everything derived from the scenario once (model_setup.c). */
struct model_setup {
    int n;                            /* flows */
    tc_time tau_ns;                   /* slot length P/C0 */
    double tau;                       /* the same in seconds */
    double B;                         /* buffer, packets */
    double K;                         /* paper: C0*T0/P + C0*sum(Ti)/(N*P), packets on the lines */
    double D[MODEL_MAX_FLOWS];        /* propagation part of each flow's RTT (rtt mode dependent) */
    tc_time loop_ns[MODEL_MAX_FLOWS]; /* ACK-clock loop delay (docs/model.md, "phase") */
    double phase[MODEL_MAX_FLOWS];    /* arrival phase within a slot, [0,1) */
    int rank[MODEL_MAX_FLOWS];        /* winner order: rank 0 takes the last buffer space */
    int64_t start[MODEL_MAX_FLOWS], stop[MODEL_MAX_FLOWS]; /* slots; stop -1: never */
    tc_time end_ns;                                        /* duration */
    int64_t end;                                           /* last slot + 1 */
    struct sc_bottleneck bn;
    int payload;              /* packetSize_, bytes (throughput) */
    int numdupacks;           /* dupacks that trigger fast retransmit */
    int precision_reduce;     /* halve to w/2 rather than [w/2] */
    double window_init, rwnd; /* windowInit_, window_ */
    char node[MODEL_NAME_MAX], to[MODEL_NAME_MAX], link[2 * MODEL_NAME_MAX + 2];
};

/* 0, or -1 with the reason (e.g. not one shared bottleneck) in why. */
int model_setup(struct model_setup *su, const struct scenario *sc, const struct model_params *p,
                char *why, int len);

#endif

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
    int n;          /* flows */
    tc_time tau_ns; /* slot length P/C0 */
    double tau;     /* the same in seconds */
    double B;       /* buffer, packets */
    double K;       /* paper: C0*T0/P + C0*sum(Ti)/(N*P), packets on the lines */
    /* per flow, n each, in one block (model_setup_alloc; model_init copies them) */
    double *D;             /* propagation part of each flow's RTT (rtt mode dependent) */
    tc_time *loop_ns;      /* ACK-clock loop delay (docs/model.md, "phase") */
    double *phase;         /* arrival phase within a slot, [0,1) */
    int *rank;             /* winner order: rank 0 takes the last buffer space */
    int64_t *start, *stop; /* slots; stop -1: never */
    tc_time end_ns;        /* duration */
    int64_t end;           /* last slot + 1 */
    struct sc_bottleneck bn;
    int payload;              /* packetSize_, bytes (throughput) */
    int numdupacks;           /* dupacks that trigger fast retransmit */
    int precision_reduce;     /* halve to w/2 rather than [w/2] */
    double window_init, rwnd; /* windowInit_, window_ */
    char *node, *to, *link;   /* the bottleneck's names (as long as the scenario's) */
    size_t names;             /* bytes of the three names with their NULs */
    void *mem;                /* the block holding every array and name above */
};

/* 0, or -1 with the reason (e.g. not one shared bottleneck, or more flows than the memory
 * holds: "flows: ...") in why. On 0, release su with model_setup_free. */
int model_setup(struct model_setup *su, const struct scenario *sc, const struct model_params *p,
                char *why, int len);
/* su zeroed, with room for n flows and `names` bytes of names (node, to, link empty strings):
 * model_setup's allocation, also for tests that build a setup by hand. 0, or -1 (memory). */
int model_setup_alloc(struct model_setup *su, int n, size_t names);
void model_setup_free(struct model_setup *su);
/* Bytes the model needs for n flows (its setup and state, both blocks): estimated before
 * anything is allocated, as the scenario reader does for the packet level. */
double model_estimate(int n);

#endif

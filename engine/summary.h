/* summary.h: the engine-independent run summary (summary.json, docs/formats.md). Each engine
 * fills a struct run_stats; summary_write and summary_print never look at the engine. */
#ifndef TC_SUMMARY_H
#define TC_SUMMARY_H

#include <stdint.h>
#include <stdio.h>

#include "net/scenario.h"

struct flow_stats {
    uint64_t sent, retransmits, acked, drops, timeouts, fast_retransmits;
    double mean_cwnd;      /* time average over the flow's active time */
    double throughput_bps; /* in-order payload delivered to the sink, bits/s */
};

struct queue_stats {
    char link[2 * SC_NAME_MAX + 2];
    int limit;
    uint64_t arrivals, drops, data_drops;
    int max_occupancy; /* packets waiting (ns-2 q_ length), max over the run */
};

struct run_stats {
    const char *engine; /* "packet", "model", "ns2" */
    int nflows, nqueues;
    struct flow_stats flows[SC_MAX_FLOWS];
    struct queue_stats *queues;
    uint64_t events, losses;
    double sim_seconds, wall_seconds;
    int complete;
};

/* Fill the packet-level statistics from a finished simulation. */
struct sim;
int summary_from_sim(struct run_stats *st, const struct sim *s, double wall);
void summary_release(struct run_stats *st);
int summary_write(const char *path, const struct scenario *sc, const struct run_stats *st);
void summary_print(FILE *fp, const struct scenario *sc, const struct run_stats *st);

#endif

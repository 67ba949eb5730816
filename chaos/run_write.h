/* run_write.h: one run of a scenario into an open output directory (core/outdir.h), the run
 * directory of docs/formats.md: losses.csv, summary.json, cwnd.csv when the scenario's
 * output.cwnd asks for it, the ns-2 queue trace output.ns2_trace names (packet engine; "-" is
 * standard output), and model.json for the model. `tcpchaos run`, `tcpchaos model`, every
 * sweep run and tc_run_dir write their run directories here; the caller commits or aborts. */
#ifndef TC_RUN_WRITE_H
#define TC_RUN_WRITE_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "core/outdir.h"
#include "engine/summary.h"
#include "model/model.h"
#include "net/scenario.h"

struct rw_progress {
    const char *name; /* the scenario's */
    double now, end;  /* simulated s */
    double frac;      /* of the run done, 0..1 */
    double elapsed;   /* wall s since the run began */
    uint64_t events;  /* packet engine */
    uint64_t losses;  /* model */
    int final;        /* the last call, once the run has ended */
};

struct rw_opts {
    int slices; /* the run goes in this many slices, progress and stop between (0: 200) */
    int wall;   /* record the wall time in summary.json (0: 0, so the bytes repeat) */
    volatile sig_atomic_t *stop; /* polled between slices; nonzero ends with RW_STOPPED */
    /* after a slice when `every` wall s have passed since the last call, and once at the end
     * when the run took longer than `every`; or NULL */
    void (*progress)(void *ctx, const struct rw_progress *p);
    double every;
    void *ctx;
};

struct rw_result {
    struct run_stats st; /* what summary.json holds; rw_result_free it after RW_OK */
    double wall;         /* s the run took */
    int owned;           /* st.queues is ours to free (packet engine) */
};

enum { RW_OK = 0, RW_FAIL = -1, RW_REFUSED = -2, RW_STOPPED = -3 };

/* The packet-level simulator. RW_OK; RW_REFUSED (the ns-2 trace file is not ours to
 * replace), RW_FAIL (I/O, memory) or RW_STOPPED, each with err. */
int rw_packet(const struct scenario *sc, const struct outdir *od, const struct rw_opts *o,
              struct rw_result *res, char *err, size_t len);

/* The model of sc, resolved (model.* keys) and set up, ready to run. 0, or -1 with err (bad
 * input: a model option, or a scenario outside the model's class or beyond the memory; the
 * latter prefixed with "FILE: " when file is not NULL). Release m with model_free, whatever
 * this returned. */
int rw_model_build(struct model *m, const struct scenario *sc, const char *file, char *err,
                   size_t len);
/* Run m (from rw_model_build) into od. As rw_packet; res->st refers to m: keep m until
 * res is freed. */
int rw_model(const struct scenario *sc, struct model *m, const struct outdir *od,
             const struct rw_opts *o, struct rw_result *res, char *err, size_t len);

/* The whole run directory DIR, atomically (outdir_begin, rw_model or rw_packet, commit; on
 * failure nothing is left). m: the model (rw_model_build), or NULL for the packet engine.
 * RW_REFUSED also when DIR is not ours to replace. */
int rw_dir(const struct scenario *sc, struct model *m, const char *dir, const struct rw_opts *o,
           struct rw_result *res, char *err, size_t len);

void rw_result_free(struct rw_result *res);

#endif

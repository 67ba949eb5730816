/* tcpchaos.h: tcpchaos as a library. The whole public API; link with `pkg-config --libs
 * tcpchaos` (libtcpchaos.so). Everything else in the source tree is private.
 *
 * Conventions
 *   - Handles are opaque; every one made by a *_new / *_load / *_clone is released by its
 *     *_free, which accepts NULL.
 *   - Times are seconds (double) at the API; inside they are exact integer nanoseconds.
 *   - Flows are numbered 1..N, as in the CLI's outputs.
 *   - Functions that can fail return a status (TC_OK = 0) or NULL, and fill an optional
 *     caller-owned `tc_error` with the code and a message naming the file:line:field or the
 *     option at fault. There is no global state and no errno convention.
 *   - Threads: separate handles may be used on separate threads at the same time (no shared
 *     mutable state; tests/api/threads.c runs two simulations concurrently). One handle is
 *     not to be used by two threads at once. The pool experiments (lyapunov, basin, orbit)
 *     fork worker processes and use libev's default loop: one at a time per process.
 *
 * Example (examples/butterfly.c is a complete program):
 *
 *   tc_error e;
 *   tc_scenario *sc = tc_scenario_load("scenarios/paper-3tcp.cfg", &e);
 *   tc_sim *ref = tc_sim_new(sc, TC_PACKET, &e);
 *   tc_sim_run(ref, 120);
 *   tc_sim *twin = tc_sim_clone(ref, &e);
 *   tc_sim_perturb_flow(twin, 1, 0.01);
 *   tc_sim_run(ref, 400), tc_sim_run(twin, 400);
 *   printf("%zu vs %zu losses\n", tc_sim_nlosses(ref), tc_sim_nlosses(twin));
 *   tc_sim_free(twin), tc_sim_free(ref), tc_scenario_free(sc);
 */
#ifndef TCPCHAOS_H
#define TCPCHAOS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define TC_API __attribute__((visibility("default")))
#else
#define TC_API
#endif

/* ---- Errors ------------------------------------------------------------------------------ */

enum tc_status {
    TC_OK = 0,
    TC_EFAIL = 1,        /* runtime failure (I/O, a worker died) */
    TC_EINPUT = 2,       /* bad input: scenario, option, argument (the CLI's exit status 2) */
    TC_ENOMEM = 3,       /* out of memory */
    TC_EUNSUPPORTED = 4, /* not available for this engine (e.g. cwnd observers on the model) */
    TC_ECANCELLED = 5    /* stopped by the cancel callback; partial results are kept */
};

typedef struct tc_error {
    int code;           /* enum tc_status */
    char message[1024]; /* "" when code == TC_OK */
} tc_error;

TC_API const char *tc_strerror(int code); /* a fixed text for a code */
TC_API const char *tc_version(void);      /* "0.1.0" */
TC_API void tc_free(void *p);             /* strings returned by this API */

/* ---- Scenarios ----------------------------------------------------------------------------
 * A scenario file (docs/scenarios.md) parsed and checked. Overrides are the CLI's --set
 * KEY=VALUE ("duration=2000", "tcp.window_=50", "flows.tcp1.start=1.5"); each one re-reads
 * the source, so errors name the line of the file or the override. */

typedef struct tc_scenario tc_scenario;

TC_API tc_scenario *tc_scenario_load(const char *path, tc_error *err);
TC_API tc_scenario *tc_scenario_parse(const char *text, tc_error *err); /* file name "<string>" */
TC_API int tc_scenario_set(tc_scenario *sc, const char *key_value, tc_error *err);
TC_API void tc_scenario_free(tc_scenario *sc);
TC_API const char *tc_scenario_name(const tc_scenario *sc);
TC_API int tc_scenario_nflows(const tc_scenario *sc);
TC_API const char *tc_scenario_flow_name(const tc_scenario *sc, int flow); /* NULL: no such */
TC_API double tc_scenario_duration(const tc_scenario *sc);

/* ---- Simulations --------------------------------------------------------------------------
 * One run of a scenario, on the packet-level simulator (identical to ns-2.35) or on the
 * fluid+phase model (docs/model.md). It copies what it needs: the scenario may be freed. Every
 * data-packet loss is recorded (time, flow, seqno, every flow's window): read it with
 * tc_sim_losses. */

typedef struct tc_sim tc_sim;

enum tc_engine { TC_PACKET = 0, TC_MODEL = 1 };

TC_API tc_sim *tc_sim_new(const tc_scenario *sc, int engine, tc_error *err);
/* An independent copy that continues identically (its loss record included; observers not). */
TC_API tc_sim *tc_sim_clone(const tc_sim *s, tc_error *err);
TC_API void tc_sim_free(tc_sim *s);

/* Run to time `until` (s) or the scenario's end. 1: the run has ended, 0: not yet. */
TC_API int tc_sim_run(tc_sim *s, double until);
/* Run every event of the next instant. 1: ended. */
TC_API int tc_sim_step(tc_sim *s);
/* Run until an instant with a loss (0) or the end (1). */
TC_API int tc_sim_next_loss(tc_sim *s);

TC_API double tc_sim_now(const tc_sim *s);
TC_API int tc_sim_engine(const tc_sim *s); /* enum tc_engine */
TC_API int tc_sim_nflows(const tc_sim *s);
TC_API void tc_sim_windows(const tc_sim *s, double *w); /* w[0..N-1]: each flow's cwnd_ */
/* Packets waiting in link direction d's queue (2 * link + 0 from->to, + 1 back, links in file
 * order) and its limit. The model has one queue, the bottleneck's: other d are
 * TC_EUNSUPPORTED. */
TC_API int tc_sim_queue(const tc_sim *s, int d, int *waiting, int *limit);

/* cwnd_ += dw (packets) now, as the butterfly experiment does; dw[0..N-1] for every flow. */
TC_API int tc_sim_perturb(tc_sim *s, const double *dw);
TC_API int tc_sim_perturb_flow(tc_sim *s, int flow, double dw);

/* The loss record: n losses so far; copy losses [from, from + n) into the arrays (any may be
 * NULL; w holds n * N windows, row by row). TC_EINPUT if the range is outside the record. */
TC_API size_t tc_sim_nlosses(const tc_sim *s);
TC_API int tc_sim_losses(const tc_sim *s, size_t from, size_t n, double *time, int *flow,
                         long *seqno, double *w);

/* Observers, called during tc_sim_run/step/next_loss, in simulated-time order. One of each
 * per simulation (NULL removes it). loss: w holds every flow's window at the loss. cwnd:
 * every assignment of a flow's cwnd_ (packet engine only: TC_EUNSUPPORTED on the model). */
typedef void (*tc_loss_fn)(void *ctx, double time, int flow, long seqno, const double *w);
typedef void (*tc_cwnd_fn)(void *ctx, double time, int flow, double cwnd);
TC_API int tc_sim_on_loss(tc_sim *s, tc_loss_fn fn, void *ctx);
TC_API int tc_sim_on_cwnd(tc_sim *s, tc_cwnd_fn fn, void *ctx);

/* ---- Analysis -----------------------------------------------------------------------------
 * `tcpchaos analyze` on an in-memory loss stream (n losses of nflows flows: time in s, flow
 * 1..nflows, w n * nflows windows or NULL; Q the loss surface, or a NaN for none). Returns the
 * text of analysis.json (docs/analysis.md), to be freed with tc_free; NULL on error. outdir:
 * also write every output file there (an existing directory), or NULL. */
TC_API char *tc_analyze(int nflows, size_t n, const double *time, const int *flow, const double *w,
                        double Q, const char *outdir, tc_error *err);
/* The same for a simulation's loss record (Q from its scenario when it has a bottleneck). */
TC_API char *tc_sim_analyze(const tc_sim *s, const char *outdir, tc_error *err);

/* ---- Run directories ----------------------------------------------------------------------
 * The directories of docs/formats.md, as the CLI writes and reads them. */

/* Run the scenario from start to end on `engine` and write the run directory `dir`, exactly
 * as `tcpchaos run` (TC_PACKET) or `tcpchaos model` (TC_MODEL) do: losses.csv, summary.json,
 * model.json for the model, and cwnd.csv and the ns-2 trace when the scenario's output
 * settings ask for them (an ns2_trace of "-" is standard output). Atomic: dir appears
 * complete or not at all. An existing dir is replaced only when tcpchaos wrote all of it,
 * else TC_EINPUT and nothing is touched; a scenario outside the model's class is TC_EINPUT. */
TC_API int tc_run_dir(const tc_scenario *sc, int engine, const char *dir, tc_error *err);
/* `tcpchaos compare DIR_A DIR_B [--json]` on two run directories (tcpchaos run, model,
 * import-ns2; with their analysis/analysis.json when present): the report, text or (json
 * nonzero) the JSON document, byte for byte what the CLI prints; tc_free it. NULL on error:
 * TC_EINPUT when a directory is missing or malformed (the message names FILE:LINE). */
TC_API char *tc_compare(const char *dir_a, const char *dir_b, int json, tc_error *err);

/* ---- Experiments --------------------------------------------------------------------------
 * "butterfly", "lyapunov", "fsle" (`lyapunov --fsle`), "basin" or "orbit"
 * (docs/experiments.md) with the CLI's options as "key=value" strings (NULL-terminated list,
 * or NULL): butterfly at until dt delta depart flows("1,3"); lyapunov bases skip spacing delta
 * horizon saturate; fsle bases skip spacing horizon delta0 ratio thresholds max_events renorm
 * probes seed plateau("LO:HI"); basin at radius grid
 * samples seed halvings; orbit ics max_events clock("integer"|"ns2") hash_bits keep_states.
 * Returns the text of the experiment's JSON (butterfly.json, ...; tc_free it), NULL on error
 * (err->code TC_ECANCELLED: cancelled, nothing returned). outdir: also write every output
 * file there (an existing directory), or NULL. ctl may be NULL (packet engine, one worker
 * per CPU, no callbacks). */
typedef struct tc_run_ctl {
    int engine;  /* enum tc_engine */
    int workers; /* worker processes of lyapunov, basin, orbit; 0: one per CPU */
    int render;  /* with outdir: render the figures with gnuplot */
    /* progress: called as tasks (or samples) finish; cancel: polled, nonzero stops */
    void (*progress)(void *ctx, size_t done, size_t total);
    int (*cancel)(void *ctx);
    void *ctx;
} tc_run_ctl;
TC_API char *tc_experiment(const tc_scenario *sc, const char *name, const char *const *options,
                           const tc_run_ctl *ctl, const char *outdir, tc_error *err);

/* ---- Sweeps -------------------------------------------------------------------------------
 * `tcpchaos sweep SPEC -o DIR` (docs/sweeps.md): every run of the spec's plan (axes x
 * ensemble x engines) that DIR lacks, over worker processes, then DIR/results.csv,
 * results.json and figures/ (scripts; rendered with ctl->render). DIR is made, or resumed when
 * it is a sweep directory tcpchaos wrote (else TC_EINPUT, nothing touched); a bad spec is
 * TC_EINPUT before anything runs. ctl: workers, render, progress (done, total: the plan's
 * distinct runs, those finished earlier included) and cancel as for the experiments; engine
 * is ignored (the spec names the engines); NULL: one worker per CPU, no callbacks.
 * Returns TC_OK when the sweep finished (runs that failed are counted in rep->failed and named
 * in results.csv); TC_ECANCELLED when cancel stopped it: the finished runs are kept in
 * DIR/runs and the table holds them; calling again with the same spec and DIR runs only the
 * rest, and the final table is byte for byte that of an uninterrupted sweep. rep may be NULL.
 * Signals: the library installs no handler in the calling process (its forked workers stop
 * cleanly on SIGINT/SIGTERM); to stop on Ctrl-C, raise a flag in your handler and return it
 * from cancel (polled every 50 ms). */
typedef struct tc_sweep_report {
    size_t runs;        /* distinct runs of the plan */
    size_t done_before; /* found finished in DIR (a resumed sweep) */
    size_t ran;         /* run by this call; ran_failed of them failed */
    size_t ran_failed;
    size_t not_run;             /* left for a later call (cancelled) */
    size_t points;              /* the table's rows */
    size_t ok, failed, missing; /* the table's runs: per point, engine and member */
    char notice[512];           /* figures not rendered: why ("" when they were) */
} tc_sweep_report;
TC_API int tc_sweep(const char *spec, const char *dir, const tc_run_ctl *ctl, tc_sweep_report *rep,
                    tc_error *err);

#ifdef __cplusplus
}
#endif

#endif

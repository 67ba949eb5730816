"""The C declarations of include/tcpchaos.h that cffi needs (ABI mode: no compiler at install).
tests/test_api.py checks that every TC_API function of the header is declared here."""

CDEF = r"""
typedef struct tc_error { int code; char message[1024]; } tc_error;
const char *tc_strerror(int code);
const char *tc_version(void);
void tc_free(void *p);

typedef struct tc_scenario tc_scenario;
tc_scenario *tc_scenario_load(const char *path, tc_error *err);
tc_scenario *tc_scenario_parse(const char *text, tc_error *err);
int tc_scenario_set(tc_scenario *sc, const char *key_value, tc_error *err);
void tc_scenario_free(tc_scenario *sc);
const char *tc_scenario_name(const tc_scenario *sc);
int tc_scenario_nflows(const tc_scenario *sc);
const char *tc_scenario_flow_name(const tc_scenario *sc, int flow);
double tc_scenario_duration(const tc_scenario *sc);

typedef struct tc_sim tc_sim;
tc_sim *tc_sim_new(const tc_scenario *sc, int engine, tc_error *err);
tc_sim *tc_sim_clone(const tc_sim *s, tc_error *err);
void tc_sim_free(tc_sim *s);
int tc_sim_run(tc_sim *s, double until);
int tc_sim_step(tc_sim *s);
int tc_sim_next_loss(tc_sim *s);
double tc_sim_now(const tc_sim *s);
int tc_sim_engine(const tc_sim *s);
int tc_sim_nflows(const tc_sim *s);
void tc_sim_windows(const tc_sim *s, double *w);
int tc_sim_queue(const tc_sim *s, int d, int *waiting, int *limit);
int tc_sim_perturb(tc_sim *s, const double *dw);
int tc_sim_perturb_flow(tc_sim *s, int flow, double dw);
size_t tc_sim_nlosses(const tc_sim *s);
int tc_sim_losses(const tc_sim *s, size_t from, size_t n, double *time, int *flow,
                  long *seqno, double *w);
typedef void (*tc_loss_fn)(void *ctx, double time, int flow, long seqno, const double *w);
typedef void (*tc_cwnd_fn)(void *ctx, double time, int flow, double cwnd);
int tc_sim_on_loss(tc_sim *s, tc_loss_fn fn, void *ctx);
int tc_sim_on_cwnd(tc_sim *s, tc_cwnd_fn fn, void *ctx);

char *tc_analyze(int nflows, size_t n, const double *time, const int *flow,
                 const double *w, double Q, const char *outdir, tc_error *err);
char *tc_sim_analyze(const tc_sim *s, const char *outdir, tc_error *err);

int tc_run_dir(const tc_scenario *sc, int engine, const char *dir, tc_error *err);
char *tc_compare(const char *dir_a, const char *dir_b, int json, tc_error *err);

typedef struct tc_run_ctl {
    int engine;
    int workers;
    int render;
    void (*progress)(void *ctx, size_t done, size_t total);
    int (*cancel)(void *ctx);
    void *ctx;
} tc_run_ctl;
char *tc_experiment(const tc_scenario *sc, const char *name, const char *const *options,
                    const tc_run_ctl *ctl, const char *outdir, tc_error *err);

typedef struct tc_sweep_report {
    size_t runs;
    size_t done_before;
    size_t ran;
    size_t ran_failed;
    size_t not_run;
    size_t points;
    size_t ok, failed, missing;
    char notice[512];
} tc_sweep_report;
int tc_sweep(const char *spec, const char *dir, const tc_run_ctl *ctl, tc_sweep_report *rep,
             tc_error *err);

"""

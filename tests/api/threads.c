/* threads.c: the public API's claims (include/tcpchaos.h, docs/api.md), checked through the
 * shared library: a simulation's loss stream equals the CLI's (losses.csv of `tcpchaos run`);
 * two simulations on two threads at once give what each gives alone; clone + perturb; the
 * loss observer sees exactly the record; errors carry the file:line message. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tcpchaos.h"

static int fails;
#define CHECK(c)                                                                                   \
    do {                                                                                           \
        if (!(c)) {                                                                                \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #c);                           \
            fails++;                                                                               \
        }                                                                                          \
    } while (0)

struct job {
    const char *file;
    double until;
    size_t n;
    double *t;
    int *f;
};

static void *run_job(void *p)
{
    struct job *j = p;
    tc_error e;
    tc_scenario *sc = tc_scenario_load(j->file, &e);
    tc_sim *s = sc ? tc_sim_new(sc, TC_PACKET, &e) : NULL;
    if (!s) return NULL;
    tc_sim_run(s, j->until);
    j->n = tc_sim_nlosses(s);
    j->t = malloc(j->n * sizeof *j->t + 1);
    j->f = malloc(j->n * sizeof *j->f + 1);
    tc_sim_losses(s, 0, j->n, j->t, j->f, NULL, NULL);
    tc_sim_free(s);
    tc_scenario_free(sc);
    return NULL;
}

static int same(const struct job *a, const struct job *b)
{
    return a->n == b->n && a->n > 0 && !memcmp(a->t, b->t, a->n * sizeof *a->t) &&
           !memcmp(a->f, b->f, a->n * sizeof *a->f);
}

struct count {
    size_t n;
    double last;
};
static void on_loss(void *ctx, double t, int flow, long seqno, const double *w)
{
    struct count *c = ctx;
    (void)flow, (void)seqno, (void)w;
    c->n++;
    c->last = t;
}

/* losses.csv of `tcpchaos run` for the same scenario and duration */
static int cli_matches(const struct job *j)
{
    const char *bin = getenv("TCPCHAOS");
    if (!bin) return 1;
    char cmd[8192], path[256];
    snprintf(path, sizeof path, "%s", "/tmp/tcpchaos-api-threads-XXXXXX");
    if (!mkdtemp(path)) return 0;
    snprintf(cmd, sizeof cmd, "%s run %s --duration %g -o %s/r -q", bin, j->file, j->until, path);
    if (system(cmd) != 0) return 0;
    snprintf(cmd, sizeof cmd, "%s/r/losses.csv", path);
    FILE *fp = fopen(cmd, "r");
    if (!fp) return 0;
    char line[8192];
    size_t i = 0;
    int ok = fgets(line, sizeof line, fp) != NULL;
    while (ok && fgets(line, sizeof line, fp)) {
        double t;
        int f;
        ok = sscanf(line, "%lf,%d", &t, &f) == 2 && i < j->n && t == j->t[i] && f == j->f[i];
        i++;
    }
    fclose(fp);
    snprintf(cmd, sizeof cmd, "rm -rf %s", path);
    if (system(cmd) != 0) return 0;
    return ok && i == j->n;
}

int main(void)
{
    struct job a = {"scenarios/paper-3tcp.cfg", 600, 0, 0, 0};
    struct job b = {"scenarios/paper-2tcp.cfg", 600, 0, 0, 0};
    struct job a1 = a, b1 = b;
    run_job(&a1);
    run_job(&b1);
    CHECK(cli_matches(&a1));
    pthread_t ta, tb;
    CHECK(pthread_create(&ta, NULL, run_job, &a) == 0);
    CHECK(pthread_create(&tb, NULL, run_job, &b) == 0);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    CHECK(same(&a, &a1));
    CHECK(same(&b, &b1));

    /* clone continues identically; a perturbed clone departs; observer == record */
    tc_error e;
    tc_scenario *sc = tc_scenario_load("scenarios/paper-3tcp.cfg", &e);
    CHECK(sc && tc_scenario_nflows(sc) == 3);
    tc_sim *s = tc_sim_new(sc, TC_PACKET, &e);
    struct count c = {0, 0};
    tc_sim_on_loss(s, on_loss, &c);
    tc_sim_run(s, 120);
    tc_sim *twin = tc_sim_clone(s, &e), *same_twin = tc_sim_clone(s, &e);
    CHECK(tc_sim_perturb_flow(twin, 1, 0.01) == TC_OK); /* + 0.01 on every flow, as butterfly */
    CHECK(tc_sim_perturb(twin, (const double[]){0, 0.01, 0.01}) == TC_OK);
    CHECK(tc_sim_perturb_flow(twin, 4, 0.01) == TC_EINPUT);
    tc_sim_run(s, 400);
    tc_sim_run(twin, 400);
    tc_sim_run(same_twin, 400);
    CHECK(c.n == tc_sim_nlosses(s) && c.n > 0);
    CHECK(tc_sim_nlosses(same_twin) == tc_sim_nlosses(s));
    double w1[3], w2[3], w3[3];
    tc_sim_windows(s, w1);
    tc_sim_windows(same_twin, w2);
    tc_sim_windows(twin, w3);
    CHECK(!memcmp(w1, w2, sizeof w1));
    CHECK(memcmp(w1, w3, sizeof w1) != 0);
    int waiting = -1, limit = -1;
    CHECK(tc_sim_queue(s, 0, &waiting, &limit) == TC_OK && limit == 100 && waiting >= 0);
    CHECK(tc_sim_queue(s, 99, &waiting, &limit) == TC_EINPUT);
    tc_sim_free(twin);
    tc_sim_free(same_twin);
    tc_sim_free(s);
    /* the model engine, and an override */
    CHECK(tc_scenario_set(sc, "duration=300", &e) == TC_OK && tc_scenario_duration(sc) == 300);
    tc_sim *m = tc_sim_new(sc, TC_MODEL, &e);
    CHECK(m && tc_sim_run(m, INFINITY) == 1 && tc_sim_nlosses(m) > 0);
    CHECK(m && tc_sim_on_cwnd(m, NULL, NULL) == TC_OK);
    tc_sim_free(m);
    /* errors: file:line:field messages, codes */
    CHECK(tc_scenario_set(sc, "tcp.nosuch_=1", &e) == TC_EINPUT && strstr(e.message, "nosuch"));
    tc_scenario *bad = tc_scenario_parse("name = \"x\";\nduration = -1;\nlinks = ();\n", &e);
    CHECK(!bad && e.code == TC_EINPUT && strstr(e.message, "<string>:"));
    fprintf(stderr, "message: %s\n", e.message);
    CHECK(!tc_scenario_load("/nonexistent.cfg", &e) && e.code == TC_EINPUT);
    char *j = tc_experiment(sc, "butterfly", (const char *const[]){"at=20", "until=40", NULL}, NULL,
                            NULL, &e);
    CHECK(j && strstr(j, "\"first_differing_loss\""));
    tc_free(j);
    CHECK(!tc_experiment(sc, "butterfly", (const char *const[]){"at=x", NULL}, NULL, NULL, &e) &&
          e.code == TC_EINPUT && strstr(e.message, "at"));
    tc_scenario_free(sc);
    free(a.t), free(a.f), free(b.t), free(b.f), free(a1.t), free(a1.f), free(b1.t), free(b1.f);
    printf("threads.c: %s\n", fails ? "FAILED" : "all passed");
    return fails != 0;
}

/* bench_model.c: speed per loss event of the fluid+phase model against the packet-level
 * simulator, same scenario, same machine, same process. Both engines run without writing any
 * file (a hook only counts the losses), so the figure compares the engines, not printf.
 *   build/bench_model [SCENARIO] [REPEATS] [--set model.KEY=VALUE ...]
 * Prints the best wall time of each, losses, microseconds per loss and the ratio. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "engine/sim.h"
#include "model/model.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static void count_drop(void *ctx, const struct sim *s, int d, const struct packet *p)
{
    (void)s;
    (void)d;
    if (p->type == PKT_DATA) ++*(unsigned long *)ctx;
}

static void count_loss(void *ctx, tc_time t, int flow, long seqno, const double *w)
{
    (void)t;
    (void)flow;
    (void)seqno;
    (void)w;
    ++*(unsigned long *)ctx;
}

int main(int argc, char **argv)
{
    const char *file = argc > 1 ? argv[1] : "scenarios/paper-3tcp.cfg";
    int reps = argc > 2 ? atoi(argv[2]) : 3;
    static struct scenario sc;
    static struct sim s;
    static struct model m;
    char err[1024];
    if ((scenario_free(&sc), scenario_load)(&sc, file, (const char *const *)(argv + 3),
                                            argc > 3 ? argc - 3 : 0, err, sizeof err) != 0) {
        fprintf(stderr, "bench_model: %s\n", err);
        return 2;
    }
    struct model_params p;
    struct model_setup su;
    if (model_params_parse(&p, &sc, err, sizeof err) ||
        model_setup(&su, &sc, &p, err, sizeof err)) {
        fprintf(stderr, "bench_model: %s\n", err);
        return 2;
    }
    double best_p = 1e30, best_m = 1e30;
    unsigned long lp = 0, lm = 0;
    for (int r = 0; r < reps; r++) {
        lp = 0;
        double t0 = now();
        if (sim_init(&s, &sc) != 0) return 1;
        s.hooks.ctx = &lp;
        s.hooks.drop = count_drop;
        sim_run(&s, sc.duration);
        sim_free(&s);
        double t1 = now();
        lm = 0;
        if (model_init(&m, &su, &p) != 0) return 1;
        m.hooks.ctx = &lm;
        m.hooks.loss = count_loss;
        model_run(&m, su.end);
        model_finish(&m);
        model_free(&m);
        double t2 = now();
        if (t1 - t0 < best_p) best_p = t1 - t0;
        if (t2 - t1 < best_m) best_m = t2 - t1;
    }
    double up = 1e6 * best_p / (double)lp, um = 1e6 * best_m / (double)lm;
    printf("%s, %.0f s simulated, best of %d\n", sc.name, tc_to_s(sc.duration), reps);
    printf("  packet level: %8.4f s  %7lu losses  %8.3f us/loss\n", best_p, lp, up);
    printf("  model:        %8.4f s  %7lu losses  %8.3f us/loss\n", best_m, lm, um);
    printf("  model is %.0fx faster per loss event (%.0fx in wall time)\n", up / um,
           best_p / best_m);
    return 0;
}

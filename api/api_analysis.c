/* api_analysis.c: `tcpchaos analyze` on an in-memory loss stream (include/tcpchaos.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos.h"
#include "analysis/ana.h"
#include "api/api_impl.h"
#include "chaos/exp.h"

static char *analyze(struct ana_input *in, const char *outdir, tc_error *err)
{
    char dir[4200], path[4300], why[512] = "";
    if (exp_anadir(NULL, "analysis", dir, sizeof dir) != 0 && !outdir)
        return api_fail(err, TC_EFAIL, "cannot create a temporary directory"), NULL;
    const char *d = outdir ? outdir : dir;
    if (outdir) exp_tmpdir_remove(dir);
    struct ana_opts o;
    ana_opts_default(&o);
    o.render = 0;
    struct ana_result *res = calloc(1, sizeof *res);
    char *json = NULL;
    if (!res)
        api_fail(err, TC_ENOMEM, "out of memory");
    else if (ana_run(&o, in, d, res, why, sizeof why) != 0)
        api_fail(err, TC_EINPUT, "analysis: %s", why);
    else if (snprintf(path, sizeof path, "%s/analysis.json", d), !(json = api_slurp(path)))
        api_fail(err, TC_EFAIL, "analysis: cannot read %s back", path);
    else
        api_ok(err);
    free(res);
    if (!outdir) exp_tmpdir_remove(dir);
    return json;
}

static char *analyze_stream(int nflows, size_t n, const double *time, const int *flow,
                            const double *w, double Q, const char *engine, const char *name,
                            const char *outdir, tc_error *err)
{
    if (nflows < 1 || nflows > SYM_MAX_L || (n && (!time || !flow))) /* a flow index is an int */
        return api_fail(err, TC_EINPUT, "nflows must be 1..%d, time and flow given", SYM_MAX_L),
               NULL;
    struct ana_input in = {.nflows = nflows, .n = n, .has_Q = isfinite(Q), .Q = Q};
    snprintf(in.engine, sizeof in.engine, "%s", engine);
    snprintf(in.scenario, sizeof in.scenario, "%s", name);
    in.time = malloc((n ? n : 1) * sizeof *in.time);
    in.sym = malloc((n ? n : 1) * sizeof *in.sym);
    in.w = calloc((n ? n : 1) * (size_t)nflows, sizeof *in.w);
    char *json = NULL;
    if (!in.time || !in.sym || !in.w) {
        api_fail(err, TC_ENOMEM, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        if (flow[i] < 1 || flow[i] > nflows || !isfinite(time[i]) || (i && time[i] < time[i - 1])) {
            api_fail(err, TC_EINPUT, "loss %zu: flow %d outside 1..%d, or time not ascending", i,
                     flow[i], nflows);
            goto done;
        }
        in.time[i] = time[i];
        in.sym[i] = (uint32_t)(flow[i] - 1);
    }
    if (w) memcpy(in.w, w, n * (size_t)nflows * sizeof *w);
    json = analyze(&in, outdir, err);
done:
    free(in.time);
    free(in.sym);
    free(in.w);
    return json;
}

char *tc_analyze(int nflows, size_t n, const double *time, const int *flow, const double *w,
                 double Q, const char *outdir, tc_error *err)
{
    return analyze_stream(nflows, n, time, flow, w, Q, "api", "api", outdir, err);
}

char *tc_sim_analyze(const tc_sim *s, const char *outdir, tc_error *err)
{
    const struct chaos_rec *r = &s->rec;
    const struct scenario *sc = &s->scen->sc;
    struct sc_bottleneck b;
    char why[256];
    double Q = scenario_bottleneck(sc, &b, why, sizeof why) == 0 ? b.Q : NAN;
    size_t n = r->n;
    double *t = malloc((n ? n : 1) * sizeof *t);
    int *f = malloc((n ? n : 1) * sizeof *f);
    char *json = NULL;
    if (!t || !f) {
        api_fail(err, TC_ENOMEM, "out of memory");
    } else {
        for (size_t i = 0; i < n; i++) {
            t[i] = tc_to_s(r->t[i]);
            f[i] = r->flow[i] + 1;
        }
        json = analyze_stream(r->nflows, n, t, f, r->w, Q, s->e.ops->name, sc->name, outdir, err);
    }
    free(t);
    free(f);
    return json;
}

/* cmd_lyapunov.c: `tcpchaos lyapunov SCENARIO [--bases M] [--delta D] ...`: the Lyapunov
 * exponent of the loss map. On one long reference run, M base points are cloned; at each the
 * twin's windows are displaced by |dw0| = D and |dw| is followed from loss event to loss event
 * (the reference's) until it saturates. The mean exponent per loss event, with its standard
 * error over base points, is put next to K1 of the same run (the paper: K1 = <lambda>). */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/fit.h"
#include "chaos/chaos_ana.h"
#include "chaos/workers.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"
#include "version.h"

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos lyapunov SCENARIO [options]\n"
          "Mean exponential growth of a perturbation per loss event, next to K1.\n\n"
          "  --bases M       base points (default 200)\n"
          "  --skip S        first base point, s (default 500: after the start-up transient)\n"
          "  --spacing S     between base points, s (default 90)\n"
          "  --delta D       |dw0|, packets, spread equally over the flows (default 0.01)\n"
          "  --horizon K     follow at most K loss events (default 60)\n"
          "  --saturate X    |dw| at which growth stops being measured, packets (default "
          "10)\n" CC_HELP "  -h, --help      this help\n\n"
          "Outputs in DIR: lyapunov.json, lyapunov.csv (mean ln(|dw_k|/|dw0|) per loss event k),\n"
          "bases.csv, losses.csv (reference), analysis/ (K1), lyapunov.gp/.png/.svg.\n"
          "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
          fp);
}

struct lopts {
    long bases, horizon;
    tc_time skip, spacing;
    double delta, sat;
};

struct job {
    const struct lopts *o;
    struct chaos_engine *base; /* clones of the reference at each base point */
};

/* One base point: d[k] = |dw| after the reference's k-th loss event from the base (k >= 1),
 * d[0] = |dw0|; -1 marks "not reached" (saturated before, or the run ended). */
static int task(void *ctx, size_t i, struct wp_out *out)
{
    const struct job *j = ctx;
    const struct lopts *o = j->o;
    const struct chaos_engine *b = &j->base[i];
    struct chaos_engine ref, twin;
    struct chaos_rec rr, rt;
    double dw[SC_MAX_FLOWS], *d = malloc(((size_t)o->horizon + 1) * sizeof *d);
    if (!d) return -1;
    if (b->ops->clone(&ref, b) != 0) {
        free(d);
        return -1;
    }
    if (b->ops->clone(&twin, b) != 0) {
        ref.ops->free(&ref);
        free(d);
        return -1;
    }
    chaos_rec_init(&rr, ref.nflows);
    chaos_rec_init(&rt, ref.nflows);
    ref.ops->attach(&ref, &rr);
    twin.ops->attach(&twin, &rt);
    for (int f = 0; f < ref.nflows; f++)
        dw[f] = o->delta / sqrt((double)ref.nflows);
    twin.ops->perturb(&twin, dw);
    d[0] = chaos_eng_distance(&ref, &twin, NULL);
    for (long k = 1; k <= o->horizon; k++)
        d[k] = -1;
    size_t n0 = rr.n;
    while (rr.n - n0 < (size_t)o->horizon) {
        if (ref.ops->next_loss(&ref, &rr, TC_NEVER)) break;
        twin.ops->run(&twin, ref.ops->now(&ref));
        double x = chaos_eng_distance(&ref, &twin, NULL);
        for (size_t k = rr.n - n0; k >= 1 && k <= (size_t)o->horizon && d[k] < 0; k--)
            d[k] = x; /* several losses in one instant share its distance */
        if (x >= o->sat) break;
    }
    int bad = wp_out_put(out, d, ((size_t)o->horizon + 1) * sizeof *d);
    free(d);
    ref.ops->free(&ref);
    twin.ops->free(&twin);
    chaos_rec_free(&rr);
    chaos_rec_free(&rt);
    return bad ? -1 : 0;
}

struct base_stat {
    int ok, converged, saturated;
    long n; /* loss events until saturation (or the horizon) */
    double lambda;
};

static struct base_stat base_exponent(const double *d, const struct lopts *o)
{
    struct base_stat b = {1, 0, 0, 0, NAN};
    long last = 0;
    for (long k = 1; k <= o->horizon && d[k] >= 0; k++) {
        last = k;
        if (d[k] == 0) {
            b.converged = 1; /* fell into the reference's cell: no exponent */
            return b;
        }
        if (d[k] >= o->sat) {
            b.saturated = 1;
            break;
        }
    }
    if (last == 0) {
        b.ok = 0;
        return b;
    }
    b.n = last;
    b.lambda = log(d[last] / d[0]) / (double)last;
    return b;
}

static int write_script(const char *dir, double lam, double lam_fit, double K1, double ymax)
{
    FILE *fp = chaos_gp_begin(dir, "lyapunov", "growth of |dw| per loss event, and K1");
    if (!fp) return -1;
    /* twice as far as the steepest line takes to reach saturation */
    double slope = isfinite(lam) && lam > 0 ? lam : isfinite(K1) && K1 > 0 ? K1 : 1;
    fprintf(fp,
            "set title \"mean ln(|dw_k|/|dw_0|) over base points\"\nset xlabel \"loss events k\"\n"
            "set ylabel \"<ln(|dw_k|/|dw_0|)>\"\nset key top left\nset xrange [0:%.0f]\n"
            "set yrange [-1:%.10g]\n",
            ceil(2 * ymax / slope) + 1, ymax + 1.5);
    fprintf(fp,
            "plot \"lyapunov.csv\" skip 1 using 1:2:3 with yerrorbars pt 7 ps 0.6 title "
            "\"ensemble mean (saturated points held)\", %.10g with lines lc rgb \"#888888\" dt 3 "
            "title \"saturation ln(X/|dw_0|)\"",
            ymax);
    if (isfinite(lam))
        fprintf(fp, ", %.10g * x with lines lw 1.5 title \"<lambda> k, <lambda> = %.3f\"", lam,
                lam);
    if (isfinite(lam_fit))
        fprintf(fp, ", %.10g * x with lines lw 1.5 dt 4 title \"ensemble slope %.3f\"", lam_fit,
                lam_fit);
    if (isfinite(K1))
        fprintf(fp, ", %.10g * x with lines lw 1.5 dt 2 title \"K1 k, K1 = %.3f\"", K1, K1);
    fputc('\n', fp);
    return chaos_gp_end(fp);
}

int cmd_lyapunov(int argc, char **argv)
{
    static const struct option opts[] = {{"bases", required_argument, 0, 'm'},
                                         {"skip", required_argument, 0, 's'},
                                         {"spacing", required_argument, 0, 'p'},
                                         {"delta", required_argument, 0, 'D'},
                                         {"horizon", required_argument, 0, 'k'},
                                         {"saturate", required_argument, 0, 'x'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "lyapunov");
    struct lopts o = {200, 60, 500 * TC_S, 90 * TC_S, 0.01, 10};
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r < 0) return EXIT_BADINPUT;
        if (r > 0) continue;
        int bad = 0;
        switch (c) {
        case 'm':
            bad = cc_long(&cc, "bases", optarg, 1, 1000000, &o.bases);
            break;
        case 'k':
            bad = cc_long(&cc, "horizon", optarg, 1, 100000, &o.horizon);
            break;
        case 's':
            bad = cc_time(&cc, "skip", optarg, &o.skip);
            break;
        case 'p':
            bad = cc_time(&cc, "spacing", optarg, &o.spacing);
            if (!bad && o.spacing <= 0) {
                fprintf(stderr, "tcpchaos lyapunov: --spacing: must be positive\n");
                bad = 1;
            }
            break;
        case 'D':
            bad = cc_double(&cc, "delta", optarg, 1e-300, 1e6, &o.delta);
            break;
        case 'x':
            bad = cc_double(&cc, "saturate", optarg, 1e-300, 1e9, &o.sat);
            break;
        case 'h':
            usage(stdout);
            return EXIT_OK;
        default:
            usage(stderr);
            return EXIT_BADINPUT;
        }
        if (bad) return EXIT_BADINPUT;
    }
    if (optind != argc - 1) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    /* in double first: (bases - 1) * spacing may not fit int64 ns; when it is before the end
     * it does */
    double last_s = tc_to_s(o.skip) + (double)(o.bases - 1) * tc_to_s(o.spacing);
    tc_time last =
        last_s < tc_to_s(sc.duration) ? o.skip + (tc_time)(o.bases - 1) * o.spacing : sc.duration;
    if (last >= sc.duration) {
        fprintf(stderr,
                "tcpchaos lyapunov: the last base point (%g s = --skip + (--bases - 1) * "
                "--spacing) is not before the end of the run (%g s)\n",
                last_s, tc_to_s(sc.duration));
        return EXIT_BADINPUT;
    }
    char dbuf[512];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    /* the reference: one run, cloned at every base point */
    struct chaos_engine ref;
    struct chaos_rec rr;
    if ((rc = cc_engine(&cc, &sc, &ref)) != 0) return rc;
    struct chaos_engine *bases = calloc((size_t)o.bases, sizeof *bases);
    if (!bases) {
        ref.ops->free(&ref);
        fprintf(stderr, "tcpchaos lyapunov: out of memory\n");
        return EXIT_FAIL;
    }
    chaos_rec_init(&rr, sc.nflows);
    ref.ops->attach(&ref, &rr);
    long nb = 0;
    for (; nb < o.bases; nb++) {
        ref.ops->run(&ref, o.skip + (tc_time)nb * o.spacing);
        if (ref.ops->clone(&bases[nb], &ref) != 0) break;
    }
    ref.ops->run(&ref, sc.duration);
    int fail = nb < o.bases || rr.oom;
    struct job job = {&o, bases};
    struct wp pool = {0};
    struct wp_opts wo = {cc.workers, isatty(2) && !cc.quiet, "lyapunov"};
    int prc = fail ? WP_FAILED : wp_run(&pool, (size_t)o.bases, task, &job, &wo);
    for (long i = 0; i < nb; i++)
        bases[i].ops->free(&bases[i]);
    free(bases);
    const char *engine = ref.ops->name;
    ref.ops->free(&ref);
    if (prc == WP_FAILED) {
        fprintf(stderr, "tcpchaos lyapunov: %s\n", fail ? "out of memory" : pool.err);
        wp_free(&pool);
        chaos_rec_free(&rr);
        return EXIT_FAIL;
    }
    /* statistics, in base-point order */
    size_t H = (size_t)o.horizon;
    double *sum = calloc(H + 1, sizeof *sum), *sum2 = calloc(H + 1, sizeof *sum2);
    long *cnt = calloc(H + 1, sizeof *cnt);
    struct base_stat *bs = calloc((size_t)o.bases, sizeof *bs);
    struct outdir od;
    int bad = !sum || !sum2 || !cnt || !bs;
    if (bad || outdir_begin(&od, dir) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(&od, "lyapunov");
        if (bad) fprintf(stderr, "tcpchaos lyapunov: out of memory\n");
        free(sum), free(sum2), free(cnt), free(bs);
        wp_free(&pool);
        chaos_rec_free(&rr);
        return rc;
    }
    double ls = 0, ls2 = 0;
    long nl = 0, nconv = 0, nsat = 0, ndone = 0;
    for (long i = 0; i < o.bases; i++) {
        const struct wp_result *res = &pool.res[i];
        if (!res->done || res->status != 0 || res->n != (H + 1) * sizeof(double)) continue;
        ndone++;
        const double *d = (const double *)(const void *)res->data;
        bs[i] = base_exponent(d, &o);
        if (!bs[i].ok) continue;
        if (bs[i].converged) {
            nconv++;
            continue;
        }
        nsat += bs[i].saturated;
        ls += bs[i].lambda;
        ls2 += bs[i].lambda * bs[i].lambda;
        nl++;
        /* the ensemble: a saturated base point keeps its saturated value (no drop-out bias) */
        for (long k = 1; k <= (bs[i].saturated ? o.horizon : bs[i].n); k++) {
            double y = log(d[k <= bs[i].n ? k : bs[i].n] / d[0]);
            sum[k] += y;
            sum2[k] += y * y;
            cnt[k]++;
        }
    }
    double lam = nl ? ls / (double)nl : NAN;
    double lam_se =
        nl > 1 ? sqrt((ls2 - ls * ls / (double)nl) / (double)(nl - 1) / (double)nl) : NAN;
    /* second estimate: slope of the ensemble mean over k while it is below half the
     * saturation level ln(X/|dw0|) (the linear regime) */
    double fx[4096], fy[4096], lam_fit = NAN, lam_fit_se = NAN;
    size_t nf = 0, kfit = 0;
    fx[nf] = 0, fy[nf++] = 0;
    double half = 0.5 * log(o.sat / o.delta);
    for (size_t k = 1; k <= H && nf < 4096 && cnt[k] > 0 &&
                       sum[k - 1] / (double)(cnt[k - 1] ? cnt[k - 1] : 1) < half;
         k++) {
        fx[nf] = (double)k;
        fy[nf++] = sum[k] / (double)cnt[k];
        kfit = k;
    }
    struct fit_line fl;
    if (nf >= 3 && fit_linear(fx, fy, nf, &fl) == 0) {
        lam_fit = fl.slope;
        lam_fit_se = fl.se_slope;
    }
    char path[4200], err[512] = "";
    FILE *fp = fopen(outdir_path(&od, "lyapunov.csv", path, sizeof path), "w");
    bad |= !fp;
    if (fp) {
        fprintf(fp, "k,mean_ln_growth,se,bases\n0,0,0,%ld\n", nl);
        for (size_t k = 1; k <= H; k++) {
            if (cnt[k] == 0) break;
            double m = sum[k] / (double)cnt[k];
            double se =
                cnt[k] > 1
                    ? sqrt(fmax(0, (sum2[k] - sum[k] * m) / (double)(cnt[k] - 1)) / (double)cnt[k])
                    : NAN;
            fprintf(fp, "%zu,%.10g,%.10g,%ld\n", k, m, se, cnt[k]);
        }
        bad |= fclose(fp) != 0;
    }
    fp = fopen(outdir_path(&od, "bases.csv", path, sizeof path), "w");
    bad |= !fp;
    if (fp) {
        fprintf(fp, "base,time_s,done,converged,saturated,loss_events,lambda\n");
        for (long i = 0; i < o.bases; i++)
            fprintf(fp, "%ld,%.9f,%d,%d,%d,%ld,%.10g\n", i, tc_to_s(o.skip + i * o.spacing),
                    pool.res[i].done, bs[i].converged, bs[i].saturated, bs[i].n, bs[i].lambda);
        bad |= fclose(fp) != 0;
    }
    wp_free(&pool);
    bad |= cc_write_losses(outdir_path(&od, "losses.csv", path, sizeof path), &sc, &rr, 0, rr.n);
    /* K1 of the reference, after the same start-up skip */
    size_t first = 0;
    while (first < rr.n && rr.t[first] < o.skip)
        first++;
    struct chaos_entropies ent;
    outdir_path(&od, "analysis", path, sizeof path);
    if (mkdir(path, 0777) != 0 ||
        chaos_entropies(&rr, first, rr.n, sc.name, path, cc.render, &ent, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos lyapunov: analysis: %s\n", err);
        bad = 1;
    }
    double K1 = !bad && ent.ok[1] ? ent.K[1] : NAN, K1se = !bad && ent.ok[1] ? ent.se[1] : NAN;
    bad |= write_script(od.tmp, lam, lam_fit, K1, log(o.sat / o.delta)) != 0;
    char notice[256] = "figures not rendered (--no-render)";
    int rendered = 0;
    static const char *const figs[] = {"lyapunov", NULL};
    if (!bad && cc.render) rendered = chaos_gp_render(od.tmp, figs, notice, sizeof notice);
    int complete = prc == WP_DONE;
    FILE *fj = fopen(outdir_path(&od, "lyapunov.json", path, sizeof path), "w");
    bad |= !fj;
    if (fj) {
        fprintf(fj,
                "{\n  \"program\": \"tcpchaos\", \"version\": \"%s\", \"command\": \"lyapunov\",\n"
                "  \"engine\": \"%s\",\n",
                TCPCHAOS_VERSION, engine);
        fprintf(fj, "  \"scenario\": {\"name\": \"%s\", \"hash\": \"fnv1a64:%016llx\"},\n", sc.name,
                (unsigned long long)sc.hash);
        fprintf(fj, "  \"duration_s\": %.9f, \"loss_events\": %zu,\n", tc_to_s(sc.duration), rr.n);
        fprintf(fj,
                "  \"bases\": {\"requested\": %ld, \"done\": %ld, \"converged_to_reference\": %ld, "
                "\"measured\": %ld, \"saturated\": %ld, \"first_s\": %.9f, \"spacing_s\": %.9f},\n",
                o.bases, ndone, nconv, nl, nsat, tc_to_s(o.skip), tc_to_s(o.spacing));
        fprintf(fj, "  \"delta\": %.17g, \"horizon\": %ld, \"saturate\": %.17g,\n", o.delta,
                o.horizon, o.sat);
        fprintf(fj, "  \"lambda\": {\"mean\": ");
        cc_json_num(fj, lam);
        fprintf(fj, ", \"se\": ");
        cc_json_num(fj, lam_se);
        fprintf(fj,
                ", \"per\": \"loss event\", \"definition\": \"mean over base points of "
                "ln(|dw_n|/|dw_0|)/n, n = loss events until |dw| >= saturate (or horizon)\"},\n");
        fprintf(fj, "  \"lambda_ensemble_fit\": {\"slope\": ");
        cc_json_num(fj, lam_fit);
        fprintf(fj, ", \"se\": ");
        cc_json_num(fj, lam_fit_se);
        fprintf(fj,
                ", \"k\": [0, %zu], \"definition\": \"slope of <ln(|dw_k|/|dw_0|)> (a saturated "
                "base point held at its value) vs k, below half of ln(saturate/delta)\"},\n",
                kfit);
        fprintf(fj, "  \"K1\": {\"K1\": ");
        cc_json_num(fj, K1);
        fprintf(fj, ", \"se\": ");
        cc_json_num(fj, K1se);
        fprintf(fj,
                ", \"fit_n\": [%d, %d], \"symbols\": %zu, \"from\": \"reference, losses after "
                "--skip (analysis/)\"},\n",
                bad ? 0 : ent.lo[1], bad ? 0 : ent.hi[1], bad ? (size_t)0 : ent.symbols);
        fprintf(fj, "  \"lambda_minus_K1\": ");
        cc_json_num(fj, lam - K1);
        fprintf(fj, ",\n  \"figures\": {\"rendered\": %s, \"notice\": \"%s\"},\n",
                rendered ? "true" : "false", rendered ? "" : notice);
        fprintf(fj, "  \"complete\": %s\n}\n", complete ? "true" : "false");
        bad |= fclose(fj) != 0;
    }
    free(sum), free(sum2), free(cnt), free(bs);
    chaos_rec_free(&rr);
    if (bad || outdir_commit(&od) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(&od, "lyapunov");
        if (bad) fprintf(stderr, "tcpchaos lyapunov: writing %s failed\n", dir);
        outdir_abort(&od);
        return rc;
    }
    if (!rendered && cc.render) fprintf(stderr, "tcpchaos lyapunov: %s\n", notice);
    if (!cc.quiet) {
        printf(
            "%s: %ld base points (%ld converged to the reference, %ld measured, %ld saturated)\n",
            sc.name, ndone, nconv, nl, nsat);
        printf("lambda = %.4f +- %.4f per loss event (ensemble-mean slope %.4f +- %.4f, k <= %zu); "
               "K1 = %.4f +- %.4f\n",
               lam, lam_se, lam_fit, lam_fit_se, kfit, K1, K1se);
        printf("outputs: %s/\n", dir);
    }
    return complete ? EXIT_OK : sigclean_status(); /* 128 + the signal */
}

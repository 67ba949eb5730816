/* cmd_basin.c: `tcpchaos basin SCENARIO --at T --radius R (--grid K | --samples M)`: cellular
 * chaos (paper Fig. 8). Every perturbation dw of a cube of half-side R around the state at T
 * is run until every window (reference's and twin's) has been halved, then the twin's whole
 * canonical state (core/state.h) is compared with the reference's at the same instant: equal
 * means the perturbation converged (fell in the reference's attractive cell). */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "chaos/workers.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"
#include "core/state.h"
#include "version.h"

#define NBINS 10

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos basin SCENARIO --at T --radius R (--grid K | --samples M) [options]\n"
          "Which perturbations of the windows at T vanish once every window has been halved?\n\n"
          "  --at T          base point, s (default 120)\n"
          "  --radius R      half-side of the perturbation cube, packets (default 0.002)\n"
          "  --grid K        K points per flow, K^N perturbations (default 7)\n"
          "  --samples M     M uniform random perturbations instead of a grid\n"
          "  --seed S        seed of --samples (default 1)\n"
          "  --halvings H    compare after every window was halved H times (default 1)\n" CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: basin.json, basin.csv (every perturbation), fraction.csv (converging\n"
          "fraction vs |dw|), trajectory.csv, basin.gp/.png/.svg (Fig. 8).\n"
          "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
          fp);
}

struct bopts {
    tc_time at;
    double radius;
    long grid, samples, halvings;
    uint64_t seed;
};

struct job {
    const struct bopts *o;
    const struct chaos_engine *base; /* the reference at T */
    int nflows;
};

static uint64_t splitmix(uint64_t x)
{
    uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* Perturbation i: a grid point, or the i-th sample of a counter-based generator (so the
 * perturbation of task i never depends on which worker runs it). */
static void perturbation(const struct bopts *o, int n, size_t i, double *dw)
{
    for (int f = 0; f < n; f++) {
        if (o->samples) {
            uint64_t r = splitmix(o->seed * 0x100000001b3ULL + i * (uint64_t)n + (uint64_t)f);
            dw[f] = o->radius * (2.0 * ((double)(r >> 11) * 0x1.0p-53) - 1.0);
        } else {
            long j = (long)(i % (size_t)o->grid);
            i /= (size_t)o->grid;
            dw[f] = o->grid == 1 ? 0 : o->radius * (2.0 * (double)j / (double)(o->grid - 1) - 1.0);
        }
    }
}

static int all_halved(const struct chaos_engine *e, const uint64_t *h0, long times)
{
    for (int f = 0; f < e->nflows; f++)
        if (e->ops->halvings(e, f) < h0[f] + (uint64_t)times) return 0;
    return 1;
}

struct outcome {
    int32_t converged, ended;
    double t_compare, dist;
};

static int task(void *ctx, size_t i, struct wp_out *out)
{
    const struct job *j = ctx;
    const struct chaos_engine *b = j->base;
    struct chaos_engine ref, twin;
    struct outcome oc = {0, 0, 0, 0};
    if (b->ops->clone(&ref, b) != 0) return -1;
    if (b->ops->clone(&twin, b) != 0) {
        ref.ops->free(&ref);
        return -1;
    }
    uint64_t h0[SC_MAX_FLOWS];
    for (int f = 0; f < ref.nflows; f++)
        h0[f] = ref.ops->halvings(&ref, f);
    double dw[SC_MAX_FLOWS];
    perturbation(j->o, j->nflows, i, dw);
    twin.ops->perturb(&twin, dw);
    /* step both in lockstep, instant by instant, until each has halved every window */
    while (!(all_halved(&ref, h0, j->o->halvings) && all_halved(&twin, h0, j->o->halvings))) {
        tc_time ta = ref.ops->next_time(&ref), tb = twin.ops->next_time(&twin);
        if (ta == TC_NEVER || tb == TC_NEVER) {
            oc.ended = 1;
            break;
        }
        tc_time t = ta < tb ? ta : tb;
        ref.ops->run(&ref, t);
        twin.ops->run(&twin, t);
    }
    oc.t_compare = tc_to_s(ref.ops->now(&ref));
    oc.dist = chaos_eng_distance(&ref, &twin, NULL);
    if (!oc.ended) oc.converged = ref.ops->same(&ref, &twin);
    ref.ops->free(&ref);
    twin.ops->free(&twin);
    return wp_out_put(out, &oc, sizeof oc) ? -1 : 0;
}

static int write_script(const char *dir, const struct scenario *sc, const struct bopts *o,
                        const double *w0)
{
    FILE *fp = chaos_gp_begin(dir, "basin", "paper Fig. 8: the attractive cell of the base point");
    if (!fp) return -1;
    int n = sc->nflows;
    double r = o->radius * 1.1;
    fprintf(fp, "set title \"perturbations that follow the reference after all windows halved\"\n");
    /* perturbed point = w0 + dw; columns of basin.csv: 1 task, 2.. dw, then norm, linf, conv */
    int cc = 2 + n + 2;
    if (n >= 3) {
        fprintf(fp,
                "set xlabel \"w1\"\nset ylabel \"w2\"\nset zlabel \"w3\"\nset view 60,30\n"
                "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\nset zrange [%.17g:%.17g]\n"
                "set key top left\n",
                w0[0] - r, w0[0] + r, w0[1] - r, w0[1] + r, w0[2] - r, w0[2] + r);
        fprintf(fp,
                "splot \"basin.csv\" skip 1 using (column(%d)==0 ? %.17g+$2 : 1/0):(%.17g+$3):"
                "(%.17g+$4) with points pt 6 ps 0.4 lc rgb \"#bbbbbb\" title \"diverges\", "
                "\"basin.csv\" skip 1 using (column(%d)==1 ? %.17g+$2 : 1/0):(%.17g+$3):"
                "(%.17g+$4) with points pt 7 ps 0.7 lc rgb \"#cc0000\" title \"basin of "
                "attraction\", \"trajectory.csv\" skip 1 using 2:3:4 with linespoints pt 7 "
                "ps 0.3 lw 2 lc rgb \"#00aa00\" title \"trajectory\"\n",
                cc, w0[0], w0[1], w0[2], cc, w0[0], w0[1], w0[2]);
    } else {
        int y = n >= 2 ? 3 : 2;
        double w1 = n >= 2 ? w0[1] : 0;
        fprintf(fp,
                "set xlabel \"w1\"\nset ylabel \"%s\"\nset xrange [%.17g:%.17g]\n"
                "set yrange [%.17g:%.17g]\nset key top left\n",
                n >= 2 ? "w2" : "w1", w0[0] - r, w0[0] + r, (n >= 2 ? w1 : w0[0]) - r,
                (n >= 2 ? w1 : w0[0]) + r);
        fprintf(fp,
                "plot \"basin.csv\" skip 1 using (column(%d)==0 ? %.17g+$2 : 1/0):(%.17g+$%d) "
                "with points pt 6 ps 0.4 lc rgb \"#bbbbbb\" title \"diverges\", \"basin.csv\" "
                "skip 1 using (column(%d)==1 ? %.17g+$2 : 1/0):(%.17g+$%d) with points pt 7 "
                "ps 0.7 lc rgb \"#cc0000\" title \"basin of attraction\", \"trajectory.csv\" "
                "skip 1 using 2:%d with linespoints pt 7 ps 0.3 lw 2 lc rgb \"#00aa00\" "
                "title \"trajectory\"\n",
                cc, w0[0], n >= 2 ? w1 : w0[0], y, cc, w0[0], n >= 2 ? w1 : w0[0], y, y);
    }
    return chaos_gp_end(fp);
}

/* The reference's windows at every instant they changed within 2 s around T (the green line
 * of Fig. 8). */
static void traj_row(FILE *fp, tc_time t, const double *w, int n)
{
    fprintf(fp, "%.9f", tc_to_s(t));
    for (int k = 0; k < n; k++)
        fprintf(fp, ",%.17g", w[k]);
    fputc('\n', fp);
}

static int write_trajectory(const char *path, const struct chaos_engine *base, tc_time until)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    int n = base->nflows, rc = -1;
    fprintf(fp, "time");
    for (int f = 0; f < n; f++)
        fprintf(fp, ",w%d", f + 1);
    fputc('\n', fp);
    struct chaos_engine e;
    if (base->ops->clone(&e, base) == 0) {
        double last[SC_MAX_FLOWS], w[SC_MAX_FLOWS];
        e.ops->windows(&e, last);
        traj_row(fp, e.ops->now(&e), last, n);
        for (tc_time t; (t = e.ops->next_time(&e)) != TC_NEVER && t <= until;) {
            e.ops->run(&e, t);
            e.ops->windows(&e, w);
            if (memcmp(w, last, (size_t)n * sizeof *w) == 0) continue;
            traj_row(fp, e.ops->now(&e), w, n);
            memcpy(last, w, sizeof last);
        }
        e.ops->free(&e);
        rc = 0;
    }
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : rc;
}

int cmd_basin(int argc, char **argv)
{
    static const struct option opts[] = {{"at", required_argument, 0, 'a'},
                                         {"radius", required_argument, 0, 'r'},
                                         {"grid", required_argument, 0, 'g'},
                                         {"samples", required_argument, 0, 'm'},
                                         {"seed", required_argument, 0, 'S'},
                                         {"halvings", required_argument, 0, 'H'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "basin");
    struct bopts o = {120 * TC_S, 0.002, 7, 0, 1, 1};
    long seed = 1;
    int c, have_grid = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r < 0) return EXIT_BADINPUT;
        if (r > 0) continue;
        int bad = 0;
        switch (c) {
        case 'a':
            bad = cc_time(&cc, "at", optarg, &o.at);
            break;
        case 'r':
            bad = cc_double(&cc, "radius", optarg, 0, 1e6, &o.radius);
            break;
        case 'g':
            bad = cc_long(&cc, "grid", optarg, 1, 1000000, &o.grid), have_grid = 1;
            break;
        case 'm':
            bad = cc_long(&cc, "samples", optarg, 1, 100000000, &o.samples);
            break;
        case 'S':
            bad = cc_long(&cc, "seed", optarg, 0, 1L << 62, &seed);
            break;
        case 'H':
            bad = cc_long(&cc, "halvings", optarg, 1, 1000, &o.halvings);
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
    if (have_grid && o.samples) {
        fprintf(stderr, "tcpchaos basin: --grid and --samples exclude each other\n");
        return EXIT_BADINPUT;
    }
    o.seed = (uint64_t)seed;
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    if (o.at >= sc.duration) {
        fprintf(stderr, "tcpchaos basin: --at %g s is not before the end of the run (%g s)\n",
                tc_to_s(o.at), tc_to_s(sc.duration));
        return EXIT_BADINPUT;
    }
    double ntasks_d = o.samples ? (double)o.samples : pow((double)o.grid, sc.nflows);
    if (ntasks_d > 1e8) {
        fprintf(stderr,
                "tcpchaos basin: --grid %ld with %d flows is %.3g perturbations (max 1e8)\n",
                o.grid, sc.nflows, ntasks_d);
        return EXIT_BADINPUT;
    }
    size_t ntasks = (size_t)ntasks_d;
    char dbuf[512];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct chaos_engine base;
    int erc = cc_engine(&cc, &sc, &base);
    if (erc) return erc;
    base.ops->run(&base, o.at);
    double w0[SC_MAX_FLOWS];
    base.ops->windows(&base, w0);
    struct job job = {&o, &base, sc.nflows};
    struct wp pool;
    struct wp_opts wo = {cc.workers, isatty(2) && !cc.quiet, "basin"};
    int prc = wp_run(&pool, ntasks, task, &job, &wo);
    if (prc == WP_FAILED) {
        fprintf(stderr, "tcpchaos basin: %s\n", pool.err);
        wp_free(&pool);
        base.ops->free(&base);
        return EXIT_FAIL;
    }
    struct outdir od;
    if (outdir_begin(&od, dir) != 0) {
        wp_free(&pool);
        base.ops->free(&base);
        return outdir_report(&od, "basin");
    }
    char path[4200];
    int bad = 0, n = sc.nflows;
    double rmax = o.radius * sqrt((double)n), max_conv = 0, max_conv_inf = 0;
    double min_div_inf = INFINITY, min_div = INFINITY;
    long bin_n[NBINS] = {0}, bin_c[NBINS] = {0}, nconv = 0, ndone = 0, nended = 0;
    FILE *fp = fopen(outdir_path(&od, "basin.csv", path, sizeof path), "w");
    bad |= !fp;
    if (fp) {
        fprintf(fp, "task");
        for (int f = 0; f < n; f++)
            fprintf(fp, ",dw%d", f + 1);
        fprintf(fp, ",norm,linf,converged,t_compare,dist_at_compare\n");
        for (size_t i = 0; i < ntasks; i++) {
            const struct wp_result *res = &pool.res[i];
            if (!res->done || res->status != 0 || res->n != sizeof(struct outcome)) continue;
            struct outcome oc;
            memcpy(&oc, res->data, sizeof oc);
            double dw[SC_MAX_FLOWS], nrm = 0, inf = 0;
            perturbation(&o, n, i, dw);
            fprintf(fp, "%zu", i);
            for (int f = 0; f < n; f++) {
                fprintf(fp, ",%.17g", dw[f]);
                nrm += dw[f] * dw[f];
                inf = fmax(inf, fabs(dw[f]));
            }
            nrm = sqrt(nrm);
            fprintf(fp, ",%.17g,%.17g,%d,%.9f,%.17g\n", nrm, inf, oc.converged, oc.t_compare,
                    oc.dist);
            ndone++;
            nended += oc.ended;
            if (oc.ended) continue;
            int b = rmax > 0 ? (int)(nrm / rmax * NBINS) : 0;
            b = b >= NBINS ? NBINS - 1 : b;
            bin_n[b]++;
            if (oc.converged) {
                nconv++;
                bin_c[b]++;
                max_conv = fmax(max_conv, nrm);
                max_conv_inf = fmax(max_conv_inf, inf);
            } else {
                min_div_inf = fmin(min_div_inf, inf);
                min_div = fmin(min_div, nrm);
            }
        }
        bad |= fclose(fp) != 0;
    }
    fp = fopen(outdir_path(&od, "fraction.csv", path, sizeof path), "w");
    bad |= !fp;
    if (fp) {
        fprintf(fp, "norm_lo,norm_hi,perturbations,converged,fraction\n");
        for (int b = 0; b < NBINS; b++)
            fprintf(fp, "%.10g,%.10g,%ld,%ld,%.10g\n", rmax * b / NBINS, rmax * (b + 1) / NBINS,
                    bin_n[b], bin_c[b], bin_n[b] ? (double)bin_c[b] / (double)bin_n[b] : NAN);
        bad |= fclose(fp) != 0;
    }
    tc_time tw = o.at + 2 * TC_S < sc.duration ? o.at + 2 * TC_S : sc.duration;
    bad |= write_trajectory(outdir_path(&od, "trajectory.csv", path, sizeof path), &base, tw);
    bad |= write_script(od.tmp, &sc, &o, w0);
    char notice[256] = "figures not rendered (--no-render)";
    int rendered = 0;
    static const char *const figs[] = {"basin", NULL};
    if (!bad && cc.render) rendered = chaos_gp_render(od.tmp, figs, notice, sizeof notice);
    int complete = prc == WP_DONE;
    FILE *fj = fopen(outdir_path(&od, "basin.json", path, sizeof path), "w");
    bad |= !fj;
    if (fj) {
        fprintf(fj,
                "{\n  \"program\": \"tcpchaos\", \"version\": \"%s\", \"command\": \"basin\",\n"
                "  \"engine\": \"%s\",\n",
                TCPCHAOS_VERSION, base.ops->name);
        fprintf(fj, "  \"scenario\": {\"name\": \"%s\", \"hash\": \"fnv1a64:%016llx\"},\n", sc.name,
                (unsigned long long)sc.hash);
        fprintf(fj, "  \"at_s\": %.9f, \"w_at\": [", tc_to_s(o.at));
        for (int f = 0; f < n; f++)
            fprintf(fj, "%s%.17g", f ? ", " : "", w0[f]);
        fprintf(fj, "], \"radius\": %.17g, ", o.radius);
        if (o.samples)
            fprintf(fj, "\"samples\": %ld, \"seed\": %llu, ", o.samples,
                    (unsigned long long)o.seed);
        else
            fprintf(fj, "\"grid\": %ld, ", o.grid);
        fprintf(fj, "\"halvings\": %ld,\n", o.halvings);
        fprintf(fj,
                "  \"perturbations\": %zu, \"done\": %ld, \"converged\": %ld, \"run_ended\": %ld, "
                "\"fraction\": ",
                ntasks, ndone, nconv, nended);
        cc_json_num(fj, ndone - nended > 0 ? (double)nconv / (double)(ndone - nended) : NAN);
        fprintf(fj, ",\n  \"largest_converging\": {\"norm\": ");
        cc_json_num(fj, nconv ? max_conv : NAN);
        fprintf(fj, ", \"linf\": ");
        cc_json_num(fj, nconv ? max_conv_inf : NAN);
        fprintf(fj, "},\n  \"smallest_diverging\": {\"norm\": ");
        cc_json_num(fj, min_div);
        fprintf(fj, ", \"linf\": ");
        cc_json_num(fj, min_div_inf);
        fprintf(fj, "},\n  \"fraction_vs_norm\": \"fraction.csv\",\n");
        fprintf(fj, "  \"figures\": {\"rendered\": %s, \"notice\": \"%s\"},\n",
                rendered ? "true" : "false", rendered ? "" : notice);
        fprintf(fj, "  \"complete\": %s\n}\n", complete ? "true" : "false");
        bad |= fclose(fj) != 0;
    }
    wp_free(&pool);
    base.ops->free(&base);
    if (bad || outdir_commit(&od) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(&od, "basin");
        if (bad) fprintf(stderr, "tcpchaos basin: writing %s failed\n", dir);
        outdir_abort(&od);
        return rc;
    }
    if (!rendered && cc.render) fprintf(stderr, "tcpchaos basin: %s\n", notice);
    if (!cc.quiet) {
        printf("%s: %ld of %ld perturbations (|dw|inf <= %g) converge after every window was "
               "halved %ld time(s)\n",
               sc.name, nconv, ndone - nended, o.radius, o.halvings);
        printf("largest converging |dw| = %.4g (Linf %.4g); smallest diverging |dw| = %.4g (Linf "
               "%.4g)\n",
               nconv ? max_conv : NAN, nconv ? max_conv_inf : NAN, min_div, min_div_inf);
        printf("outputs: %s/\n", dir);
    }
    return complete ? EXIT_OK : sigclean_status(); /* 128 + the signal */
}

/* cmd_butterfly.c: `tcpchaos butterfly SCENARIO --at T --delta D [--until U]`: the paper's
 * TCP butterfly effect (Fig. 2b). A reference run is cloned at T, the twin's windows get +D,
 * and both continue; we record |dw(t)|, the first loss event where the twins differ and the
 * time the dominant flow's window departs from the reference. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chaos/chaos.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "version.h"

static void usage(FILE *fp)
{
    fputs("usage: tcpchaos butterfly SCENARIO --at T --delta D [options]\n"
          "Run SCENARIO to time T, clone it, add D to the perturbed flows' cwnd_ in the twin, and\n"
          "follow both to --until.\n\n"
          "  --at T          perturbation time, s (default 120)\n"
          "  --delta D       added to each perturbed window, packets (default 0.01)\n"
          "  --until U       end of the comparison, s (default 400)\n"
          "  --flows LIST    perturbed flows, 1-based, comma-separated (default: all)\n"
          "  --dt S          sampling interval of the trajectories, s (default 0.1)\n"
          "  --depart X      the dominant flow departs when |dw| > X packets (default 1)\n" CC_HELP
          "  -h, --help      this help\n\n"
          "Outputs in DIR: butterfly.json, trajectories.csv, divergence.csv, losses_ref.csv,\n"
          "losses_twin.csv, butterfly.gp/.png/.svg (Fig. 2b), divergence.gp/.png/.svg.\n"
          "Exit status: 0 done, 1 failure, 2 bad input.\n",
          fp);
}

struct bopts {
    tc_time at, until, dt;
    double delta, depart;
    double dw[SC_MAX_FLOWS];
};

static int parse_flows(const struct cc_common *cc, const char *s, int nflows, double delta,
                       double *dw)
{
    for (int f = 0; f < nflows; f++)
        dw[f] = 0;
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", s);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        long f;
        if (cc_long(cc, "flows", tok, 1, nflows, &f) != 0) return -1;
        dw[f - 1] = delta;
    }
    return 0;
}

static void put_time(FILE *fp, tc_time t)
{
    fprintf(fp, "%.9f", tc_to_s(t));
}

/* First index where the loss streams differ (time, flow or seqno), or -1. */
static long first_difference(const struct chaos_rec *a, const struct chaos_rec *b)
{
    size_t n = a->n < b->n ? a->n : b->n;
    for (size_t i = 0; i < n; i++)
        if (a->t[i] != b->t[i] || a->flow[i] != b->flow[i] || a->seqno[i] != b->seqno[i])
            return (long)i;
    return a->n == b->n ? -1 : (long)n;
}

static int scripts(const char *dir, const struct scenario *sc, const struct bopts *o, int dom,
                   double t_depart, double t_first)
{
    FILE *fp = chaos_gp_begin(dir, "butterfly", "paper Fig. 2b: reference and perturbed windows");
    if (!fp) return -1;
    int n = sc->nflows;
    fprintf(fp,
            "set title \"butterfly effect: +%g packets at t = %g s\"\nset xlabel \"time (s)\"\n"
            "set ylabel \"cwnd (packets)\"\nset key top left\n"
            "set arrow 1 from %g, graph 0 to %g, graph 1 nohead lc rgb \"#000000\" dt 2\n"
            "set label 1 \"perturbation\" at %g, graph 0.97 left offset 0.5,0\n",
            o->delta, tc_to_s(o->at), tc_to_s(o->at), tc_to_s(o->at), tc_to_s(o->at));
    fprintf(fp, "plot ");
    for (int f = 0; f < n; f++)
        fprintf(fp,
                "%s\"trajectories.csv\" skip 1 using 1:%d with lines lw 1.5 lc %d title \"%s\", "
                "\"trajectories.csv\" skip 1 using 1:%d with lines lw 1 dt 2 lc %d title \"%s "
                "(perturbed)\"",
                f ? ", " : "", 2 + f, f + 1, sc->flows[f].name, 2 + n + f, f + 1,
                sc->flows[f].name);
    fputc('\n', fp);
    if (chaos_gp_end(fp) != 0) return -1;
    fp = chaos_gp_begin(dir, "divergence", "distance of the twins' windows, log scale");
    if (!fp) return -1;
    fprintf(fp, "set title \"|dw(t)| between the twins\"\nset xlabel \"time (s)\"\n"
                "set ylabel \"|dw| (packets)\"\nset logscale y\nset key bottom right\n");
    if (isfinite(t_first))
        fprintf(fp,
                "set arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead lc rgb \"#cc0000\" dt 2\n"
                "set label 1 \"first differing loss\" at %.9g, graph 0.05 left offset 0.5,0\n",
                t_first, t_first, t_first);
    if (isfinite(t_depart))
        fprintf(fp,
                "set arrow 2 from %.9g, graph 0 to %.9g, graph 1 nohead lc rgb \"#0000cc\" dt 2\n"
                "set label 2 \"%s departs\" at %.9g, graph 0.12 left offset 0.5,0\n",
                t_depart, t_depart, sc->flows[dom].name, t_depart);
    fprintf(fp, "plot \"divergence.csv\" skip 1 using 1:($2 > 0 ? $2 : 1/0) with lines lw 1.5 "
                "title \"|dw|\"");
    fprintf(fp,
            ", \"divergence.csv\" skip 1 using 1:(abs(column(%d)) > 0 ? abs(column(%d)) : 1/0) "
            "with lines lw 1 title \"|dw_%d| (dominant)\"\n",
            3 + dom, 3 + dom, dom + 1);
    return chaos_gp_end(fp);
}

static int experiment(const struct scenario *sc, const struct bopts *o, struct cc_common *cc,
                      struct chaos_engine *ref, const char *dir)
{
    struct chaos_engine twin;
    struct chaos_rec rr, rt;
    int n = sc->nflows, rc = EXIT_FAIL, have_twin = 0;
    chaos_rec_init(&rr, n);
    chaos_rec_init(&rt, n);
    ref->ops->attach(ref, &rr);
    struct outdir od;
    if (outdir_begin(&od, dir) != 0) {
        rc = outdir_report(&od, "butterfly");
        goto out;
    }
    char path[4200];
    FILE *ft = fopen(outdir_path(&od, "trajectories.csv", path, sizeof path), "w");
    FILE *fd = fopen(outdir_path(&od, "divergence.csv", path, sizeof path), "w");
    if (!ft || !fd) goto fail;
    fprintf(ft, "time");
    for (int f = 0; f < n; f++)
        fprintf(ft, ",w%d_ref", f + 1);
    for (int f = 0; f < n; f++)
        fprintf(ft, ",w%d_twin", f + 1);
    fprintf(fd, "time,dist");
    for (int f = 0; f < n; f++)
        fprintf(fd, ",dw%d", f + 1);
    fputc('\n', ft);
    fputc('\n', fd);
    double mean[SC_MAX_FLOWS] = {0}, dws[SC_MAX_FLOWS], dmax = 0;
    long nmean = 0;
    size_t nbefore = 0;
    /* dominant-flow departure needs the samples: keep |dw_f| per sample in memory */
    size_t ns = (size_t)((o->until - o->at) / o->dt) + 2, k = 0;
    double *adw = malloc(ns * (size_t)n * sizeof *adw);
    tc_time *ts = malloc(ns * sizeof *ts);
    if (!adw || !ts) {
        free(adw), free(ts);
        goto fail;
    }
    for (tc_time t = 0;; t += o->dt) {
        if (t > o->until) t = o->until;
        int at_or_after = t >= o->at;
        if (!have_twin && t >= o->at) {
            ref->ops->run(ref, o->at);
            if (ref->ops->clone(&twin, ref) != 0 || chaos_rec_copy(&rt, &rr) != 0) {
                free(adw), free(ts);
                goto fail;
            }
            have_twin = 1;
            nbefore = rr.n;
            twin.ops->attach(&twin, &rt);
            twin.ops->perturb(&twin, o->dw);
        }
        ref->ops->run(ref, t);
        if (have_twin) twin.ops->run(&twin, t);
        const struct chaos_engine *tw = have_twin ? &twin : ref;
        double wr[SC_MAX_FLOWS], wt[SC_MAX_FLOWS];
        ref->ops->windows(ref, wr);
        tw->ops->windows(tw, wt);
        put_time(ft, t);
        for (int f = 0; f < n; f++)
            fprintf(ft, ",%.17g", wr[f]);
        for (int f = 0; f < n; f++)
            fprintf(ft, ",%.17g", wt[f]);
        fputc('\n', ft);
        if (at_or_after) {
            double d = chaos_eng_distance(ref, tw, dws);
            dmax = d > dmax ? d : dmax;
            put_time(fd, t);
            fprintf(fd, ",%.17g", d);
            for (int f = 0; f < n; f++) {
                fprintf(fd, ",%.17g", dws[f]);
                mean[f] += wr[f];
                adw[k * (size_t)n + (size_t)f] = fabs(dws[f]);
            }
            fputc('\n', fd);
            ts[k++] = t;
            nmean++;
        }
        if (t >= o->until) break;
    }
    int dom = 0;
    for (int f = 1; f < n; f++)
        if (mean[f] > mean[dom]) dom = f;
    double t_depart = NAN;
    for (size_t i = 0; i < k; i++)
        if (adw[i * (size_t)n + (size_t)dom] > o->depart) {
            t_depart = tc_to_s(ts[i]);
            break;
        }
    free(adw);
    free(ts);
    int bad = ferror(ft) || ferror(fd);
    bad |= fclose(ft) != 0;
    bad |= fclose(fd) != 0;
    ft = fd = NULL;
    long first = first_difference(&rr, &rt);
    double t_first = NAN;
    if (first >= 0) { /* the earlier of the two differing events */
        tc_time a = (size_t)first < rr.n ? rr.t[first] : TC_NEVER;
        tc_time b = (size_t)first < rt.n ? rt.t[first] : TC_NEVER;
        t_first = tc_to_s(a < b ? a : b);
    }
    bad |= cc_write_losses(outdir_path(&od, "losses_ref.csv", path, sizeof path), sc, &rr, 0,
                           rr.n) != 0;
    bad |= cc_write_losses(outdir_path(&od, "losses_twin.csv", path, sizeof path), sc, &rt, 0,
                           rt.n) != 0;
    bad |= scripts(od.tmp, sc, o, dom, t_depart, t_first) != 0;
    char notice[256] = "figures not rendered (--no-render)";
    int rendered = 0;
    static const char *const figs[] = {"butterfly", "divergence", NULL};
    if (!bad && cc->render) rendered = chaos_gp_render(od.tmp, figs, notice, sizeof notice);
    FILE *fj = fopen(outdir_path(&od, "butterfly.json", path, sizeof path), "w");
    if (!fj) goto fail;
    fprintf(fj,
            "{\n  \"program\": \"tcpchaos\", \"version\": \"%s\", \"command\": \"butterfly\",\n"
            "  \"engine\": \"%s\",\n",
            TCPCHAOS_VERSION, ref->ops->name);
    fprintf(fj, "  \"scenario\": {\"name\": \"%s\", \"hash\": \"fnv1a64:%016llx\"},\n", sc->name,
            (unsigned long long)sc->hash);
    fprintf(fj, "  \"at_s\": %.9f, \"until_s\": %.9f, \"dt_s\": %.9f, \"delta\": %.17g,\n",
            tc_to_s(o->at), tc_to_s(o->until), tc_to_s(o->dt), o->delta);
    fprintf(fj, "  \"perturbed_flows\": [");
    for (int f = 0, c = 0; f < n; f++)
        if (o->dw[f] != 0 || o->delta == 0) fprintf(fj, "%s%d", c++ ? ", " : "", f + 1);
    fprintf(fj, "],\n  \"losses_before_perturbation\": %zu,\n", nbefore);
    fprintf(fj, "  \"losses\": {\"reference\": %zu, \"twin\": %zu},\n", rr.n, rt.n);
    if (first >= 0) {
        fprintf(fj, "  \"first_differing_loss\": {\"index\": %ld, \"event\": %ld, ", first,
                first + 1);
        if ((size_t)first < rr.n)
            fprintf(fj, "\"reference\": {\"time_s\": %.9f, \"flow\": %d, \"seqno\": %d}, ",
                    tc_to_s(rr.t[first]), rr.flow[first] + 1, rr.seqno[first]);
        else
            fprintf(fj, "\"reference\": null, ");
        if ((size_t)first < rt.n)
            fprintf(fj, "\"twin\": {\"time_s\": %.9f, \"flow\": %d, \"seqno\": %d}},\n",
                    tc_to_s(rt.t[first]), rt.flow[first] + 1, rt.seqno[first]);
        else
            fprintf(fj, "\"twin\": null},\n");
    } else {
        fprintf(fj, "  \"first_differing_loss\": null,\n");
    }
    fprintf(fj, "  \"dominant_flow\": {\"flow\": %d, \"name\": \"%s\", \"mean_cwnd\": ", dom + 1,
            sc->flows[dom].name);
    cc_json_num(fj, nmean ? mean[dom] / (double)nmean : NAN);
    fprintf(fj, ", \"depart_threshold\": %.17g, \"departs_s\": ", o->depart);
    cc_json_num(fj, t_depart);
    fprintf(fj, "},\n  \"max_distance\": %.17g,\n", dmax);
    fprintf(fj, "  \"figures\": {\"rendered\": %s, \"notice\": \"%s\"},\n  \"complete\": true\n}\n",
            rendered ? "true" : "false", rendered ? "" : notice);
    bad |= ferror(fj) != 0;
    bad |= fclose(fj) != 0;
    if (bad) goto fail;
    if (outdir_commit(&od) != 0) {
        rc = outdir_report(&od, "butterfly");
        outdir_abort(&od);
        goto out;
    }
    if (!rendered && cc->render) fprintf(stderr, "tcpchaos butterfly: %s\n", notice);
    if (!cc->quiet) {
        printf("%s: +%g at t = %g s, followed to %g s\n", sc->name, o->delta, tc_to_s(o->at),
               tc_to_s(o->until));
        if (first >= 0)
            printf("first differing loss event: #%ld (reference t = %.6f s flow %d; twin t = %.6f "
                   "s flow %d)\n",
                   first + 1, (size_t)first < rr.n ? tc_to_s(rr.t[first]) : NAN,
                   (size_t)first < rr.n ? rr.flow[first] + 1 : 0,
                   (size_t)first < rt.n ? tc_to_s(rt.t[first]) : NAN,
                   (size_t)first < rt.n ? rt.flow[first] + 1 : 0);
        else
            printf("the loss streams are identical\n");
        printf("dominant flow %s departs (|dw| > %g) at %s%.3f s; max |dw| = %.4g\n",
               sc->flows[dom].name, o->depart, isfinite(t_depart) ? "" : "(never) ", t_depart,
               dmax);
        printf("outputs: %s/\n", dir);
    }
    rc = EXIT_OK;
    goto out;
fail:
    if (ft) fclose(ft);
    if (fd) fclose(fd);
    fprintf(stderr, "tcpchaos butterfly: writing %s failed\n", dir);
    outdir_abort(&od);
out:
    if (have_twin) twin.ops->free(&twin);
    chaos_rec_free(&rr);
    chaos_rec_free(&rt);
    return rc;
}

int cmd_butterfly(int argc, char **argv)
{
    static const struct option opts[] = {{"at", required_argument, 0, 'a'},
                                         {"delta", required_argument, 0, 'D'},
                                         {"until", required_argument, 0, 'u'},
                                         {"flows", required_argument, 0, 'f'},
                                         {"dt", required_argument, 0, 't'},
                                         {"depart", required_argument, 0, 'x'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "butterfly");
    struct bopts o = {
        .at = 120 * TC_S, .until = 400 * TC_S, .dt = TC_S / 10, .delta = 0.01, .depart = 1.0};
    const char *flows = NULL;
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r < 0) return EXIT_BADINPUT;
        if (r > 0) continue;
        switch (c) {
        case 'a':
            if (cc_time(&cc, "at", optarg, &o.at)) return EXIT_BADINPUT;
            break;
        case 'u':
            if (cc_time(&cc, "until", optarg, &o.until)) return EXIT_BADINPUT;
            break;
        case 't':
            if (cc_time(&cc, "dt", optarg, &o.dt) || o.dt <= 0) {
                if (o.dt <= 0) fprintf(stderr, "tcpchaos butterfly: --dt: must be positive\n");
                return EXIT_BADINPUT;
            }
            break;
        case 'D':
            if (cc_double(&cc, "delta", optarg, -1e6, 1e6, &o.delta)) return EXIT_BADINPUT;
            break;
        case 'x':
            if (cc_double(&cc, "depart", optarg, 0, 1e9, &o.depart)) return EXIT_BADINPUT;
            break;
        case 'f':
            flows = optarg;
            break;
        case 'h':
            usage(stdout);
            return EXIT_OK;
        default:
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (optind != argc - 1) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    if (o.until > sc.duration) o.until = sc.duration;
    if (o.at >= o.until) {
        fprintf(stderr, "tcpchaos butterfly: --at %g s must be before --until/the end, %g s\n",
                tc_to_s(o.at), tc_to_s(o.until));
        return EXIT_BADINPUT;
    }
    if ((o.until - o.at) / o.dt > 100000000) {
        fprintf(stderr, "tcpchaos butterfly: --dt: too many samples\n");
        return EXIT_BADINPUT;
    }
    if (flows) {
        if (parse_flows(&cc, flows, sc.nflows, o.delta, o.dw) != 0) return EXIT_BADINPUT;
    } else {
        for (int f = 0; f < sc.nflows; f++)
            o.dw[f] = o.delta;
    }
    char dbuf[512];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct chaos_engine ref;
    if ((rc = cc_engine(&cc, &sc, &ref)) != 0) return rc;
    rc = experiment(&sc, &o, &cc, &ref, dir);
    ref.ops->free(&ref);
    return rc;
}

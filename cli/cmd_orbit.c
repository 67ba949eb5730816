/* cmd_orbit.c: `tcpchaos orbit SCENARIO [--ics K] [--max-events M] [--clock integer|ns2]`:
 * exact periodic orbits from K initial conditions (chaos/chaos_orbit.h), run over the worker
 * pool, whether the period depends on them, and the Grebogi-Ott-Yorke cell-count estimate. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "chaos/chaos_ana.h"
#include "chaos/chaos_orbit.h"
#include "chaos/workers.h"
#include "cli/chaos_cli.h"
#include "cli/cli.h"
#include "core/sigclean.h"
#include "version.h"

#define MAX_ICS 256

static void usage(FILE *fp)
{
    fputs(
        "usage: tcpchaos orbit SCENARIO [options]\n"
        "Exact periodic-orbit detection: hash the whole relative state at every loss instant,\n"
        "confirm the first recurrence by full comparison and by one more period.\n\n"
        "  --ics K           initial conditions (start times, initial windows; default 5)\n"
        "  --max-events M    give up after M loss events per condition (default 200000)\n"
        "  --clock MODE      'integer' (exact integer-time clock, default) or 'ns2' (ns-2.35's\n"
        "                    double clock: recurrences of the integer state need not persist)\n"
        "  --hash-bits B     hash width (default 64; fewer forces collisions: for tests)\n"
        "  --keep-states     confirm from stored states instead of replaying (for tests)\n" CC_HELP
        "  -h, --help        this help\n\n"
        "Outputs in DIR: orbit.json, orbits.csv, words.csv, losses.csv (condition 0),\n"
        "section.csv + orbit.gp/.png/.svg, analysis/ (entropies for the GOY estimate).\n"
        "Exit status: 0 done, 1 failure, 2 bad input, 128+N on signal N (partial, marked).\n",
        fp);
}

struct job {
    const struct scenario *base;
    struct orbit_opts oo;
};

/* Initial condition k: 0 is the scenario itself; k > 0 shifts flow f's start by
 * 0.1 s * (k(2f+3) mod 17) and sets every windowInit_ to 1 + k mod 4. */
static void ic_scenario(const struct scenario *base, int k, struct scenario *sc)
{
    *sc = *base;
    if (k == 0) return;
    for (int f = 0; f < sc->nflows; f++) {
        sc->flows[f].start += (tc_time)((k * (2 * f + 3)) % 17) * (TC_S / 10);
        sc->flows[f].tcp.windowInit_ = 1 + k % 4;
    }
}

struct wire {
    int32_t found, confirmed, oom, nflows;
    uint64_t first_point, points, transient, period, collisions, state_words, n;
    int64_t t_first, t_period;
};

static int put_rec(struct wp_out *out, const struct chaos_rec *r)
{
    size_t n = r->n, nf = (size_t)r->nflows;
    return wp_out_put(out, r->t, n * sizeof *r->t) ||
           wp_out_put(out, r->flow, n * sizeof *r->flow) ||
           wp_out_put(out, r->dir, n * sizeof *r->dir) ||
           wp_out_put(out, r->seqno, n * sizeof *r->seqno) ||
           wp_out_put(out, r->w, n * nf * sizeof *r->w);
}

static int task(void *ctx, size_t k, struct wp_out *out)
{
    const struct job *j = ctx;
    struct scenario *sc = malloc(sizeof *sc);
    if (!sc) return -1;
    ic_scenario(j->base, (int)k, sc);
    struct orbit_result r;
    int rc = orbit_find(sc, &j->oo, &r);
    struct wire w = {r.found,  r.confirmed, r.oom || rc != 0, r.rec.nflows, r.first_point,
                     r.points, r.transient, r.period,         r.collisions, r.state_words,
                     r.rec.n,  r.t_first,   r.t_period};
    int bad = wp_out_put(out, &w, sizeof w) || put_rec(out, &r.rec);
    orbit_result_free(&r);
    free(sc);
    return bad ? -1 : 0;
}

struct ic {
    struct wire w;
    struct chaos_rec rec;
    size_t rot; /* least rotation of the periodic word */
    int cls;    /* index of the first condition with the same cycle word */
};

static int unpack(const struct wp_result *res, struct ic *ic)
{
    memset(ic, 0, sizeof *ic);
    if (!res->done || res->status != 0 || res->n < sizeof ic->w) return -1;
    memcpy(&ic->w, res->data, sizeof ic->w);
    size_t n = ic->w.n, nf = (size_t)ic->w.nflows;
    size_t need = sizeof ic->w + n * (8 + 2 + 2 + 4 + 8 * nf);
    if (res->n != need) return -1;
    const unsigned char *p = res->data + sizeof ic->w;
    chaos_rec_init(&ic->rec, (int)nf);
    ic->rec.t = malloc((n ? n : 1) * 8);
    ic->rec.flow = malloc((n ? n : 1) * 2);
    ic->rec.dir = malloc((n ? n : 1) * 2);
    ic->rec.seqno = malloc((n ? n : 1) * 4);
    ic->rec.w = malloc((n ? n : 1) * 8 * nf);
    if (!ic->rec.t || !ic->rec.flow || !ic->rec.dir || !ic->rec.seqno || !ic->rec.w) return -1;
    memcpy(ic->rec.t, p, n * 8), p += n * 8;
    memcpy(ic->rec.flow, p, n * 2), p += n * 2;
    memcpy(ic->rec.dir, p, n * 2), p += n * 2;
    memcpy(ic->rec.seqno, p, n * 4), p += n * 4;
    memcpy(ic->rec.w, p, n * 8 * nf);
    ic->rec.n = ic->rec.cap = n;
    return 0;
}

static int same_word(const struct ic *a, const struct ic *b)
{
    if (!a->w.found || !b->w.found || a->w.period != b->w.period) return 0;
    size_t l = a->w.period;
    const int16_t *x = a->rec.flow + a->w.transient, *y = b->rec.flow + b->w.transient;
    for (size_t k = 0; k < l; k++)
        if (x[(a->rot + k) % l] != y[(b->rot + k) % l]) return 0;
    return 1;
}

static size_t rotation(const struct ic *ic)
{
    size_t l = ic->w.period;
    uint8_t *s = malloc(l ? l : 1);
    if (!s) return 0;
    for (size_t k = 0; k < l; k++)
        s[k] = (uint8_t)ic->rec.flow[ic->w.transient + k];
    size_t r = orbit_least_rotation(s, l);
    free(s);
    return r;
}

static void json_ic(FILE *fp, const struct scenario *base, int k, const struct ic *ic, int last)
{
    struct scenario *sc = malloc(sizeof *sc);
    if (!sc) return;
    ic_scenario(base, k, sc);
    fprintf(fp, "    {\"ic\": %d, \"start_s\": [", k);
    for (int f = 0; f < sc->nflows; f++)
        fprintf(fp, "%s%.9g", f ? ", " : "", tc_to_s(sc->flows[f].start));
    fprintf(fp, "], \"windowInit\": [");
    for (int f = 0; f < sc->nflows; f++)
        fprintf(fp, "%s%.9g", f ? ", " : "", sc->flows[f].tcp.windowInit_);
    const struct wire *w = &ic->w;
    fprintf(fp, "],\n     \"found\": %s, \"confirmed\": %s, \"loss_events\": %llu,\n",
            w->found ? "true" : "false", w->confirmed ? "true" : "false", (unsigned long long)w->n);
    if (w->found)
        fprintf(fp,
                "     \"transient\": {\"losses\": %llu, \"instants\": %llu, \"seconds\": %.9f},\n"
                "     \"period\": {\"losses\": %llu, \"instants\": %llu, \"seconds\": %.9f},\n"
                "     \"same_cycle_as_ic\": %d, ",
                (unsigned long long)w->transient, (unsigned long long)w->first_point + 1,
                tc_to_s(w->t_first), (unsigned long long)w->period, (unsigned long long)w->points,
                tc_to_s(w->t_period), ic->cls);
    else
        fprintf(fp, "     \"transient\": null, \"period\": null, \"same_cycle_as_ic\": null, ");
    fprintf(fp, "\"hash_collisions\": %llu, \"state_words\": %llu}%s\n",
            (unsigned long long)w->collisions, (unsigned long long)w->state_words, last ? "" : ",");
    free(sc);
}

static int write_section(const char *path, const struct ic *ic)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const struct chaos_rec *r = &ic->rec;
    fprintf(fp, "time,flow");
    for (int f = 0; f < r->nflows; f++)
        fprintf(fp, ",w%d", f + 1);
    fprintf(fp, ",periodic\n");
    size_t end = ic->w.found ? ic->w.transient + ic->w.period : r->n;
    for (size_t i = 0; i < end && i < r->n; i++) {
        fprintf(fp, "%.9f,%d", tc_to_s(r->t[i]), r->flow[i] + 1);
        for (int f = 0; f < r->nflows; f++)
            fprintf(fp, ",%.17g", r->w[i * (size_t)r->nflows + (size_t)f]);
        fprintf(fp, ",%d\n", ic->w.found && i >= ic->w.transient);
    }
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

static int write_script(const char *dir, const struct ic *ic)
{
    FILE *fp = chaos_gp_begin(dir, "orbit", "the periodic orbit of condition 0 on the section");
    if (!fp) return -1;
    int pc = 3 + ic->rec.nflows, two = ic->rec.nflows > 1; /* the 'periodic' column */
    fprintf(fp,
            "set title \"periodic orbit (condition 0): period %llu loss events, transient %llu\"\n"
            "set xlabel \"%s\"\nset ylabel \"%s\"\nset key top right\n",
            (unsigned long long)ic->w.period, (unsigned long long)ic->w.transient,
            two ? "w1 at loss events (packets)" : "time (s)",
            two ? "w2 at loss events (packets)" : "w1 at loss events (packets)");
    const char *x = two ? "$3" : "$1", *y = two ? "4" : "3";
    fprintf(fp,
            "plot \"section.csv\" skip 1 using (column(%d)==0 ? %s : 1/0):%s with points pt 7 "
            "ps 0.2 lc rgb \"#bbbbbb\" title \"transient\", \"section.csv\" skip 1 using "
            "(column(%d)==1 ? %s : 1/0):%s with points pt 7 ps 0.5 lc rgb \"#cc0000\" title "
            "\"periodic orbit\"\n",
            pc, x, y, pc, x, y);
    return chaos_gp_end(fp);
}

int cmd_orbit(int argc, char **argv)
{
    static const struct option opts[] = {{"ics", required_argument, 0, 'k'},
                                         {"max-events", required_argument, 0, 'm'},
                                         {"clock", required_argument, 0, 'c'},
                                         {"hash-bits", required_argument, 0, 'b'},
                                         {"keep-states", no_argument, 0, 'K'},
                                         {"help", no_argument, 0, 'h'},
                                         CC_LONGOPTS,
                                         {0, 0, 0, 0}};
    struct cc_common cc;
    cc_init(&cc, "orbit");
    long nics = 5, maxev = 200000, bits = 64;
    int int_clock = 1, keep = 0, c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1) {
        int r = cc_option(&cc, c, optarg);
        if (r < 0) return EXIT_BADINPUT;
        if (r > 0) continue;
        switch (c) {
        case 'k':
            if (cc_long(&cc, "ics", optarg, 1, MAX_ICS, &nics)) return EXIT_BADINPUT;
            break;
        case 'm':
            if (cc_long(&cc, "max-events", optarg, 1, 100000000, &maxev)) return EXIT_BADINPUT;
            break;
        case 'b':
            if (cc_long(&cc, "hash-bits", optarg, 1, 64, &bits)) return EXIT_BADINPUT;
            break;
        case 'c':
            if (!strcmp(optarg, "integer") || !strcmp(optarg, "ns2")) {
                int_clock = !strcmp(optarg, "integer");
                break;
            }
            fprintf(stderr, "tcpchaos orbit: --clock: expected 'integer' or 'ns2', got '%s'\n",
                    optarg);
            return EXIT_BADINPUT;
        case 'K':
            keep = 1;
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
    if (cc.model) {
        fprintf(stderr,
                "tcpchaos orbit: --model: exact recurrence is not meaningful for the fluid+phase "
                "model: its windows are continuous (real-valued, coupled through the queue), so "
                "its state practically never repeats exactly; use butterfly, lyapunov or basin "
                "--model, or orbit on the packet level\n");
        return EXIT_BADINPUT;
    }
    int has_dur = 0;
    for (int i = 0; i < cc.nsets; i++)
        has_dur |= !strncmp(cc.sets[i], "duration=", 9);
    static struct scenario sc;
    int rc = cc_load(&cc, argv[optind], &sc);
    if (rc) return rc;
    if (!has_dur) /* the run must not end before the orbit is found (--max-events bounds it) */
        sc.duration = (tc_time)1000000000 * TC_S;
    char dbuf[512];
    const char *dir = cc_outdir(&cc, &sc, dbuf, sizeof dbuf);
    if (!dir) return EXIT_FAIL;
    struct job job = {&sc, {(size_t)maxev, (int)bits, int_clock, keep}};
    struct wp pool;
    struct wp_opts wo = {cc.workers, isatty(2) && !cc.quiet, "orbit"};
    int prc = wp_run(&pool, (size_t)nics, task, &job, &wo);
    if (prc == WP_FAILED) {
        fprintf(stderr, "tcpchaos orbit: %s\n", pool.err);
        wp_free(&pool);
        return EXIT_FAIL;
    }
    struct ic *ics = calloc((size_t)nics, sizeof *ics);
    struct outdir od;
    if (!ics || outdir_begin(&od, dir) != 0) {
        int rc = ics ? outdir_report(&od, "orbit") : EXIT_FAIL;
        if (!ics) fprintf(stderr, "tcpchaos orbit: out of memory\n");
        free(ics);
        wp_free(&pool);
        return rc;
    }
    int complete = prc == WP_DONE, have = 0;
    for (long k = 0; k < nics; k++) {
        int ok = unpack(&pool.res[k], &ics[k]) == 0;
        if (!ok && pool.res[k].done) {
            fprintf(stderr, "tcpchaos orbit: condition %ld failed (out of memory?)\n", k);
            complete = 0;
        }
        ics[k].w.found &= ok;
        have |= ok;
        ics[k].cls = (int)k;
        if (ics[k].w.found) {
            ics[k].rot = rotation(&ics[k]);
            for (long q = 0; q < k; q++)
                if (same_word(&ics[q], &ics[k])) {
                    ics[k].cls = (int)q;
                    break;
                }
        }
    }
    wp_free(&pool);
    char path[4200], err[512] = "";
    int bad = 0;
    /* entropies (for GOY) from condition 0's loss stream, transient and cycle together */
    struct chaos_entropies ent;
    memset(&ent, 0, sizeof ent);
    int have_ent = 0;
    if (!have) {
        ent.K[0] = ent.K[2] = NAN;
    } else if (ics[0].rec.n > 1) {
        outdir_path(&od, "analysis", path, sizeof path);
        bad |= mkdir(path, 0777) != 0;
        if (!bad && chaos_entropies(&ics[0].rec, 0, ics[0].rec.n, sc.name, path, cc.render, &ent,
                                    err, sizeof err) == 0)
            have_ent = ent.ok[0] && ent.ok[2];
        else
            fprintf(stderr, "tcpchaos orbit: analysis: %s\n", err);
    }
    double lsum = 0;
    int nfound = 0, same_period = 1, same_cycle = 1;
    for (long k = 0; k < nics; k++) {
        if (!ics[k].w.found) {
            same_period = same_cycle = 0;
            continue;
        }
        lsum += (double)ics[k].w.period;
        nfound++;
        same_period &= ics[k].w.period == ics[0].w.period;
        same_cycle &= ics[k].cls == 0;
    }
    double lbar = nfound ? lsum / nfound : NAN;
    double expo = have_ent ? ent.K[0] / ent.K[2] : NAN;
    double N = have_ent && nfound ? pow(8.0 / M_PI * lbar * lbar, expo) : NAN;
    double expo_w = have_ent && ent.ok0w ? ent.K0w / ent.K[2] : NAN;
    double Nw = isfinite(expo_w) && nfound ? pow(8.0 / M_PI * lbar * lbar, expo_w) : NAN;
    /* orbits.csv, words.csv */
    FILE *fc = fopen(outdir_path(&od, "orbits.csv", path, sizeof path), "w");
    FILE *fw = fopen(outdir_path(&od, "words.csv", path, sizeof path), "w");
    bad |= !fc || !fw;
    if (fc && fw) {
        fprintf(fc, "ic,found,confirmed,transient_losses,transient_s,period_losses,"
                    "period_instants,period_s,same_cycle_as_ic,hash_collisions\n");
        fprintf(fw, "ic,period,word\n");
        for (long k = 0; k < nics; k++) {
            const struct ic *ic = &ics[k];
            if (!ic->w.found) {
                fprintf(fc, "%ld,0,0,nan,nan,nan,nan,nan,nan,%llu\n", k,
                        (unsigned long long)ic->w.collisions);
                continue;
            }
            fprintf(fc, "%ld,1,%d,%llu,%.9f,%llu,%llu,%.9f,%d,%llu\n", k, ic->w.confirmed,
                    (unsigned long long)ic->w.transient, tc_to_s(ic->w.t_first),
                    (unsigned long long)ic->w.period, (unsigned long long)ic->w.points,
                    tc_to_s(ic->w.t_period), ic->cls, (unsigned long long)ic->w.collisions);
            fprintf(fw, "%ld,%llu,", k, (unsigned long long)ic->w.period);
            for (size_t q = 0; q < ic->w.period; q++)
                fputc('1' + ic->rec.flow[ic->w.transient + q], fw);
            fputc('\n', fw);
        }
    }
    if (fc) bad |= fclose(fc) != 0;
    if (fw) bad |= fclose(fw) != 0;
    char notice[256] = "";
    int rendered = 0;
    if (have && ics[0].rec.n) {
        bad |= cc_write_losses(outdir_path(&od, "losses.csv", path, sizeof path), &sc, &ics[0].rec,
                               0, ics[0].rec.n) != 0;
        bad |= write_section(outdir_path(&od, "section.csv", path, sizeof path), &ics[0]) != 0;
        bad |= write_script(od.tmp, &ics[0]) != 0;
        static const char *const figs[] = {"orbit", NULL};
        if (cc.render && !bad)
            rendered = chaos_gp_render(od.tmp, figs, notice, sizeof notice);
        else if (!cc.render)
            snprintf(notice, sizeof notice, "figures not rendered (--no-render)");
    }
    FILE *fj = fopen(outdir_path(&od, "orbit.json", path, sizeof path), "w");
    if (!fj) {
        bad = 1;
    } else {
        fprintf(fj,
                "{\n  \"program\": \"tcpchaos\", \"version\": \"%s\", \"command\": \"orbit\",\n",
                TCPCHAOS_VERSION);
        fprintf(fj, "  \"scenario\": {\"name\": \"%s\", \"hash\": \"fnv1a64:%016llx\"},\n", sc.name,
                (unsigned long long)sc.hash);
        fprintf(fj, "  \"clock\": \"%s\", \"max_events\": %ld, \"hash_bits\": %ld,\n",
                int_clock ? "integer" : "ns2", maxev, bits);
        fprintf(fj, "  \"ics\": [\n");
        for (long k = 0; k < nics; k++)
            json_ic(fj, &sc, (int)k, &ics[k], k == nics - 1);
        fprintf(fj,
                "  ],\n  \"found\": %d, \"period_independent_of_ic\": %s, "
                "\"same_cycle_for_all_ics\": %s,\n",
                nfound, nfound == nics && same_period ? "true" : "false",
                nfound == nics && same_cycle ? "true" : "false");
        fprintf(fj, "  \"cells_goy\": {\"l_mean\": ");
        cc_json_num(fj, lbar);
        fprintf(fj, ", \"K0\": ");
        cc_json_num(fj, ent.K[0]);
        fprintf(fj, ", \"K0_se\": ");
        cc_json_num(fj, ent.se[0]);
        fprintf(fj, ", \"K2\": ");
        cc_json_num(fj, ent.K[2]);
        fprintf(fj, ", \"K2_se\": ");
        cc_json_num(fj, ent.se[2]);
        fprintf(fj, ", \"fit_n\": [%d, %d], \"exponent_K0_over_K2\": ", ent.lo[0], ent.hi[0]);
        cc_json_num(fj, expo);
        fprintf(fj, ", \"N\": ");
        cc_json_num(fj, N);
        fprintf(fj, ", \"log10_N\": ");
        cc_json_num(fj, N > 0 ? log10(N) : NAN);
        fprintf(fj, ",\n    \"K2_fit_n\": [%d, %d], \"K0_over_K2_window\": ", ent.lo[2], ent.hi[2]);
        cc_json_num(fj, ent.K0w);
        fprintf(fj, ", \"K0_over_K2_window_se\": ");
        cc_json_num(fj, ent.K0w_se);
        fprintf(fj, ", \"N_same_window\": ");
        cc_json_num(fj, Nw);
        fprintf(fj, ", \"log10_N_same_window\": ");
        cc_json_num(fj, Nw > 0 ? log10(Nw) : NAN);
        fprintf(fj, ",\n    \"entropies_from\": \"condition 0, every loss event (analysis/)\"},\n");
        fprintf(fj, "  \"figures\": {\"rendered\": %s, \"notice\": \"%s\"},\n",
                rendered ? "true" : "false", notice);
        fprintf(fj, "  \"complete\": %s\n}\n", complete ? "true" : "false");
        bad |= ferror(fj) != 0;
        bad |= fclose(fj) != 0;
    }
    for (long k = 0; k < nics; k++)
        chaos_rec_free(&ics[k].rec);
    if (bad || outdir_commit(&od) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(&od, "orbit");
        if (bad) fprintf(stderr, "tcpchaos orbit: writing %s failed\n", dir);
        outdir_abort(&od);
        free(ics);
        return rc;
    }
    if (notice[0] && cc.render) fprintf(stderr, "tcpchaos orbit: %s\n", notice);
    if (!cc.quiet) {
        printf("%s: %d/%ld initial conditions periodic (clock %s)\n", sc.name, nfound, nics,
               int_clock ? "integer" : "ns2");
        printf(
            "  ic  transient(losses)  transient(s)  period(losses)  period(s)  confirmed  cycle\n");
        for (long k = 0; k < nics; k++) {
            const struct wire *w = &ics[k].w;
            if (w->found)
                printf("  %2ld  %17llu  %12.3f  %14llu  %9.3f  %9s  %5d\n", k,
                       (unsigned long long)w->transient, tc_to_s(w->t_first),
                       (unsigned long long)w->period, tc_to_s(w->t_period),
                       w->confirmed ? "yes" : "NO", ics[k].cls);
            else
                printf("  %2ld  no recurrence within %llu loss events\n", k,
                       (unsigned long long)w->n);
        }
        if (have_ent)
            printf(
                "GOY: l = %.1f, K0 = %.4f (n %d..%d), K2 = %.4f (n %d..%d): N = (8/pi l^2)^(K0/K2) "
                "= %.3g; with K0 over K2's window (%.4f): N = %.3g\n",
                lbar, ent.K[0], ent.lo[0], ent.hi[0], ent.K[2], ent.lo[2], ent.hi[2], N, ent.K0w,
                Nw);
        printf("outputs: %s/\n", dir);
    }
    free(ics);
    return complete ? EXIT_OK : sigclean_status(); /* 128 + the signal */
}

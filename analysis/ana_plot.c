/* ana_plot.c: one gnuplot script per figure (docs/figures.md), each rendering NAME.png and
 * NAME.svg from the CSV files beside it, so a figure can be restyled and redrawn by hand. */
#include "analysis/ana.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *const figures[] = {"topo",    "ks",         "renyi",        "multifractal",
                                      "section", "dimensions", "entropy_conv", "dimensions_local"};
enum { NFIG = sizeof figures / sizeof figures[0], KQ_COL = 10 };
/* An empty frame for a figure with nothing to show (gnuplot refuses a plot with no points). */
#define PLACEHOLDER "set xrange [0:1]\nset yrange [0:1]\nplot -1 "

const char *ana_gp_str(char *buf, size_t len, const char *s)
{
    size_t o = 0;
    if (len < 3) {
        if (len) buf[0] = '\0';
        return buf;
    }
    buf[o++] = '"';
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char e[8];
        int n = *p == '\\' || *p == '"' || *p == '`' ? snprintf(e, sizeof e, "\\%c", *p)
                : *p < 0x20 || *p == 0x7f            ? snprintf(e, sizeof e, "\\%03o", *p)
                                                     : (e[0] = (char)*p, 1);
        if (o + (size_t)n + 2 > len) break;
        memcpy(buf + o, e, (size_t)n);
        o += (size_t)n;
    }
    buf[o++] = '"';
    buf[o] = '\0';
    return buf;
}

FILE *ana_gp_begin(const char *dir, const char *name, const char *what)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.gp", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) return NULL;
    fprintf(fp, "# %s.gp: ", name);
    for (const char *c = what; *c; c++) /* a comment: one line whatever `what` holds */
        fputc((unsigned char)*c < 0x20 ? ' ' : *c, fp);
    fprintf(fp, "\n# Regenerate in this directory: gnuplot %s.gp\n", name);
    fprintf(fp, "set datafile separator \",\"\nset datafile missing \"nan\"\n");
    fprintf(fp,
            "do for [fmt in \"png svg\"] {\n"
            "if (fmt eq \"png\") { set terminal pngcairo size 900,675 noenhanced font "
            "\"sans,11\" } else { set terminal svg size 900,675 noenhanced font \"sans,11\" }\n"
            "set output \"%s.\".fmt\nset samples 1001\n",
            name);
    return fp;
}

int ana_gp_end(FILE *fp)
{
    fprintf(fp, "unset output\n}\n");
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

/* A column of words.csv: 1 n, 3 N(n), 10.. Kq(n) in --q order. */
static int q_col(const struct ana_opts *o, double q)
{
    for (int k = 0; k < o->nq; k++)
        if (o->q[k] == q) return KQ_COL + k;
    return 0;
}

static void inset_linear(FILE *fp, const struct ana_result *r)
{
    const struct fit_line *f = &r->sat.lin;
    fprintf(fp, "set origin 0.5,0.12\nset size 0.45,0.42\nunset logscale y\nunset title\n"
                "set xlabel \"n\"\nset ylabel \"\"\nset key top left\n");
    fprintf(fp,
            "plot \"words.csv\" skip 1 using 1:3 with points pt 7 lc 1 notitle, "
            "(x >= %d - 0.001 && x <= %d + 0.001 ? %.10g * x + %.10g : 1/0) lc 2 lw 2 title "
            "\"N(n) = %.4g n %+.4g\"\n",
            r->sat.from_n, r->sat.to_n, f->slope, f->intercept, f->slope, f->intercept);
}

static int topo(const char *dir, const struct ana_opts *o, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "topo", "number of distinct words N(n) (paper Figs. 2, 7)");
    if (!fp) return -1;
    if (r->sat.detected) fprintf(fp, "set multiplot\n");
    fprintf(fp, "set title \"Distinct words of length n\"\nset xlabel \"n\"\nset ylabel "
                "\"N(n)\"\nset logscale y\nset key top left Left reverse\n");
    fprintf(fp, "plot \"words.csv\" skip 1 using 1:3 with points pt 7 lc 1 title \"N(n)\"");
    if (r->k0.k == SYM_H_CHAO1) /* what K0 is the growth of: seen + unseen words */
        fprintf(fp,
                ", \"words.csv\" skip 1 using 1:(exp($%d)) with points pt 6 lc 3 title "
                "\"N(n) + unseen (Chao1)\"",
                KQ_COL + 2 * o->nq + 1);
    if (r->k0.ok)
        fprintf(fp,
                ", (x >= %d - 0.001 && x <= %d + 0.001 ? %.10g * %.10g**x : 1/0) lc 2 lw 2 title "
                "\"K0 = %.3f +- %.3f:  N(n) = %.3f x %.3f^n\"",
                r->k0.lo, r->k0.hi, exp(r->k0.f.intercept), exp(r->k0.f.slope), r->k0.f.slope,
                r->k0.f.se_slope, exp(r->k0.f.intercept), exp(r->k0.f.slope));
    fprintf(fp, "\n");
    if (r->sat.detected) {
        inset_linear(fp, r);
        fprintf(fp, "unset multiplot\n");
    }
    return ana_gp_end(fp);
}

static void fit_term(FILE *fp, const struct ana_fit *f, int col, const char *name, int lc)
{
    fprintf(fp, ", \"words.csv\" skip 1 using 1:%d with points pt 7 lc %d title \"%s(n)\"", col, lc,
            name);
    if (f->ok)
        fprintf(fp,
                ", (x >= %d - 0.001 && x <= %d + 0.001 ? %.10g * x + %.10g : 1/0) lc %d lw 2 title "
                "\"%s = %.3f +- %.3f:  %s(n) = %.3f n %+.3f\"",
                f->lo, f->hi, f->f.slope, f->f.intercept, lc, name, f->f.slope, f->f.se_slope, name,
                f->f.slope, f->f.intercept);
}

static int ks(const char *dir, const struct ana_opts *o, const struct ana_result *r)
{
    int col = q_col(o, 1);
    FILE *fp = ana_gp_begin(dir, "ks", "Kolmogorov-Sinai block entropy K1(n) (paper Figs. 5, 8)");
    if (!fp) return -1;
    fprintf(fp, "set title \"Shannon block entropy\"\nset xlabel \"n\"\nset ylabel \"K1(n)\"\n"
                "set key bottom right\n");
    if (col) {
        fprintf(fp, "plot 1/0 notitle");
        fit_term(fp, &r->kq[col - KQ_COL], col, "K1", 1);
        fprintf(fp, "\n");
    } else {
        fprintf(fp, "set label 1 \"q = 1 not in --q\" at graph 0.5,0.5 center\n" PLACEHOLDER
                    "notitle\n");
    }
    return ana_gp_end(fp);
}

static int renyi(const char *dir, const struct ana_opts *o, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "renyi", "Renyi block entropies Kq(n) for every q");
    if (!fp) return -1;
    fprintf(fp, "set title \"Renyi block entropies\"\nset xlabel \"n\"\nset ylabel "
                "\"Kq(n)\"\nset key bottom right\nplot 1/0 notitle");
    for (int k = 0; k < o->nq; k++) {
        char name[32];
        snprintf(name, sizeof name, "K%g", o->q[k]);
        fit_term(fp, &r->kq[k], KQ_COL + k, name, k + 1);
    }
    fprintf(fp, "\n");
    return ana_gp_end(fp);
}

static int multifractal(const char *dir, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "multifractal", "symbol probabilities P(x) (paper Fig. 6)");
    if (!fp) return -1;
    fprintf(fp,
            "set title \"Probability of words of length %d\"\nset xlabel \"x = sum (S_i - 1) "
            "L^-i\"\nset ylabel \"P(x)\"\nset xrange [0:1]\nset yrange [0:*]\n"
            "plot \"multifractal.csv\" skip 1 using 1:2 with impulses lc 1 notitle\n",
            r->mf_n);
    return ana_gp_end(fp);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int section2(FILE *fp, const struct ana_input *in, const struct ana_result *r, int every)
{
    /* Inset: a small square around the point of median w1, to show the fine structure
     * (Fig. 9); a data point, so the square is never empty. */
    size_t first = r->skipped, pick = 0;
    double *w1 = malloc(r->m * sizeof *w1);
    if (!w1) return -1;
    for (size_t i = 0; i < r->m; i++)
        w1[i] = in->w[(first + i) * 2];
    qsort(w1, r->m, sizeof *w1, cmp_double);
    double med = w1[r->m / 2];
    free(w1);
    while (pick < r->m && in->w[(first + pick) * 2] != med)
        pick++;
    double cx = med, cy = in->w[(first + pick) * 2 + 1];
    double h = r->extent > 0 ? r->extent / 40 : 1;
    fprintf(fp, "set multiplot\nset title \"Poincare section (2 flows)\"\nset xlabel \"w1\"\n"
                "set ylabel \"w2\"\nset key bottom left\nset size ratio -1\n");
    fprintf(fp,
            "set object 1 rectangle from %.10g,%.10g to %.10g,%.10g fs empty border lc "
            "rgb \"black\"\n",
            cx - h, cy - h, cx + h, cy + h);
    fprintf(fp,
            "plot \"section.csv\" skip 1 every %d using 4:5:2 with points pt 7 ps 0.3 lc "
            "variable notitle",
            every);
    if (r->has_Q)
        fprintf(fp,
                ", (x <= %.10g ? %.10g - x : 1/0) lc rgb \"magenta\" lw 1 title \"w1 + w2 = "
                "Q = %.4g\"",
                r->Q, r->Q, r->Q);
    fprintf(fp,
            "\nunset object 1\nset origin 0.52,0.5\nset size 0.4,0.4\nunset title\n"
            "set xlabel \"\"\nset ylabel \"\"\nset xrange [%.10g:%.10g]\nset yrange "
            "[%.10g:%.10g]\n",
            cx - h, cx + h, cy - h, cy + h);
    fprintf(fp, "plot \"section.csv\" skip 1 using 4:5:2 with points pt 7 ps 0.3 lc variable "
                "notitle");
    if (r->has_Q) fprintf(fp, ", %.10g - x lc rgb \"magenta\" notitle", r->Q);
    fprintf(fp, "\nunset multiplot\nunset xrange\nunset yrange\n");
    return 0;
}

static int section3(FILE *fp, const struct ana_result *r, int every)
{
    fprintf(fp, "set title \"Poincare section: windows at loss events, colour = losing flow\"\n"
                "set xlabel \"w1\"\nset ylabel \"w2\"\nset zlabel \"w3\"\nset view 60,45\n"
                "set ticslevel 0\n");
    if (r->has_Q) {
        double Q = r->Q;
        fprintf(fp, "set xrange [0:%.10g]\nset yrange [0:%.10g]\nset zrange [0:%.10g]\n", Q, Q, Q);
        fprintf(fp,
                "set object 1 polygon from %.10g,0,0 to 0,%.10g,0 to 0,0,%.10g to %.10g,0,0 "
                "fc rgb \"pink\" fs transparent solid 0.35 border lc rgb \"magenta\"\n",
                Q, Q, Q, Q);
        fprintf(fp, "set label 1 \"loss surface w1 + w2 + w3 = Q = %.4g\" at screen 0.02,0.04\n",
                Q);
    } else {
        fprintf(fp, "set label 1 \"loss surface unknown (no loss_surface.Q, no --Q)\" at screen "
                    "0.02,0.04\n");
    }
    fprintf(fp,
            "splot \"section.csv\" skip 1 every %d using 4:5:6:2 with points pt 7 ps 0.2 lc "
            "variable notitle\n",
            every);
    return 0;
}

static int section(const char *dir, const struct ana_input *in, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "section", "Poincare section (paper Figs. 3, 9)");
    if (!fp) return -1;
    int every = (int)(r->m / 50000) + 1; /* keep the SVG a sane size */
    int rc = 0;
    if (!in->w)
        fprintf(fp, "set label 1 \"losses.csv has the losers' windows only (--windows all)\" at "
                    "graph 0.5,0.5 center\n" PLACEHOLDER "notitle\n");
    else if (in->nflows == 2)
        rc = section2(fp, in, r, every);
    else if (in->nflows >= 3)
        rc = section3(fp, r, every);
    else
        fprintf(fp, "set label 1 \"one flow: no section\" at graph 0.5,0.5 center\n" PLACEHOLDER
                    "notitle\n");
    if (rc != 0) {
        fclose(fp);
        return -1;
    }
    return ana_gp_end(fp);
}

static void dim_term(FILE *fp, const struct ana_result *r, const struct ana_fit *f, int q)
{
    if (!f->ok) return;
    double a = log10(r->scales[f->hi].eps), b = log10(r->scales[f->lo].eps);
    double s = q == 0 ? -f->f.slope : f->f.slope;
    fprintf(fp,
            ", (x >= %.10g && x <= %.10g ? %.10g * x + %.10g : 1/0) lc %d lw 2 title \"%s = "
            "%.3f +- %.3f\"",
            a - 1e-9, b + 1e-9, s, f->f.intercept, q == 0 ? 1 : 2, q == 0 ? "D0" : "D2", f->f.slope,
            f->f.se_slope);
}

static int dimensions(const char *dir, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "dimensions", "box-counting D0 and correlation D2 (paper Fig. 4)");
    if (!fp) return -1;
    if (r->nscales == 0) {
        fprintf(fp, "set label 1 \"no section to measure\" at graph 0.5,0.5 center\n" PLACEHOLDER
                    "notitle\n");
        return ana_gp_end(fp);
    }
    fprintf(fp, "set title \"Dimensions of the section projected on sum w = const\"\n"
                "set xlabel \"log10(eps)\"\nset ylabel \"log10 N(eps),  log10 sum p_i^2\"\n"
                "set key bottom right\n");
    fprintf(fp, "plot \"dimensions.csv\" skip 1 using 3:5 with points pt 7 lc 1 title \"log10 "
                "N(eps)\", \"dimensions.csv\" skip 1 using 3:7 with points pt 5 lc 2 title "
                "\"log10 sum p_i^2\"");
    dim_term(fp, r, &r->d0, 0);
    dim_term(fp, r, &r->d2, 2);
    fprintf(fp, "\n");
    return ana_gp_end(fp);
}

/* h_q(n) = H(n+1) - H(n) against n for K0 (ln N) and every q: a converged entropy is a
 * plateau; the reported plateau is drawn over the differences it averages (n = lo..hi-1). */
static int entropy_conv(const char *dir, const struct ana_opts *o, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "entropy_conv", "convergence of h(n) = H(n+1) - H(n)");
    if (!fp) return -1;
    fprintf(fp, "set title \"Block-entropy differences h(n) = H(n+1) - H(n)\"\nset xlabel "
                "\"n\"\nset ylabel \"h(n) (nats per symbol)\"\nset key top right\n"
                "plot 1/0 notitle");
    for (int k = -1; k < o->nq; k++) {
        if (k >= 0 && o->q[k] == 0) continue; /* same as ln N */
        const struct ana_fit *f = k < 0 ? &r->k0 : &r->kq[k];
        char name[32];
        snprintf(name, sizeof name, k < 0 ? "K0" : "K%g", k < 0 ? 0 : o->q[k]);
        int lc = k + 2;
        /* K0's h(n): of ln N(n), or of the Chao1-corrected count (the last column) */
        int col = k < 0 && f->k == SYM_H_CHAO1 ? KQ_COL + 2 * o->nq + 2 : KQ_COL + o->nq + 1 + k;
        fprintf(fp,
                ", \"words.csv\" skip 1 using 1:%d with linespoints pt 7 lc %d title \"h(n) "
                "for %s%s\"",
                col, lc, name, k < 0 && f->k == SYM_H_CHAO1 ? " (Chao1 count)" : "");
        if (f->ok)
            fprintf(fp,
                    ", (x >= %d - 0.001 && x <= %d + 0.001 ? %.10g : 1/0) lc %d lw 3 title "
                    "\"%s = %.4f +- %.4f (%s, n %d..%d)\"",
                    f->lo, f->hi - 1, f->e.plateau, lc, name, f->f.slope, f->f.se_slope,
                    f->est == SYM_EST_SLOPE ? "slope" : "plateau", f->lo, f->hi);
    }
    fprintf(fp, "\n");
    return ana_gp_end(fp);
}

/* Local slopes of log N and log S2 against log eps (between each scale and the next coarser):
 * a dimension is quoted where they are flat; the fits are drawn over their windows. */
static int dimensions_local(const char *dir, const struct ana_result *r)
{
    FILE *fp = ana_gp_begin(dir, "dimensions_local", "local slopes of the box counts");
    if (!fp) return -1;
    if (r->nscales == 0) {
        fprintf(fp, "set label 1 \"no section to measure\" at graph 0.5,0.5 center\n" PLACEHOLDER
                    "notitle\n");
        return ana_gp_end(fp);
    }
    fprintf(fp, "set title \"Local slopes: -dlog N/dlog eps and dlog S2/dlog eps\"\n"
                "set xlabel \"log10(eps)\"\nset ylabel \"local dimension\"\nset key bottom "
                "left\nplot \"dimensions.csv\" skip 1 using 3:12 with linespoints pt 7 lc 1 title "
                "\"local D0\", \"dimensions.csv\" skip 1 using 3:13 with linespoints pt 5 lc 2 "
                "title \"local D2\"");
    const struct ana_fit *f[2] = {&r->d0, &r->d2};
    for (int i = 0; i < 2; i++)
        if (f[i]->ok)
            fprintf(fp,
                    ", (x >= %.10g && x <= %.10g ? %.10g : 1/0) lc %d lw 3 title \"%s = %.3f +- "
                    "%.3f%s\"",
                    log10(r->scales[f[i]->hi].eps) - 1e-9, log10(r->scales[f[i]->lo].eps) + 1e-9,
                    f[i]->f.slope, i + 1, i ? "D2" : "D0", f[i]->f.slope, f[i]->f.se_slope,
                    f[i]->plateau_found == 0 ? " (no plateau)" : "");
    fprintf(fp, "\n");
    return ana_gp_end(fp);
}

int ana_write_scripts(const char *dir, const struct ana_opts *o, const struct ana_input *in,
                      const struct ana_result *r)
{
    if (topo(dir, o, r) || ks(dir, o, r) || renyi(dir, o, r) || multifractal(dir, r) ||
        section(dir, in, r) || dimensions(dir, r) || entropy_conv(dir, o, r) ||
        dimensions_local(dir, r))
        return -1;
    return 0;
}

/* Runs `gnuplot NAME.gp` inside dir; returns the exit status, 127 if it could not start. */
static int run_gnuplot(const char *prog, const char *dir, const char *script)
{
    pid_t pid = fork();
    if (pid < 0) return 127;
    if (pid == 0) {
        int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, 1);
            dup2(null, 2);
        }
        if (chdir(dir) != 0) _exit(126);
        execlp(prog, prog, script, (char *)NULL);
        _exit(127);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR) return 127;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

int ana_gp_render(const char *dir, const char *const *names, int n, char *notice, size_t len)
{
    const char *prog = getenv("TCPCHAOS_GNUPLOT");
    if (!prog || !*prog) prog = "gnuplot";
    for (int i = 0; i < n; i++) {
        char script[256];
        snprintf(script, sizeof script, "%s.gp", names[i]);
        int st = run_gnuplot(prog, dir, script);
        if (st == 127) {
            snprintf(notice, len,
                     "%s not found: data and gnuplot scripts written, figures not rendered", prog);
            return 0;
        }
        if (st != 0) {
            snprintf(notice, len, "%s failed on %s (status %d): figures incomplete", prog, script,
                     st);
            return 0;
        }
    }
    notice[0] = '\0';
    return 1;
}

int ana_render(const char *dir, struct ana_result *r)
{
    return ana_gp_render(dir, figures, NFIG, r->notice, sizeof r->notice);
}

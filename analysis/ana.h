/* ana.h: `tcpchaos analyze`: read a run directory (docs/formats.md), measure everything the
 * paper measures (docs/analysis.md) and write DIR/analysis/ (docs/figures.md). */
#ifndef TC_ANA_H
#define TC_ANA_H

#include <stdio.h>
#include <stddef.h>
#include <stdint.h>

#include "analysis/frac.h"
#include "analysis/psec.h"
#include "analysis/sym.h"
#include "analysis/sym_est.h"
#include "analysis/sym_fit.h"

#define ANA_MAX_SCALES 40
#define ANA_BOOT_DEFAULT 100 /* bootstrap replicates */
/* Grids in a bootstrap replicate of the box counts: the anchored one only (8 times cheaper than
 * the FRAC_GRIDS of the estimate; on paper-3tcp its standard deviations are within 25 % of 8
 * grids'). */
#define FRAC_BOOT_GRIDS 1

/* The loss-event stream and what summary.json says about the bottleneck. */
struct ana_input {
    int nflows;    /* L: w1..wN columns */
    size_t n;      /* rows */
    double *time;  /* n */
    uint32_t *sym; /* n, flow - 1 */
    double *w;     /* n * nflows; NULL for a narrow losses.csv (the loser's window only) */
    int has_Q;     /* loss_surface.Q present */
    double Q;
    char engine[32], scenario[64];
};
/* 0; or -1 with "FILE:LINE: field 'x': why" in err (the input is bad: exit status 2). */
int ana_read_losses(const char *path, struct ana_input *in, char *err, size_t errlen);
/* 0 read, 1 no such file (err says so), -1 malformed. */
int ana_read_summary(const char *path, struct ana_input *in, char *err, size_t errlen);
void ana_input_free(struct ana_input *in);
/* A run directory's DIR/losses.csv and DIR/summary.json (optional: *no_summary = 1 when it is
 * absent). 0; or -1 with the file's message in err (bad input: exit status 2). */
int ana_read_dir(const char *dir, struct ana_input *in, int *no_summary, char *err, size_t errlen);
/* Loss events at or after time skip: the symbols an analysis with --skip skip has. */
size_t ana_input_count_from(const struct ana_input *in, double skip);

struct ana_opts {
    double skip;       /* seconds of transient dropped */
    int nmax;          /* longest word */
    int fit_n[2];      /* user word-length window, {0,0}: auto */
    double fit_eps[2]; /* user eps window, {0,0}: auto */
    double q[SYM_MAX_Q];
    int nq;
    int has_Q; /* --Q given */
    double Q;
    int mf_n;          /* word length of the P(x) figure */
    int est;           /* entropies: enum sym_estimator (default plateau) */
    int k0_h;          /* K0 of: SYM_H_CHAO1 (default) or SYM_H_LNN (the words seen) */
    int scales;        /* eps values, halving from extent/2 */
    size_t min_match;  /* period detection: agreement beyond one period */
    int render;        /* run gnuplot */
    int boot;          /* bootstrap replicates (0: none) */
    size_t boot_block; /* 0: automatic */
    uint64_t boot_seed;
};
void ana_opts_default(struct ana_opts *o);

/* A measured number. f is what is reported: f.slope the value, f.se_slope its error (for an
 * entropy: the window spread and the fit error combined with the bootstrap's), f.intercept. */
struct ana_fit {
    int ok;
    struct fit_line f;
    int lo, hi; /* window: word lengths, or scale indices */
    int user;
    /* entropies only: both estimators over the window, and the paper's own window */
    int est;                  /* enum sym_estimator: which of e gave f */
    int k;                    /* the block entropy: sym_block_h's k */
    int search_lo, search_hi; /* automatic: the window searched for a plateau */
    int plateau_found;        /* 0: h(n) has no plateau in it; lo..hi = the whole search window */
    struct sym_est e;         /* plateau of h(n) and slope of H(n) over lo..hi */
    int paper_ok, paper_hi;
    struct fit_line paper; /* slope of H(n) over n = 1..paper_hi (the paper's 12) */
    /* errors: se_window the window's (plateau spread, or GSL's slope error); se_boot the
     * moving-block bootstrap's standard deviation (NaN: not made); f.se_slope combines them in
     * quadrature. alt_/paper_se_boot: the other estimator's and the paper window's. */
    double se_window, se_boot, alt_se_boot, paper_se_boot;
    /* every reasonable window of the search window (sym_window_spread) and the largest distance
     * of one from the reported value, folded into se_window for an automatic window */
    struct sym_spread ws;
    double ws_dev;
    double se_fit; /* dimensions: GSL's standard error of the log-log slope */
};

/* Moving-block bootstrap settings and what was done (sym_boot.h). */
struct ana_boot {
    int replicates;      /* 0: no bootstrap */
    size_t block;        /* symbols per block (entropies) */
    size_t points_block; /* section points per block (dimensions), 0: not made */
    int len;             /* longest word resampled */
    uint64_t seed;
};

struct ana_result {
    size_t events, skipped, m; /* rows, rows before --skip, symbols analysed */
    int L, nb;
    struct sym_block blocks[64];
    struct ana_fit k0;            /* ln N(n) vs n */
    struct ana_fit kq[SYM_MAX_Q]; /* Kq(n) vs n */
    struct sym_saturation sat;
    struct ana_boot boot;
    struct sym_period period;
    int mf_n;
    uint64_t mf_words;
    int has_Q;
    double Q;
    const char *Q_source;
    struct psec_stats sums;
    int pdim; /* projected dimension, 0: no section */
    double extent;
    int nscales;
    struct frac_scale scales[ANA_MAX_SCALES];
    struct ana_fit d0, d2;
    int rendered;
    char notice[256];
};

/* The whole command on a parsed input: writes every output into outdir (a temporary
 * directory). 0, or -1 with err set (runtime failure). */
int ana_run(const struct ana_opts *o, const struct ana_input *in, const char *outdir,
            struct ana_result *r, char *err, size_t errlen);

/* Outputs (ana_out.c, ana_plot.c). */
int ana_write_json(const char *path, const struct ana_opts *o, const struct ana_input *in,
                   const struct ana_result *r);
int ana_write_scripts(const char *dir, const struct ana_opts *o, const struct ana_input *in,
                      const struct ana_result *r);
/* Renders every script with gnuplot; 1 rendered, 0 not (r->notice says why). */
int ana_render(const char *dir, struct ana_result *r);
/* A gnuplot script DIR/NAME.gp that renders NAME.png and NAME.svg (the CSV conventions of every
 * figure); write the plot commands, then ana_gp_end (0, or -1 on a write error). */
FILE *ana_gp_begin(const char *dir, const char *name, const char *what);
int ana_gp_end(FILE *fp);
/* s as a gnuplot string literal, quotes included, in buf; what every figure writer puts a name
 * (a flow's, a sweep axis's key or value) into a script with. Inside double quotes gnuplot runs
 * `...` as a shell command and a " or a newline ends the string, so \ " ` are escaped and
 * control bytes written as octal escapes: any name shows as it is and can neither break nor
 * extend the script; plain text comes out as "text". A short buf cuts at a whole escape;
 * ANA_GP_STR_LEN(n) bytes always hold a string of n bytes. */
const char *ana_gp_str(char *buf, size_t len, const char *s);
#define ANA_GP_STR_LEN(n) (4 * (n) + 3)
/* Run `gnuplot NAME.gp` in dir for each of n names ($TCPCHAOS_GNUPLOT overrides the program).
 * 1 all rendered; 0 with a one-line notice (gnuplot missing or failing). */
int ana_gp_render(const char *dir, const char *const *names, int n, char *notice, size_t len);

#endif

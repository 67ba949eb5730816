/* exp_orbit.h: exact periodic orbits from several initial conditions (the detection itself is
 * chaos_orbit.h), run over the worker pool; whether the period depends on the initial
 * condition, and the Grebogi-Ott-Yorke estimate of the number of cells,
 * N = (8/pi l^2)^(K0/K2), with the entropies of condition 0's loss stream. */
#ifndef TC_EXP_ORBIT_H
#define TC_EXP_ORBIT_H

#include "chaos/chaos_ana.h"
#include "chaos/chaos_orbit.h"
#include "chaos/exp.h"

#define ORBIT_MAX_ICS 256

struct orbit_exp_opts {
    long ics;               /* initial conditions, 1..ORBIT_MAX_ICS */
    struct orbit_opts find; /* max_events, hash_bits, int_clock, keep_states */
    const char *anadir;     /* analysis/ of condition 0 goes here (NULL: a temporary dir) */
    int anarender;
};

struct orbit_ic {
    int ok;     /* the condition's result arrived intact */
    int failed; /* it arrived broken (out of memory in the worker?) */
    int found, confirmed;
    size_t n; /* loss events simulated */
    size_t first_point, points, transient, period, collisions, state_words;
    tc_time t_first, t_period;
    struct chaos_rec rec; /* its losses */
    size_t rot;           /* least rotation of the periodic word */
    int cls;              /* the first condition with the same cycle word */
};

struct orbit_exp_result {
    long nics;
    struct orbit_ic *ic; /* nics */
    int have;            /* some condition's result arrived */
    int nfound, same_period, same_cycle;
    struct chaos_entropies ent; /* of condition 0's stream (transient and cycle) */
    int have_ent;
    char ana_err[512]; /* why the entropies failed, if they did ("" otherwise) */
    double l_mean, expo, N, expo_w, N_w;
    int complete;
};

void orbit_exp_defaults(struct orbit_exp_opts *o); /* 5 conditions, 200000 events, integer clock */
/* Initial condition k of base: 0 is the scenario itself; k > 0 shifts flow f's start by
 * 0.1 s * (k(2f+3) mod 17) and sets every windowInit_ to 1 + k mod 4. */
void orbit_ic_scenario(const struct scenario *base, int k, struct scenario *sc);
int orbit_exp_run(const struct scenario *sc, const struct orbit_exp_opts *o,
                  const struct exp_ctl *ctl, struct orbit_exp_result *r, char *err, size_t len);
void orbit_exp_free(struct orbit_exp_result *r);

/* Outputs: orbit.json, orbits.csv, words.csv, and for condition 0 losses.csv, section.csv,
 * orbit.gp (+ .png/.svg). 0, or -1. */
int orbit_exp_write(const char *dir, const struct scenario *sc, const struct orbit_exp_opts *o,
                    const struct orbit_exp_result *r, int render, char *notice, size_t len);
int orbit_exp_write_tables(const char *orbits, const char *words, const struct orbit_exp_result *r);
int orbit_exp_write_section(const char *path, const struct orbit_ic *ic);
int orbit_exp_write_script(const char *dir, const struct orbit_ic *ic);
int orbit_exp_write_json(const char *path, const struct scenario *sc,
                         const struct orbit_exp_opts *o, const struct orbit_exp_result *r,
                         int rendered, const char *notice);

#endif

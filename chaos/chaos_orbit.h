/* chaos_orbit.h: exact periodic-orbit detection. With integer time and integer windows after
 * halving the state space is discrete, so every trajectory ends on a cycle. At the end of each
 * loss instant (a "point") the canonical state (core/state.h) is hashed; the first point j whose
 * hash was seen at an earlier point i is confirmed by a full comparison with the state at i
 * (re-simulated from the start, so nothing but hashes is kept), and the cycle is confirmed once
 * more by running one further period and comparing again. A hash hit that fails the full
 * comparison is counted as a collision and the search goes on. */
#ifndef TC_CHAOS_ORBIT_H
#define TC_CHAOS_ORBIT_H

#include <stddef.h>
#include <stdint.h>

#include "chaos/chaos.h"
#include "net/scenario.h"

struct orbit_opts {
    size_t max_events; /* give up after this many loss events */
    int hash_bits;     /* 64; fewer (tests) forces collisions the full comparison must reject */
    int int_clock;     /* run with sim.int_clock (exact integer-time dynamics) */
    int keep_states;   /* keep every serialisation in memory instead of replaying (tests) */
};

struct orbit_result {
    int found, confirmed;       /* cycle found; and it repeated over one more period */
    size_t first_point, points; /* cycle starts at loss instant i, has this many instants */
    size_t transient, period;   /* in loss events: losses up to and incl. instant i; per cycle */
    tc_time t_first, t_period;  /* time of instant i; cycle duration */
    size_t collisions;          /* hash hits rejected by full comparison */
    size_t state_words;         /* size of the serialised state at instant i */
    struct chaos_rec rec;       /* every loss, from 0 to the end of the confirming period */
    int oom;
};

int orbit_find(const struct scenario *sc, const struct orbit_opts *o, struct orbit_result *r);
void orbit_result_free(struct orbit_result *r);
/* Index of the lexicographically least rotation of s[0..n) (to compare cycles' words); the
 * smallest such index when several rotations are equal. O(n). */
size_t orbit_least_rotation(const int32_t *s, size_t n);

#endif

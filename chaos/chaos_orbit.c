/* chaos_orbit.c: state hashing at loss instants, confirmation by replay (chaos_orbit.h). */
#include "chaos/chaos_orbit.h"

#include <stdlib.h>
#include <string.h>

#include "core/state.h"

struct point {
    uint64_t hash;
    int64_t next; /* chain of points with the same table slot, -1 */
};

struct htab {
    struct point *pt;
    size_t n, cap;
    int64_t *head;
    size_t mask;
};

static int ht_grow(struct htab *h)
{
    if (h->head && h->n < h->cap && h->n * 2 < h->mask + 1) return 0;
    if (h->n == h->cap) {
        size_t c = h->cap ? h->cap * 2 : 4096;
        struct point *p = realloc(h->pt, c * sizeof *p);
        if (!p) return -1;
        h->pt = p;
        h->cap = c;
    }
    if (!h->head || h->n * 2 >= h->mask + 1) {
        size_t slots = h->mask ? (h->mask + 1) * 2 : 8192;
        int64_t *hd = malloc(slots * sizeof *hd);
        if (!hd) return -1;
        for (size_t i = 0; i < slots; i++)
            hd[i] = -1;
        free(h->head);
        h->head = hd;
        h->mask = slots - 1;
        for (size_t i = 0; i < h->n; i++) {
            size_t b = h->pt[i].hash & h->mask;
            h->pt[i].next = hd[b];
            hd[b] = (int64_t)i;
        }
    }
    return 0;
}

static void ht_free(struct htab *h)
{
    free(h->pt);
    free(h->head);
    memset(h, 0, sizeof *h);
}

/* A fresh simulation run to the end of loss instant `point` (0-based), its state into b. */
static int replay(const struct scenario *sc, int int_clock, size_t point, struct state_buf *b)
{
    struct sim s;
    struct chaos_rec rec;
    if (sim_init(&s, sc) != 0) return -1;
    s.int_clock = int_clock;
    chaos_rec_init(&rec, s.nflows);
    chaos_rec_attach(&rec, &s);
    int rc = 0;
    for (size_t k = 0; k <= point && rc == 0; k++)
        rc = chaos_next_loss(&s, &rec, TC_NEVER) ? -1 : 0;
    if (rc == 0) rc = state_serialize(&s, b);
    chaos_rec_free(&rec);
    sim_free(&s);
    return rc;
}

static uint64_t hash_of(const struct state_buf *b, int bits)
{
    uint64_t h = state_hash(b);
    return bits >= 64 ? h : h & ((1ULL << bits) - 1);
}

/* Continue s for `points` more loss instants; 0 and the state in b, or -1 (ended). */
static int advance(struct sim *s, struct chaos_rec *rec, size_t points, struct state_buf *b)
{
    for (size_t k = 0; k < points; k++)
        if (chaos_next_loss(s, rec, TC_NEVER)) return -1;
    return state_serialize(s, b);
}

/* Every serialisation kept, concatenated (keep_states). */
struct kept {
    uint64_t *v;
    size_t n, cap;
    size_t *off; /* off[k]..off[k+1]: point k */
    size_t noff, offcap;
};

static int keep(struct kept *k, const struct state_buf *b)
{
    if (k->n + b->n > k->cap) {
        size_t c = k->cap ? k->cap : 65536;
        while (c < k->n + b->n)
            c *= 2;
        uint64_t *v = realloc(k->v, c * sizeof *v);
        if (!v) return -1;
        k->v = v;
        k->cap = c;
    }
    if (k->noff + 2 > k->offcap) {
        size_t c = k->offcap ? k->offcap * 2 : 4096;
        size_t *o = realloc(k->off, c * sizeof *o);
        if (!o) return -1;
        k->off = o;
        k->offcap = c;
    }
    if (k->noff == 0) k->off[k->noff++] = 0;
    memcpy(k->v + k->n, b->v, b->n * sizeof *b->v);
    k->n += b->n;
    k->off[k->noff++] = k->n;
    return 0;
}

static int kept_equal(const struct kept *k, size_t i, const struct state_buf *b)
{
    size_t n = k->off[i + 1] - k->off[i];
    return n == b->n && memcmp(k->v + k->off[i], b->v, n * sizeof *b->v) == 0;
}

/* The state at point i equals cur? 1 yes, 0 no, -1 failure. */
static int same_as(const struct scenario *sc, const struct orbit_opts *o, const struct kept *k,
                   size_t i, const struct state_buf *cur, struct state_buf *tmp)
{
    if (o->keep_states) return kept_equal(k, i, cur);
    if (replay(sc, o->int_clock, i, tmp) != 0) return -1;
    return state_equal(tmp, cur);
}

int orbit_find(const struct scenario *sc, const struct orbit_opts *o, struct orbit_result *r)
{
    memset(r, 0, sizeof *r);
    struct sim s;
    if (sim_init(&s, sc) != 0) return -1;
    s.int_clock = o->int_clock;
    chaos_rec_init(&r->rec, s.nflows);
    chaos_rec_attach(&r->rec, &s);
    struct htab h = {0};
    struct kept kp = {0};
    struct state_buf cur, old;
    state_buf_init(&cur);
    state_buf_init(&old);
    tc_time *tpt = NULL; /* time of each point */
    size_t *npt = NULL;  /* losses up to and including each point */
    int rc = 0;
    for (size_t k = 0; !r->found; k++) {
        if (r->rec.n >= o->max_events || chaos_next_loss(&s, &r->rec, TC_NEVER)) break;
        if (ht_grow(&h) != 0 || state_serialize(&s, &cur) != 0 || r->rec.oom) {
            rc = -1;
            break;
        }
        size_t *np = realloc(npt, h.cap * sizeof *np);
        tc_time *tp = np ? realloc(tpt, h.cap * sizeof *tp) : NULL;
        if (np) npt = np;
        if (tp) tpt = tp;
        if (!np || !tp || (o->keep_states && keep(&kp, &cur) != 0)) {
            rc = -1;
            break;
        }
        npt[k] = r->rec.n;
        tpt[k] = s.now;
        uint64_t hv = hash_of(&cur, o->hash_bits);
        /* the chain runs newest first: walk it to the oldest match, the first recurrence */
        for (int64_t i = h.head[hv & h.mask]; i >= 0 && !r->found; i = h.pt[i].next) {
            if (h.pt[i].hash != hv) continue;
            int eq = same_as(sc, o, &kp, (size_t)i, &cur, &old);
            if (eq < 0) {
                rc = -1;
                break;
            }
            if (!eq) {
                r->collisions++;
                continue;
            }
            r->found = 1;
            r->first_point = (size_t)i;
            r->points = k - (size_t)i;
            r->transient = npt[i];
            r->period = npt[k] - npt[i];
            r->t_first = tpt[i];
            r->t_period = tpt[k] - tpt[i];
            r->state_words = cur.n;
        }
        if (rc) break;
        h.pt[h.n].hash = hv;
        h.pt[h.n].next = h.head[hv & h.mask];
        h.head[hv & h.mask] = (int64_t)h.n;
        h.n++;
    }
    if (rc == 0 && r->found) { /* one more period: same state, same losses */
        size_t n0 = r->rec.n;
        if (state_copy(&old, &cur) == 0 && advance(&s, &r->rec, r->points, &cur) == 0) {
            int same = state_equal(&old, &cur) && r->rec.n - n0 == r->period;
            for (size_t q = 0; same && q < r->period; q++)
                same = r->rec.flow[n0 + q] == r->rec.flow[n0 - r->period + q] &&
                       r->rec.t[n0 + q] - r->rec.t[n0 - r->period + q] == r->t_period;
            r->confirmed = same;
        }
    }
    r->oom = rc != 0;
    free(npt);
    free(tpt);
    free(kp.v);
    free(kp.off);
    ht_free(&h);
    state_buf_free(&cur);
    state_buf_free(&old);
    sim_free(&s);
    return rc;
}

void orbit_result_free(struct orbit_result *r)
{
    chaos_rec_free(&r->rec);
    memset(r, 0, sizeof *r);
}

/* The two-pointer minimum-rotation algorithm: candidates i < j, k symbols compared; the loser
 * and every start it covers are skipped, so at most 3n comparisons (a period can be millions of
 * losses). */
size_t orbit_least_rotation(const int32_t *s, size_t n)
{
    size_t i = 0, j = 1, k = 0;
    while (i < n && j < n && k < n) {
        int32_t a = s[(i + k) % n], b = s[(j + k) % n];
        if (a == b) {
            k++;
            continue;
        }
        if (a > b)
            i += k + 1;
        else
            j += k + 1;
        if (i == j) j++;
        k = 0;
    }
    return i < j ? i : j;
}

/* scoreboard.c: the SACK sender's scoreboard (tcp/scoreboard.h), with ns-2.35's ScoreBoardRQ
 * and ReassemblyQueue results, matched deliberately:
 *
 *   update      if sack_min <= last_ack: sack_min = last_ack + 1 and, if the board is not
 *               empty, everything below it is cleared ("changed" even if nothing was); then
 *               each SACK block is added (merged with what it overlaps or touches)
 *   adding      the ReassemblyQueue's rcv_nxt_ is a reference to sack_min: a block that
 *               reaches down to sack_min moves sack_min to its end
 *   next_retran the first hole at or above max(h_seqno, sack_min) that has SACKed data above
 *               it (a seqno of 0 never qualifies: ns-2 tests "> 0"); h_seqno follows it
 *   clear       the blocks and h_seqno (-1); sack_min stays */
#include "tcp/scoreboard.h"

#include <stdlib.h>
#include <string.h>

#include "core/pool.h"
#include "core/state.h"

int sb_init(struct scoreboard *sb)
{
    memset(sb, 0, sizeof *sb);
    sb->cap = 8;
    sb->b = malloc(sizeof *sb->b * (size_t)sb->cap);
    sb->h_seqno = -1;
    sb->sack_min = -1;
    return sb->b ? 0 : -1;
}

void sb_free(struct scoreboard *sb)
{
    free(sb->b);
    sb->b = NULL;
}

int sb_clone(struct scoreboard *d, const struct scoreboard *s)
{
    *d = *s;
    d->b = malloc(sizeof *d->b * (size_t)s->cap);
    if (!d->b) return -1;
    memcpy(d->b, s->b, sizeof *d->b * (size_t)s->n);
    return 0;
}

void sb_clear(struct scoreboard *sb)
{
    sb->n = 0;
    sb->h_seqno = -1;
}

static int64_t total(const struct scoreboard *sb)
{
    int64_t t = 0;
    for (int i = 0; i < sb->n; i++)
        t += sb->b[i].end - sb->b[i].start;
    return t;
}

/* ReassemblyQueue::clearto(sack_min): drop what ends at or below it, trim what straddles it */
static void clear_to(struct scoreboard *sb, int32_t seq)
{
    int k = 0;
    while (k < sb->n && sb->b[k].end <= seq)
        k++;
    memmove(sb->b, sb->b + k, sizeof *sb->b * (size_t)(sb->n - k));
    sb->n -= k;
    if (sb->n && sb->b[0].start <= seq && sb->b[0].end > seq) sb->b[0].start = seq;
}

/* ReassemblyQueue::add(start, end) as a set union, with its rcv_nxt_ (sack_min) rule */
static int add(struct scoreboard *sb, int32_t start, int32_t end)
{
    int lo = 0, hi = sb->n - 1;
    while (lo < sb->n && sb->b[lo].end < start)
        lo++; /* first block that overlaps or touches [start, end) from the left */
    while (hi >= 0 && sb->b[hi].start > end)
        hi--; /* last one that does from the right */
    if (lo <= hi && lo == hi && sb->b[lo].start <= start && end <= sb->b[lo].end) {
        if (sb->b[lo].start == start && sb->b[lo].end == end) return 0; /* exact: no-op */
        /* inside one block: ns-2 looks at the head block, not this one */
        if (sb->sack_min >= sb->b[0].start) sb->sack_min = sb->b[0].end;
        return 0;
    }
    struct sb_block m = {start, end};
    if (lo > hi) { /* no neighbour: a block of its own at lo */
        if (sb->n == sb->cap) {
            struct sb_block *nb = realloc(sb->b, sizeof *nb * (size_t)sb->cap * 2);
            if (!nb) return -1;
            sb->b = nb;
            sb->cap *= 2;
        }
        memmove(sb->b + lo + 1, sb->b + lo, sizeof *sb->b * (size_t)(sb->n - lo));
        sb->n++;
    } else { /* merge lo..hi into one */
        if (sb->b[lo].start < m.start) m.start = sb->b[lo].start;
        if (sb->b[hi].end > m.end) m.end = sb->b[hi].end;
        memmove(sb->b + lo + 1, sb->b + hi + 1, sizeof *sb->b * (size_t)(sb->n - hi - 1));
        sb->n -= hi - lo;
    }
    sb->b[lo] = m;
    if (sb->sack_min >= m.start) sb->sack_min = m.end;
    return 0;
}

int sb_update(struct scoreboard *sb, int32_t last_ack, const struct pkt_sack *blk, int nsack)
{
    int64_t old = total(sb);
    sb->changed = 0;
    if (sb->sack_min <= last_ack) {
        sb->sack_min = last_ack + 1;
        if (sb->n) {
            clear_to(sb, sb->sack_min);
            sb->changed = 1;
        }
    }
    for (int i = 0; i < nsack; i++)
        if (add(sb, blk->left[i], blk->right[i]) != 0) return -1;
    if (total(sb) != old) sb->changed = 1;
    return 0;
}

/* ReassemblyQueue::nexthole: seq itself if it is below a block, the end of the block that
 * holds it (its end included), or -1; *above: blocks above the hole (-1 if none) */
static int32_t next_hole(const struct scoreboard *sb, int32_t seq, int *above)
{
    for (int i = 0; i < sb->n; i++) {
        if (sb->b[i].start > seq) {
            *above = sb->n - i;
            return seq;
        }
        if (sb->b[i].end >= seq) {
            *above = i + 1 < sb->n ? sb->n - i - 1 : -1;
            return sb->b[i].end;
        }
    }
    *above = -1;
    return -1;
}

int32_t sb_next_retran(struct scoreboard *sb)
{
    if (sb->h_seqno < sb->sack_min) sb->h_seqno = sb->sack_min;
    int above;
    int32_t seq = next_hole(sb, sb->h_seqno, &above);
    if (seq <= 0 || above <= 0) return -1;
    if (seq > sb->h_seqno) sb->h_seqno = seq;
    return seq;
}

int32_t sb_next_unacked(const struct scoreboard *sb, int32_t seq)
{
    int above;
    return next_hole(sb, seq, &above);
}

void sb_mark_retran(struct scoreboard *sb, int32_t seq)
{
    if (seq >= sb->h_seqno) sb->h_seqno = seq + 1;
}

/* With no blocks, an h_seqno or sack_min at or below base acts as any other such value (the
 * next update resets sack_min, the next retransmission mark h_seqno): one canonical token. */
static void put_seq(struct state_walk *w, int32_t v, int32_t base, int empty)
{
    state_put_i(w, empty && v <= base ? INT64_MIN : (int64_t)v - base);
}

void sb_walk(const struct scoreboard *sb, int32_t base, struct state_walk *w)
{
    put_seq(w, sb->h_seqno, base, sb->n == 0);
    put_seq(w, sb->sack_min, base, sb->n == 0);
    state_put_i(w, sb->n);
    for (int i = 0; i < sb->n; i++) {
        state_put_i(w, sb->b[i].start - base);
        state_put_i(w, sb->b[i].end - base);
    }
}

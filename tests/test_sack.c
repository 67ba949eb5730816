/* test_sack.c: the SACK pieces in isolation, against ns-2.35's rules worked by hand:
 *
 *  - the sender's scoreboard (tcp/scoreboard.c, ns-2 ScoreBoardRQ over ReassemblyQueue):
 *    blocks merge when they overlap or touch, an update first clears below the cumulative ACK
 *    and says whether anything changed, sack_min follows a block that reaches down to it, the
 *    next retransmission is the first hole with SACKed data above it (never seqno 0);
 *  - the receiver's SACK option (tcp/sacker.c, ns-2 Sacker::append_ack): the newest block
 *    first, then the stack newest first minus what it covers, at most maxSackBlocks_, none
 *    once everything is in order;
 *  - the pool's side table: an ACK's blocks survive the pool's growth and its clone. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "core/pool.h"
#include "tcp/scoreboard.h"
#include "tcp/sink.h"

static struct pkt_sack blocks(int n, const int32_t *lr)
{
    struct pkt_sack b = {{0}, {0}};
    for (int i = 0; i < n; i++)
        b.left[i] = lr[2 * i], b.right[i] = lr[2 * i + 1];
    return b;
}

static void expect_board(const struct scoreboard *sb, int n, const int32_t *se)
{
    assert_int_equal(sb->n, n);
    for (int i = 0; i < n; i++) {
        assert_int_equal(sb->b[i].start, se[2 * i]);
        assert_int_equal(sb->b[i].end, se[2 * i + 1]);
    }
}

static void test_scoreboard(void **state)
{
    (void)state;
    struct scoreboard sb;
    assert_int_equal(sb_init(&sb), 0);
    /* cumulative ACK 9 (packet 10 lost), 11..12 and 15 arrived */
    struct pkt_sack b = blocks(2, (const int32_t[]){15, 16, 11, 13});
    assert_int_equal(sb_update(&sb, 9, &b, 2), 0);
    assert_true(sb.changed);
    assert_int_equal(sb.sack_min, 10);
    expect_board(&sb, 2, (const int32_t[]){11, 13, 15, 16});
    /* the same blocks again: nothing new, not a counted dupack */
    assert_int_equal(sb_update(&sb, 9, &b, 2), 0);
    assert_false(sb.changed);
    /* 13..14 fills the gap between the blocks: one block 11..16 */
    b = blocks(1, (const int32_t[]){13, 15});
    assert_int_equal(sb_update(&sb, 9, &b, 1), 0);
    assert_true(sb.changed);
    expect_board(&sb, 1, (const int32_t[]){11, 16});
    /* inside a block: no change */
    b = blocks(1, (const int32_t[]){12, 14});
    assert_int_equal(sb_update(&sb, 9, &b, 1), 0);
    assert_false(sb.changed);
    /* the holes: 10 (data above it), then none above 16 */
    assert_int_equal(sb_next_retran(&sb), 10);
    sb_mark_retran(&sb, 10);
    assert_int_equal(sb.h_seqno, 11);
    assert_int_equal(sb_next_retran(&sb), -1); /* 16 is a hole, but nothing SACKed above it */
    assert_int_equal(sb_next_unacked(&sb, 12), 16);
    assert_int_equal(sb_next_unacked(&sb, 10), 10);
    assert_int_equal(sb_next_unacked(&sb, 17), -1);
    /* a partial ACK to 12: everything up to 13 is cleared, the rest trimmed */
    b = blocks(1, (const int32_t[]){18, 20});
    assert_int_equal(sb_update(&sb, 12, &b, 1), 0);
    assert_true(sb.changed);
    assert_int_equal(sb.sack_min, 13);
    expect_board(&sb, 2, (const int32_t[]){13, 16, 18, 20});
    /* a block reaching down to sack_min moves it (ns-2's rcv_nxt_ reference) */
    b = blocks(1, (const int32_t[]){12, 14});
    assert_int_equal(sb_update(&sb, 12, &b, 1), 0);
    expect_board(&sb, 2, (const int32_t[]){12, 16, 18, 20});
    assert_int_equal(sb.sack_min, 16);
    /* clear: the blocks and h_seqno go, sack_min stays */
    sb_clear(&sb);
    assert_int_equal(sb.n, 0);
    assert_int_equal(sb.h_seqno, -1);
    assert_int_equal(sb.sack_min, 16);
    assert_int_equal(sb_next_retran(&sb), -1);
    /* a first packet lost: the hole at seqno 0 is never offered (ns-2 tests "> 0") */
    sb_free(&sb);
    assert_int_equal(sb_init(&sb), 0);
    b = blocks(1, (const int32_t[]){1, 3});
    assert_int_equal(sb_update(&sb, -1, &b, 1), 0);
    assert_int_equal(sb.sack_min, 0);
    assert_int_equal(sb_next_retran(&sb), -1);
    /* many disjoint blocks grow the array; a clone is independent */
    for (int32_t k = 0; k < 40; k++) {
        b = blocks(1, (const int32_t[]){10 + 3 * k, 11 + 3 * k});
        assert_int_equal(sb_update(&sb, -1, &b, 1), 0);
    }
    assert_int_equal(sb.n, 41);
    struct scoreboard c;
    assert_int_equal(sb_clone(&c, &sb), 0);
    sb_clear(&sb);
    assert_int_equal(c.n, 41);
    assert_int_equal(c.b[40].start, 10 + 3 * 39);
    sb_free(&c);
    sb_free(&sb);
}

/* data packets seqs[0..n-1] arrive in order; the ACK of the last: its blocks into *out */
static int arrive(struct sacker *a, int n, const int32_t *seqs, struct pkt_sack *out)
{
    int nb = 0;
    for (int i = 0; i < n; i++) {
        assert_int_equal(sacker_update(a, seqs[i]), 0);
        nb = sacker_append(a, seqs[i], out);
    }
    return nb;
}

static void test_sacker(void **state)
{
    (void)state;
    struct sink k = {0};
    assert_int_equal(sacker_attach(&k, 3), 0);
    struct pkt_sack b;
    /* 0..4 in order: no blocks */
    assert_int_equal(arrive(k.sack, 5, (const int32_t[]){0, 1, 2, 3, 4}, &b), 0);
    /* 5 lost; 6, 7 arrive: one block 6..7 */
    assert_int_equal(arrive(k.sack, 2, (const int32_t[]){6, 7}, &b), 1);
    assert_int_equal(b.left[0], 6);
    assert_int_equal(b.right[0], 8);
    /* 9 (8 lost too): 9..9 first, then the older 6..7 */
    assert_int_equal(arrive(k.sack, 1, (const int32_t[]){9}, &b), 2);
    assert_int_equal(b.left[0], 9);
    assert_int_equal(b.right[0], 10);
    assert_int_equal(b.left[1], 6);
    assert_int_equal(b.right[1], 8);
    /* 11, 13: four runs, three blocks at most, newest first */
    assert_int_equal(arrive(k.sack, 2, (const int32_t[]){11, 13}, &b), 3);
    assert_int_equal(b.left[0], 13);
    assert_int_equal(b.left[1], 11);
    assert_int_equal(b.left[2], 9);
    /* 8 fills the hole between 6..7 and 9: the block 6..9 covers the older ones */
    assert_int_equal(arrive(k.sack, 1, (const int32_t[]){8}, &b), 3);
    assert_int_equal(b.left[0], 6);
    assert_int_equal(b.right[0], 10);
    assert_int_equal(b.left[1], 13);
    assert_int_equal(b.left[2], 11);
    /* 5: in order up to 9, blocks 13 and 11 remain (the 6..9 block is below the ACK) */
    assert_int_equal(arrive(k.sack, 1, (const int32_t[]){5}, &b), 2);
    assert_int_equal(b.left[0], 13);
    assert_int_equal(b.left[1], 11);
    /* 10, 12: everything in order, the stack is emptied, no blocks */
    assert_int_equal(arrive(k.sack, 2, (const int32_t[]){10, 12}, &b), 0);
    assert_int_equal(arrive(k.sack, 1, (const int32_t[]){14}, &b), 0);
    /* a clone is deep */
    struct sacker *c = sacker_clone(k.sack);
    assert_non_null(c);
    sacker_free(c);
    sacker_free(k.sack);
    /* maxSackBlocks_ 1: only the newest block */
    struct sink k1 = {0};
    assert_int_equal(sacker_attach(&k1, 1), 0);
    assert_int_equal(arrive(k1.sack, 4, (const int32_t[]){0, 2, 4, 6}, &b), 1);
    assert_int_equal(b.left[0], 6);
    sacker_free(k1.sack);
    /* the ring grows as ns-2's (64 slots, doubled at next_ + 63) and still finds the edges */
    struct sink k2 = {0};
    assert_int_equal(sacker_attach(&k2, 3), 0);
    assert_int_equal(sacker_update(k2.sack, 0), 0);
    assert_int_equal(sacker_update(k2.sack, 200), 0);
    assert_int_equal(sacker_append(k2.sack, 200, &b), 1);
    assert_int_equal(b.left[0], 200);
    assert_int_equal(b.right[0], 201);
    sacker_free(k2.sack);
}

static void test_pool_side_table(void **state)
{
    (void)state;
    struct pool p;
    assert_int_equal(pool_init(&p, 4), 0);
    assert_null(p.sack); /* nothing until a SACK receiver writes */
    int32_t i = pool_get(&p);
    struct pkt_sack *e = pool_sack(&p, i);
    assert_non_null(e);
    e->left[0] = 7, e->right[0] = 9;
    for (int k = 0; k < 10; k++)
        assert_true(pool_get(&p) >= 0); /* the pool doubles: the table follows on demand */
    int32_t j = pool_get(&p);
    assert_true(j >= 4);
    assert_non_null(pool_sack(&p, j));
    assert_int_equal(p.sack[i].left[0], 7);
    struct pool c;
    assert_int_equal(pool_clone(&c, &p), 0);
    assert_ptr_not_equal(c.sack, p.sack);
    assert_int_equal(c.sack[i].right[0], 9);
    pool_free(&c);
    pool_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scoreboard),
        cmocka_unit_test(test_sacker),
        cmocka_unit_test(test_pool_side_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

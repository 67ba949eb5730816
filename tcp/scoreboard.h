/* scoreboard.h: the SACK sender's scoreboard, after ns-2.35's ScoreBoardRQ (the one
 * Agent/TCP/Sack1 uses: a shim over FullTcp's ReassemblyQueue): the packets the receiver has
 * SACKed, as disjoint, non-adjacent intervals [start, end) in packet numbers, sorted, plus the
 * next hole to retransmit (h_seqno_) and the lowest seqno the board cares about (sack_min).
 * Our own code: a sorted array where ns-2 keeps a doubly linked list, with the same results. */
#ifndef TC_SCOREBOARD_H
#define TC_SCOREBOARD_H

#include <stdint.h>

struct pkt_sack;
struct state_walk;

struct sb_block {
    int32_t start, end;
};

struct scoreboard {
    struct sb_block *b;
    int n, cap;
    int32_t h_seqno;  /* next retransmission candidate (ns-2 h_seqno_), -1 after a clear */
    int32_t sack_min; /* highest cumulative ACK seen plus one (ns-2 sack_min) */
    int changed;      /* the last update cleared or added something (ns-2 changed_) */
};

int sb_init(struct scoreboard *sb); /* -1 on OOM */
void sb_free(struct scoreboard *sb);
int sb_clone(struct scoreboard *dst, const struct scoreboard *src); /* -1 on OOM */
void sb_clear(struct scoreboard *sb);                               /* ClearScoreBoard */
/* UpdateScoreBoard(last_ack, the ACK's nsack blocks); -1 on OOM. sb->changed says whether it
 * changed the board (ns-2 CheckUpdate). */
int sb_update(struct scoreboard *sb, int32_t last_ack, const struct pkt_sack *blk, int nsack);
int32_t sb_next_retran(struct scoreboard *sb);                     /* GetNextRetran, or -1 */
int32_t sb_next_unacked(const struct scoreboard *sb, int32_t seq); /* GetNextUnacked, or -1 */
void sb_mark_retran(struct scoreboard *sb, int32_t seq);           /* MarkRetran */
/* its canonical state, seqnos relative to base (the sender's highest ACK) */
void sb_walk(const struct scoreboard *sb, int32_t base, struct state_walk *w);

#endif

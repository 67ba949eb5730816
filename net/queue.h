/* queue.h: a link direction's queue discipline behind a table of operations, as ns-2's
 * Queue::enque()/deque(): DropTail (net/droptail.c) is the first entry of net/queues.c; a new
 * discipline is one file there plus one table line.
 *
 * The link (net/link.h) keeps a direction as one ring of accepted packets whose departures are
 * fixed when they are accepted, with no per-packet events: that holds for any first-in,
 * first-out discipline, whatever it drops (DropTail, RED). The table therefore decides
 * admission and hears departures; a discipline that reorders packets (`fifo` 0) would need a
 * general dequeue path, which the link does not have yet and refuses (link_init). */
#ifndef TC_QUEUE_H
#define TC_QUEUE_H

#include <stddef.h>

struct sim;
struct linkdir;
struct lentry;
struct packet;
struct state_walk;

/* Queue/RED's parameters (ns-2.35 names and defaults, net/red.c: red_defaults). 0 for
 * thresh_/maxthresh_ and 0, -1, -2 for q_weight_ ask for ns-2's automatic settings. */
struct red_params {
    int bytes_, queue_in_bytes_, wait_, gentle_, setbit_, use_mark_p_;
    int drop_tail_, drop_front_, drop_rand_, ns1_compat_, summarystats_;
    int adaptive_, cautious_, feng_adaptive_;
    int mean_pktsize_, idle_pktsize_;
    double thresh_, maxthresh_, q_weight_, linterm_, mark_p_;
    double alpha_, beta_, interval_, targetdelay_, top_, bottom_;
};

/* One link direction's discipline and its parameters, as a scenario gives them. */
struct queue_conf {
    const struct queue_ops *ops;
    struct red_params red;
};

/* A parameter a scenario may set, by its ns-2 name, at byte offset off in struct queue_conf. */
enum queue_param_type { QP_INT, QP_DBL, QP_BOOL };
struct queue_param {
    const char *name;
    enum queue_param_type type;
    size_t off;
};

struct queue_ops {
    const char *name; /* ns-2 class, e.g. "Queue/DropTail" */
    size_t size;      /* bytes of its own state (0: none) */
    int fifo;         /* departs in arrival order (see above) */
    /* The enqueue decision: packet p arrives while `waiting` packets wait (the one on the line
     * not counted). 1: accept, 0: drop. May update the discipline's state. */
    int (*admit)(struct sim *s, struct linkdir *l, void *q, const struct packet *p, int waiting);
    /* Packet p left the queue (began serialisation) as ring entry e; may be NULL. */
    void (*dequeued)(struct sim *s, struct linkdir *l, void *q, const struct packet *p,
                     const struct lentry *e);
    int (*clone)(void *dst, const void *src); /* deep copy into dst (size bytes); may be NULL */
    void (*free)(void *q);                    /* may be NULL */
    void (*walk)(const void *q, struct state_walk *w); /* its canonical state; may be NULL */
    /* Its state from its parameters and its link direction (rate, delay, limit set); may be
     * NULL. 0, or -1. */
    int (*init)(void *q, const struct queue_conf *c, const struct linkdir *l);
    int random; /* draws from ns-2's default RNG (struct sim's rng) */
    /* Parameters: the scenario group `group` (and `reverse_group`) holds them; NULL: none. */
    const char *group;
    const struct queue_param *params;
    int nparams;
    const char *const *refused; /* ns-2 parameters of the class that are not modelled */
    int nrefused;
    void (*defaults)(struct queue_conf *c);
    /* A value not modelled: 0, or -1 with the parameter's name in *field and why. */
    int (*check)(const struct queue_conf *c, const char **field, char *why, int len);
};

/* net/queues.c: the disciplines by ns-2 name ("DropTail" or "Queue/DropTail"); NULL if none. */
const struct queue_ops *queue_find(const char *name);
/* The discipline whose scenario parameter group is `group` ("red"); NULL if none. */
const struct queue_ops *queue_find_group(const char *group);
extern const struct queue_ops droptail_ops;
extern const struct queue_ops red_ops;
/* c's discipline: a zeroed conf (a scenario built in code) is DropTail's. */
static inline const struct queue_ops *queue_conf_ops(const struct queue_conf *c)
{
    return c->ops ? c->ops : &droptail_ops;
}
/* The discipline's ns-2 defaults into c (and c->ops = ops). */
void queue_conf_defaults(struct queue_conf *c, const struct queue_ops *ops);

/* ns-2.35 DropTail::enque: drop when (packets waiting + 1) >= limit_ (the packet on the line is
 * held by LinkDelay and not counted). Inline: the link's fast path calls it directly. */
static inline int droptail_admits(int waiting, int limit)
{
    return waiting + 1 < limit;
}

#endif

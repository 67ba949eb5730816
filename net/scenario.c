/* scenario.c: libconfig scenario file -> struct scenario, with every error located as
 * FILE:LINE: field: what. Interpretation is strict: an unknown key is an error, since a typo in a
 * parameter name would otherwise silently run the wrong experiment. */
#include "net/scenario.h"

#include <errno.h>
#include <libconfig.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/pool.h" /* PKT_MAXSACK, PKT_MAX_NODES, PKT_MAX_FLOWS */
#include "core/utf8.h"
#include "net/compat.h"
#include "net/route.h"
#include "net/scen_input.h"
#include "net/scenario_impl.h"

#define ctx sc_ctx
#define fail sc_fail

int sc_fail(struct sc_ctx *c, const config_setting_t *s, const char *field, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int line = s ? config_setting_source_line(s) : 0;
    if (line <= 0) line = c->line_hint;
    if (line > 0)
        snprintf(c->err, (size_t)c->errlen, "%s:%d: %s: %s", c->file, line, field, msg);
    else
        snprintf(c->err, (size_t)c->errlen, "%s: %s: %s", c->file, field, msg);
    return -1;
}

/* ---- TCP parameters: the ns-2 names we model, and the ones we knowingly refuse ---- */

/* clang-format off */
#define TP(n, ty, own, ns2) {#n, ty, offsetof(struct tcp_params, n), own, ns2}
#define TPI(n) TP(n, TP_INT, -1, 1)
#define TPD(n) TP(n, TP_DBL, -1, 1)
#define TPB(n) TP(n, TP_BOOL, -1, 1)
#define TPF(n) TP(n, TP_FLAG, -1, 1)
static const struct tp_desc tp_table[] = {
    TPI(packetSize_),  TPD(window_),        TPD(windowInit_),     TPI(windowInitOption_),
    TPB(syn_),         TPB(delay_growth_),  TPD(tcpTick_),        TPD(minrto_),
    TPD(maxrto_),      TPD(rtxcur_init_),   TPI(srtt_init_),      TPI(rttvar_init_),
    TPI(T_SRTT_BITS),  TPI(T_RTTVAR_BITS),  TPI(rttvar_exp_),     TPI(numdupacks_),
    TPB(bugFix_),      TPI(bugfix_ss_),     TPB(precisionReduce_), TPB(rfc2988_),
    TPI(singledup_),   TPB(exitFastRetrans_), TPI(maxburst_),     TPI(maxcwnd_),
    TPD(decrease_num_), TPD(increase_num_), TPI(windowOption_),   TPB(restart_bugfix_),
    TPB(slow_start_restart_), TPI(tcpip_base_hdr_size_), TPB(useHeaders_), TPB(timerfix_),
    TPF(aggressive_maxburst_), TPI(max_ssthresh_),
    TP(boot_time_, TP_DBL, -1, 0),        /* ns-2 draws it when the agent resets */
    TP(newtimerMaxseq_, TP_BOOL, -1, 0),  /* tcpchaos's switches (ns-2.1b5 profile) */
    TP(exitedState_, TP_BOOL, TCP_RENO, 0),
    TP(newreno_changes_, TP_INT, TCP_NEWRENO, 1), TP(newreno_changes1_, TP_FLAG, TCP_NEWRENO, 1),
    TP(partial_window_deflation_, TP_FLAG, TCP_NEWRENO, 1),
    TP(exit_recovery_fix_, TP_FLAG, TCP_NEWRENO, 1),
    TP(partial_ack_, TP_BOOL, TCP_SACK1, 1),
};
_Static_assert(sizeof tp_table / sizeof tp_table[0] <= 64, "tcp_params.typed_set has 64 bits");

const struct tp_desc *tcp_param_table(size_t *n)
{
    *n = sizeof tp_table / sizeof tp_table[0];
    return tp_table;
}
/* The sender classes (enum tcp_type order), with the short names a scenario may use. */
static const char *const tcp_classes[TCP_NTYPES][2] = {
    {"Agent/TCP/Reno", "Reno"}, {"Agent/TCP", "Tahoe"}, {"Agent/TCP/Newreno", "Newreno"},
    {"Agent/TCP/Sack1", "Sack1"},
};
static const char *const tp_refused[] = {
    "timestamps_", "ecn_", "old_ecn_", "overhead_", "frto_enabled_", "sfrto_enabled_",
    "QOption_", "qs_enabled_", "control_increase_", "noFastRetrans_", "eln_", "ts_resetRTO_",
    "numdupacksFrac_", "windowThresh_", "windowConstant_", "max_connects_", "LimTransmitFix_",
    "bugFix_ack_", "bugFix_ts_", "lessCareful_", "oldCode_", "SetCWRonRetransmit_",
};
/* clang-format on */

static const char *const sink_classes[SINK_NTYPES][2] = {
    {"Agent/TCPSink", "TCPSink"},
    {"Agent/TCPSink/DelAck", "DelAck"},
    {"Agent/TCPSink/Sack1", "Sack1"},
    {"Agent/TCPSink/Sack1/DelAck", "Sack1/DelAck"},
};
/* which sink classes have DelAck's parameters (typed_set bit 1) and Sack1's (bit 2) */
static int sink_owns(enum sink_type t, int bits)
{
    int has = (t == SINK_DELACK || t == SINK_SACK1_DELACK ? 1 : 0) |
              (t == SINK_SACK1 || t == SINK_SACK1_DELACK ? 2 : 0);
    return (bits & has) == bits;
}

const char *sink_type_class(enum sink_type t)
{
    return sink_classes[t][0];
}

static void sink_params_ns2_defaults(struct sink_params *p)
{
    memset(p, 0, sizeof *p); /* Agent/TCPSink/DelAck, as `ns` prints them */
    p->interval_ = 0.1;
    p->RFC2581_immediate_ack_ = 1;
    p->SYN_immediate_ack_ = 1;
    p->maxSackBlocks_ = 3; /* Agent/TCPSink's, used by the Sack1 sinks only */
}

const char *tcp_type_class(enum tcp_type t)
{
    return tcp_classes[t][0];
}

static int tcp_type_parse(const char *name, enum tcp_type *t)
{
    for (int i = 0; i < TCP_NTYPES; i++)
        if (!strcmp(name, tcp_classes[i][0]) || !strcmp(name, tcp_classes[i][1])) {
            *t = (enum tcp_type)i;
            return 0;
        }
    return -1;
}

void tcp_params_ns2_defaults(struct tcp_params *p)
{
    /* ns-2.35 tcl/lib/ns-default.tcl, as printed by `ns` itself (Agent/TCP set ...). */
    memset(p, 0, sizeof *p);
    p->packetSize_ = 1000;
    p->window_ = 20;
    p->windowInit_ = 2;
    p->windowInitOption_ = 1;
    p->syn_ = 1;
    p->delay_growth_ = 1;
    p->tcpTick_ = 0.01;
    p->minrto_ = 0.2;
    p->maxrto_ = 60;
    p->rtxcur_init_ = 3.0;
    p->srtt_init_ = 0;
    p->rttvar_init_ = 12;
    p->T_SRTT_BITS = 3;
    p->T_RTTVAR_BITS = 2;
    p->rttvar_exp_ = 2;
    p->numdupacks_ = 3;
    p->bugFix_ = 1;
    p->bugfix_ss_ = 1;
    p->precisionReduce_ = 1;
    p->rfc2988_ = 1;
    p->singledup_ = 1;
    p->exitFastRetrans_ = 1;
    p->maxburst_ = 0;
    p->maxcwnd_ = 0;
    p->decrease_num_ = 0.5;
    p->increase_num_ = 1.0;
    p->windowOption_ = 1;
    p->restart_bugfix_ = 1;
    p->slow_start_restart_ = 1;
    p->tcpip_base_hdr_size_ = 40;
    p->useHeaders_ = 1;
    p->timerfix_ = 1;
    p->aggressive_maxburst_ = 1;
    p->max_ssthresh_ = 0;
    p->boot_time_ = -1;
    p->exitedState_ = 1;
    p->newtimerMaxseq_ = 1;
    /* Agent/TCP/Newreno (ns-2.35 prints these for `new Agent/TCP/Newreno`) */
    p->newreno_changes_ = 0;
    p->newreno_changes1_ = 1;
    p->partial_window_deflation_ = 1;
    p->exit_recovery_fix_ = 0;
}

static int get_number(const config_setting_t *s, double *v)
{
    switch (config_setting_type(s)) {
    case CONFIG_TYPE_INT:
        *v = config_setting_get_int(s);
        return 0;
    case CONFIG_TYPE_INT64:
        *v = (double)config_setting_get_int64(s);
        return 0;
    case CONFIG_TYPE_FLOAT:
        *v = config_setting_get_float(s);
        return 0;
    case CONFIG_TYPE_BOOL:
        *v = config_setting_get_bool(s);
        return 0;
    default:
        return -1;
    }
}

/* A sender class named at setting s (field f) into *t. */
static int get_type(struct ctx *c, const config_setting_t *s, const char *f, enum tcp_type *t)
{
    if (config_setting_type(s) != CONFIG_TYPE_STRING ||
        tcp_type_parse(config_setting_get_string(s), t) != 0)
        return fail(c, s, f,
                    "unknown sender type (Reno, Tahoe, Newreno, Sack1, or their ns-2 classes "
                    "Agent/TCP/Reno, Agent/TCP, Agent/TCP/Newreno, Agent/TCP/Sack1)");
    return 0;
}

/* The parameters of group g into p. The defaults group (allow_type) may name the sender class
 * with `type`; a parameter of one class only is accepted only where that class is in force. */
static int apply_tcp_group(struct ctx *c, const config_setting_t *g, const char *where,
                           struct tcp_params *p, int allow_type)
{
    char field[128];
    if (!config_setting_is_group(g))
        return fail(c, g, where, "must be a group { name = value; ... }");
    const config_setting_t *ts = config_setting_get_member(g, "type");
    if (ts) {
        snprintf(field, sizeof field, "%s.type", where);
        if (!allow_type)
            return fail(c, ts, field, "a flow's sender class is its own key: flows[i].type");
        if (get_type(c, ts, field, &p->type)) return -1;
    }
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        if (s == ts) continue;
        snprintf(field, sizeof field, "%s.%s", where, name);
        const struct tp_desc *d = NULL;
        size_t row = 0;
        for (size_t k = 0; k < sizeof tp_table / sizeof tp_table[0]; k++)
            if (!strcmp(tp_table[k].name, name)) d = &tp_table[row = k];
        if (d && d->owner >= 0 && d->owner != (int)p->type)
            return fail(c, s, field, "a parameter of %s, not of %s (the type in force here)",
                        tcp_classes[d->owner][0], tcp_classes[p->type][0]);
        if (d && d->owner >= 0) p->typed_set |= (uint64_t)1 << row;
        if (!d) {
            for (size_t k = 0; k < sizeof tp_refused / sizeof tp_refused[0]; k++)
                if (!strcmp(tp_refused[k], name))
                    return fail(c, s, field,
                                "ns-2 parameter not modelled by tcpchaos "
                                "(see docs/scenarios.md)");
            return fail(c, s, field, "unknown TCP parameter (ns-2 names, e.g. packetSize_)");
        }
        double v;
        if (get_number(s, &v) != 0)
            return fail(c, s, field, "must be a number%s", d->type >= TP_BOOL ? " or boolean" : "");
        char *base = (char *)p + d->off;
        if (d->type == TP_DBL) {
            *(double *)base = v;
        } else {
            if (v != floor(v) || fabs(v) > 2e9)
                return fail(c, s, field, "must be an integer, got %g", v);
            *(int *)base = (int)v;
        }
    }
    return 0;
}

static int check_tcp(struct ctx *c, const config_setting_t *s, const char *where,
                     const struct tcp_params *p)
{
    char f[128];
#define REQ(cond, name, ...)                                                                       \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            snprintf(f, sizeof f, "%s.%s", where, name);                                           \
            return fail(c, s, f, __VA_ARGS__);                                                     \
        }                                                                                          \
    } while (0)
    REQ(p->packetSize_ > 0 && p->packetSize_ <= 65535, "packetSize_", "must be in 1..65535 bytes");
    REQ(p->window_ >= 1, "window_", "must be at least 1 packet");
    REQ(p->windowInit_ >= 1, "windowInit_", "must be at least 1 packet");
    REQ(p->windowInitOption_ == 1 || p->windowInitOption_ == 2, "windowInitOption_",
        "must be 1 or 2");
    REQ(p->tcpTick_ > 0 && p->tcpTick_ <= 10, "tcpTick_", "must be in (0, 10] seconds");
    /* times: at most the time limit (core/time.h), so now + RTO cannot overflow */
    const double tmax = TC_TIME_INPUT_MAX_S;
    REQ(p->minrto_ >= 0 && p->minrto_ <= tmax, "minrto_", "must be in [0, %g] s (the time limit)",
        tmax);
    REQ(p->maxrto_ > 0 && p->maxrto_ <= tmax, "maxrto_", "must be in (0, %g] s (the time limit)",
        tmax);
    REQ(p->rtxcur_init_ > 0 && p->rtxcur_init_ <= tmax, "rtxcur_init_",
        "must be in (0, %g] s (the time limit)", tmax);
    REQ(p->srtt_init_ >= 0 && p->rttvar_init_ >= 0, "srtt_init_", "estimator init must be >= 0");
    REQ(p->T_SRTT_BITS >= 0 && p->T_SRTT_BITS <= 8, "T_SRTT_BITS", "must be in 0..8");
    REQ(p->T_RTTVAR_BITS >= 0 && p->T_RTTVAR_BITS <= p->T_SRTT_BITS, "T_RTTVAR_BITS",
        "must be in 0..T_SRTT_BITS");
    /* the estimator holds srtt_init_/tcpTick_ << T_SRTT_BITS in an int (ns-2 too) */
    REQ(p->srtt_init_ / p->tcpTick_ * (1 << p->T_SRTT_BITS) < 2147483647.0, "srtt_init_",
        "srtt_init_/tcpTick_ << T_SRTT_BITS must fit a 32-bit int (at most %g s here)",
        2147483647.0 / (1 << p->T_SRTT_BITS) * p->tcpTick_);
    REQ(p->rttvar_init_ / p->tcpTick_ * (1 << p->T_RTTVAR_BITS) < 2147483647.0, "rttvar_init_",
        "rttvar_init_/tcpTick_ << T_RTTVAR_BITS must fit a 32-bit int (at most %g s here)",
        2147483647.0 / (1 << p->T_RTTVAR_BITS) * p->tcpTick_);
    REQ(p->rttvar_exp_ >= 0 && p->rttvar_exp_ <= 8, "rttvar_exp_", "must be in 0..8");
    REQ(p->numdupacks_ >= 1, "numdupacks_", "must be >= 1");
    REQ(p->windowOption_ == 1, "windowOption_", "only windowOption_ 1 (standard) is modelled");
    REQ(p->newreno_changes_ == 0, "newreno_changes_",
        "only newreno_changes_ 0 (ns-2's default) is modelled");
    REQ(p->decrease_num_ > 0 && p->decrease_num_ <= 1, "decrease_num_", "must be in (0, 1]");
    REQ(p->increase_num_ > 0, "increase_num_", "must be > 0");
    REQ(p->maxburst_ >= 0 && p->maxcwnd_ >= 0 && p->max_ssthresh_ >= 0, "maxburst_",
        "maxburst_, maxcwnd_ and max_ssthresh_ must be >= 0");
    REQ(p->tcpip_base_hdr_size_ >= 0 && p->tcpip_base_hdr_size_ <= 65535, "tcpip_base_hdr_size_",
        "must be in 0..65535 bytes");
    REQ(p->boot_time_ < 0 || p->boot_time_ < p->tcpTick_, "boot_time_",
        "must be in [0, tcpTick_) (or unset: drawn as ns-2 does)");
#undef REQ
    return 0;
}

/* ---- small typed getters ---- */

/* The field name where.key (just key if where is empty and `bare`), for an error message: the
 * getters format it only when they fail (a 3,000-flow scenario looks up some ten keys a flow). */
static const char *field_name(char *f, size_t n, const char *where, const char *key, int bare)
{
    snprintf(f, n, "%s%s%s", where, bare && !*where ? "" : ".", key);
    return f;
}

static int allowed_keys(struct ctx *c, const config_setting_t *g, const char *where,
                        const char *const *keys)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        int ok = 0;
        for (const char *const *k = keys; *k; k++)
            ok |= !strcmp(*k, name);
        if (!ok) {
            char f[160];
            snprintf(f, sizeof f, "%s%s%s", where, *where ? "." : "", name);
            return fail(c, s, f, "unknown key");
        }
    }
    return 0;
}

static int get_str(struct ctx *c, const config_setting_t *g, const char *key, const char *where,
                   int required, const char **out)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    char f[160];
    if (!s) {
        if (required) return fail(c, g, field_name(f, sizeof f, where, key, 0), "missing");
        *out = NULL;
        return 0;
    }
    if (config_setting_type(s) != CONFIG_TYPE_STRING)
        return fail(c, s, field_name(f, sizeof f, where, key, 0), "must be a string");
    *out = config_setting_get_string(s);
    return 0;
}

static int get_time(struct ctx *c, const config_setting_t *g, const char *key, const char *where,
                    int required, tc_time dflt, tc_time *out)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    char f[160];
    if (!s) {
        if (required) return fail(c, g, field_name(f, sizeof f, where, key, 1), "missing");
        *out = dflt;
        return 0;
    }
    double v;
    if (config_setting_type(s) == CONFIG_TYPE_STRING) {
        if (tc_parse_time(config_setting_get_string(s), out) != 0)
            return fail(c, s, field_name(f, sizeof f, where, key, 1),
                        "malformed time \"%s\" (e.g. \"200ms\", \"1.5s\", 0.2)",
                        config_setting_get_string(s));
        if (*out > TC_TIME_INPUT_MAX)
            return fail(c, s, field_name(f, sizeof f, where, key, 1),
                        "must be at most %g s (the time limit), got %s", TC_TIME_INPUT_MAX_S,
                        config_setting_get_string(s));
        return 0;
    }
    if (get_number(s, &v) != 0 || config_setting_type(s) == CONFIG_TYPE_BOOL)
        return fail(c, s, field_name(f, sizeof f, where, key, 1),
                    "must be a time (seconds, or a string like \"200ms\")");
    if (!(v >= 0 && v <= TC_TIME_INPUT_MAX_S))
        return fail(c, s, field_name(f, sizeof f, where, key, 1),
                    "must be in [0, %g] seconds (the time limit), got %g", TC_TIME_INPUT_MAX_S, v);
    *out = tc_from_s(v);
    return 0;
}

static int get_rate(struct ctx *c, const config_setting_t *s, const char *f, int64_t *out)
{
    double v;
    if (config_setting_type(s) == CONFIG_TYPE_STRING) {
        if (tc_parse_rate(config_setting_get_string(s), out) != 0)
            return fail(c, s, f, "malformed rate \"%s\" (e.g. \"1Mb\", \"10Mb\", \"64kb\")",
                        config_setting_get_string(s));
        return 0;
    }
    if (get_number(s, &v) != 0 || config_setting_type(s) == CONFIG_TYPE_BOOL || v < 1)
        return fail(c, s, f, "must be a rate in bits/s or a string like \"1Mb\"");
    *out = (int64_t)llround(v);
    return 0;
}

static int get_int(struct ctx *c, const config_setting_t *g, const char *key, const char *where,
                   long lo, long hi, long dflt, long *out)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    char f[160];
    if (!s) {
        *out = dflt;
        return 0;
    }
    double v;
    if (get_number(s, &v) != 0 || v != floor(v) || config_setting_type(s) == CONFIG_TYPE_BOOL)
        return fail(c, s, field_name(f, sizeof f, where, key, 0), "must be an integer");
    if (v < (double)lo || v > (double)hi)
        return fail(c, s, field_name(f, sizeof f, where, key, 0), "must be in %ld..%ld, got %.0f",
                    lo, hi, v);
    *out = (long)v;
    return 0;
}

/* ---- nodes, links, flows ---- */

int scenario_node(const struct scenario *sc, const char *name)
{
    for (int i = 0; i < sc->nnodes; i++)
        if (!strcmp(sc->nodes[i].name, name)) return i;
    return -1;
}

struct name_key {
    const struct scenario *sc;
    const char *name;
};
static int same_node(const void *ctx, int i)
{
    const struct name_key *k = ctx;
    return !strcmp(k->sc->nodes[i].name, k->name);
}
static int same_flow(const void *ctx, int i)
{
    const struct name_key *k = ctx;
    return !strcmp(k->sc->flows[i].name, k->name);
}
static int find_node(struct ctx *c, const char *name)
{
    struct name_key k = {c->sc, name};
    return sc_index_find(&c->node_ix, sc_index_hash_str(name), same_node, &k);
}

/* Grow array *a of *cap entries of size sz to hold n + 1. 0, or -1 out of memory. */
static int fit(void **a, int *cap, int n, size_t sz)
{
    if (n < *cap) return 0;
    if (n >= 0x3fffffff) return -1;
    int nc = *cap ? 2 * *cap : 16;
    void *p = realloc(*a, (size_t)nc * sz);
    if (!p) return -1;
    *a = p;
    *cap = nc;
    return 0;
}

static int node_ref(struct ctx *c, struct scenario *sc, const config_setting_t *s, const char *f,
                    const char *name, int create)
{
    int i = find_node(c, name);
    if (i >= 0) return i;
    if (!create) {
        fail(c, s, f, "unknown node \"%s\" (nodes are the ones named by links)", name);
        return -1;
    }
    if (!*name || strpbrk(name, " ,\t\"-#")) {
        fail(c, s, f, "bad node name \"%s\" (no spaces, commas, '-' or '#')", name);
        return -1;
    }
    if (sc->nnodes >= PKT_MAX_NODES) {
        fail(c, s, f, "more than %d nodes (a node's index travels in 16 bits)", PKT_MAX_NODES - 1);
        return -1;
    }
    char *copy = strdup(name);
    if (!copy || fit((void **)&sc->nodes, &sc->cap_nodes, sc->nnodes, sizeof *sc->nodes) ||
        sc_index_add(&c->node_ix, sc_index_hash_str(name), sc->nnodes)) {
        free(copy);
        fail(c, s, f, "out of memory");
        return -1;
    }
    sc->nodes[sc->nnodes].name = copy;
    return sc->nnodes++;
}

static uint64_t pair_hash(int a, int b)
{
    if (a > b) {
        int t = a;
        a = b;
        b = t;
    }
    return ((uint64_t)(uint32_t)a << 32 | (uint32_t)b) * 0x9e3779b97f4a7c15ULL;
}
struct pair_key {
    const struct scenario *sc;
    int a, b;
};
static int same_pair(const void *ctx, int i)
{
    const struct pair_key *k = ctx;
    const struct sc_link *o = &k->sc->links[i];
    return (o->a == k->a && o->b == k->b) || (o->a == k->b && o->b == k->a);
}

/* A discipline's parameter group g (field where) into qc, by the discipline's table. */
static int apply_queue_group(struct ctx *c, const config_setting_t *g, const char *where,
                             struct queue_conf *qc)
{
    char field[128];
    const struct queue_ops *q = qc->ops;
    if (!config_setting_is_group(g))
        return fail(c, g, where, "must be a group { name = value; ... }");
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        snprintf(field, sizeof field, "%s.%s", where, name);
        const struct queue_param *d = NULL;
        for (int k = 0; k < q->nparams; k++)
            if (!strcmp(q->params[k].name, name)) d = &q->params[k];
        if (!d) {
            for (int k = 0; k < q->nrefused; k++)
                if (!strcmp(q->refused[k], name))
                    return fail(c, s, field,
                                "ns-2 %s variable not modelled by tcpchaos (no effect in"
                                " ns-2.35, or state rather than a parameter)",
                                q->name);
            return fail(c, s, field, "unknown %s parameter (ns-2 names, e.g. %s)", q->name,
                        q->params[0].name);
        }
        double v;
        if (get_number(s, &v) != 0)
            return fail(c, s, field, "must be a number%s", d->type == QP_BOOL ? " or boolean" : "");
        char *base = (char *)qc + d->off;
        if (d->type == QP_DBL) {
            *(double *)base = v;
        } else {
            if (v != floor(v) || fabs(v) > 2e9)
                return fail(c, s, field, "must be an integer, got %g", v);
            *(int *)base = d->type == QP_BOOL ? v != 0 : (int)v;
        }
    }
    return 0;
}

/* queue / reverse_queue (a discipline's ns-2 name, both directions / the reverse one) and
 * the discipline's parameter group (e.g. red, both directions; reverse_red on top of it for
 * the reverse one). A group for a discipline not in force is an error. */
static int parse_queues(struct ctx *c, const config_setting_t *g, const char *where,
                        struct sc_link *l)
{
    char f[96], key[64];
    const struct queue_ops *ops[2] = {&droptail_ops, &droptail_ops};
    static const char *const qkey[2] = {"queue", "reverse_queue"};
    for (int d = 0; d < 2; d++) {
        const config_setting_t *s = config_setting_get_member(g, qkey[d]);
        if (!s) continue;
        snprintf(f, sizeof f, "%s.%s", where, qkey[d]);
        if (config_setting_type(s) != CONFIG_TYPE_STRING ||
            !(ops[d] = queue_find(config_setting_get_string(s))))
            return fail(c, s, f,
                        "unknown queue type (DropTail, RED, or Queue/DropTail, Queue/RED)");
        if (d == 0 && !config_setting_get_member(g, qkey[1])) ops[1] = ops[0];
    }
    for (int d = 0; d < 2; d++)
        queue_conf_defaults(&l->queue[d], ops[d]);
    /* each direction's group(s), the reverse one after the shared one */
    for (int d = 0; d < 2; d++) {
        const char *grp = ops[d]->group;
        if (!grp) continue;
        for (int rev = 0; rev <= d; rev++) {
            snprintf(key, sizeof key, "%s%s", rev ? "reverse_" : "", grp);
            const config_setting_t *s = config_setting_get_member(g, key);
            snprintf(f, sizeof f, "%s.%s", where, key);
            if (s && apply_queue_group(c, s, f, &l->queue[d])) return -1;
        }
    }
    /* a group of a discipline not in force where it applies is an error */
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        int rev = !strncmp(name, "reverse_", 8);
        const struct queue_ops *want = queue_find_group(rev ? name + 8 : name);
        if (!want || ops[1] == want || (!rev && ops[0] == want)) continue;
        snprintf(f, sizeof f, "%s.%s", where, name);
        return fail(c, s, f, "parameters of %s, but the %s is %s", want->name,
                    rev ? "reverse queue" : "queue", ops[rev]->name);
    }
    for (int d = 0; d < 2; d++) {
        const char *bad;
        char why[256];
        const struct queue_conf *qc = &l->queue[d];
        if (qc->ops->check && qc->ops->check(qc, &bad, why, sizeof why)) {
            snprintf(key, sizeof key, "%s%s", d ? "reverse_" : "", qc->ops->group);
            const config_setting_t *s = config_setting_get_member(g, key);
            if (!s && d) s = config_setting_get_member(g, qc->ops->group);
            snprintf(f, sizeof f, "%s.%s.%s", where, s ? config_setting_name(s) : key, bad);
            return fail(c, s ? s : g, f, "%s", why);
        }
    }
    return 0;
}

static int parse_link(struct ctx *c, struct scenario *sc, const config_setting_t *g,
                      const char *where)
{
    static const char *const keys[] = {
        "from",          "to",   "rate",  "delay",         "limit", "reverse_limit", "reverse_rate",
        "reverse_delay", "cost", "queue", "reverse_queue", "red",   "reverse_red",   NULL};
    char f[256];
    if (!config_setting_is_group(g))
        return fail(c, g, where, "must be a group { from = ...; to = ...; ... }");
    if (allowed_keys(c, g, where, keys) != 0) return -1;
    if (fit((void **)&sc->links, &sc->cap_links, sc->nlinks, sizeof *sc->links))
        return fail(c, g, where, "out of memory");
    struct sc_link *l = &sc->links[sc->nlinks];
    memset(l, 0, sizeof *l);
    l->line = config_setting_source_line(g) > 0 ? (int)config_setting_source_line(g) : c->line_hint;
    const char *from, *to;
    if (get_str(c, g, "from", where, 1, &from) || get_str(c, g, "to", where, 1, &to)) return -1;
    snprintf(f, sizeof f, "%s.from", where);
    if ((l->a = node_ref(c, sc, g, f, from, 1)) < 0) return -1;
    snprintf(f, sizeof f, "%s.to", where);
    if ((l->b = node_ref(c, sc, g, f, to, 1)) < 0) return -1;
    if (l->a == l->b) return fail(c, g, f, "a link needs two different nodes (\"%s\" twice)", to);
    struct pair_key pk = {sc, l->a, l->b};
    int dup = sc_index_find(&c->link_ix, pair_hash(l->a, l->b), same_pair, &pk);
    if (dup >= 0)
        return fail(c, g, where, "duplicate link %s-%s (first at line %d)", from, to,
                    sc->links[dup].line);
    const config_setting_t *s = config_setting_get_member(g, "rate");
    snprintf(f, sizeof f, "%s.rate", where);
    if (!s) return fail(c, g, f, "missing");
    if (get_rate(c, s, f, &l->rate_bps[0])) return -1;
    l->rate_bps[1] = l->rate_bps[0];
    if ((s = config_setting_get_member(g, "reverse_rate"))) {
        snprintf(f, sizeof f, "%s.reverse_rate", where);
        if (get_rate(c, s, f, &l->rate_bps[1])) return -1;
    }
    if (get_time(c, g, "delay", where, 1, 0, &l->delay[0]) ||
        get_time(c, g, "reverse_delay", where, 0, l->delay[0], &l->delay[1]))
        return -1;
    long lim, rlim;
    /* ns-2's Queue limit_ default is 50 packets. */
    if (get_int(c, g, "limit", where, 1, 10000000, 50, &lim) ||
        get_int(c, g, "reverse_limit", where, 1, 10000000, 50, &rlim))
        return -1;
    l->limit[0] = (int)lim;
    l->limit[1] = (int)rlim;
    l->cost = 1;
    if ((s = config_setting_get_member(g, "cost"))) {
        snprintf(f, sizeof f, "%s.cost", where);
        if (get_number(s, &l->cost) || config_setting_type(s) == CONFIG_TYPE_BOOL || l->cost <= 0)
            return fail(c, s, f, "must be a positive number");
    }
    if (parse_queues(c, g, where, l)) return -1;
    if (sc_index_add(&c->link_ix, pair_hash(l->a, l->b), sc->nlinks))
        return fail(c, g, where, "out of memory");
    sc->nlinks++;
    return 0;
}

/* A sink group ({ type = "DelAck"; interval_ = 0.2; ... }) g over p: the top-level defaults or
 * a flow's own. A DelAck parameter where the class in force is TCPSink is an error. */
static int apply_sink_group(struct ctx *c, const config_setting_t *g, const char *where,
                            struct sink_params *p)
{
    char field[128];
    if (!config_setting_is_group(g))
        return fail(c, g, where, "must be a group { type = \"DelAck\"; interval_ = ...; }");
    const config_setting_t *ts = config_setting_get_member(g, "type");
    if (ts) {
        snprintf(field, sizeof field, "%s.type", where);
        const char *n =
            config_setting_type(ts) == CONFIG_TYPE_STRING ? config_setting_get_string(ts) : "";
        int k = 0;
        while (k < SINK_NTYPES && strcmp(n, sink_classes[k][0]) && strcmp(n, sink_classes[k][1]))
            k++;
        if (k == SINK_NTYPES)
            return fail(c, ts, field,
                        "unknown sink type (TCPSink, DelAck, Sack1, Sack1/DelAck, or their ns-2"
                        " classes Agent/TCPSink, Agent/TCPSink/DelAck, Agent/TCPSink/Sack1,"
                        " Agent/TCPSink/Sack1/DelAck)");
        p->type = (enum sink_type)k;
    }
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        const char *name = config_setting_name(s);
        if (s == ts) continue;
        snprintf(field, sizeof field, "%s.%s", where, name);
        int sack = !strcmp(name, "maxSackBlocks_");
        if (strcmp(name, "interval_") && strcmp(name, "RFC2581_immediate_ack_") &&
            strcmp(name, "SYN_immediate_ack_") && !sack)
            return fail(c, s, field,
                        "unknown sink parameter (interval_, RFC2581_immediate_ack_,"
                        " SYN_immediate_ack_, maxSackBlocks_; the ACK size is"
                        " flows[i].sink_packetSize_)");
        if (!sink_owns(p->type, sack ? 2 : 1))
            return fail(c, s, field, "a parameter of %s, not of %s (the type in force here)",
                        sack ? "Agent/TCPSink/Sack1 and .../Sack1/DelAck"
                             : "Agent/TCPSink/DelAck and .../Sack1/DelAck",
                        sink_classes[p->type][0]);
        double v;
        if (get_number(s, &v) != 0) return fail(c, s, field, "must be a number or boolean");
        if (sack) {
            if (!(v >= 0 && v <= PKT_MAXSACK && v == (int)v))
                return fail(c, s, field,
                            "must be an integer in [0, %d] (ns-2.35's TCP header holds %d"
                            " SACK blocks)",
                            PKT_MAXSACK, PKT_MAXSACK);
            p->maxSackBlocks_ = (int)v;
        } else if (!strcmp(name, "interval_")) {
            if (!(v >= 0 && v <= 20))
                return fail(c, s, field, "must be in [0, 20] s (the simulator's look-ahead)");
            p->interval_ = v;
        } else {
            *(!strcmp(name, "SYN_immediate_ack_") ? &p->SYN_immediate_ack_
                                                  : &p->RFC2581_immediate_ack_) = v != 0;
        }
        p->typed_set |= sack ? 2 : 1;
    }
    return 0;
}

static int parse_flow(struct ctx *c, struct scenario *sc, const config_setting_t *g,
                      const char *where, const struct tcp_params *base,
                      const struct sink_params *sbase)
{
    static const char *const keys[] = {
        "name", "from",    "to",        "start", "stop", "tcp", "sink_packetSize_",
        "type", "produce", "sink_MWS_", "sink",  NULL};
    char f[256];
    if (!config_setting_is_group(g))
        return fail(c, g, where, "must be a group { from = ...; to = ...; ... }");
    if (allowed_keys(c, g, where, keys) != 0) return -1;
    if (fit((void **)&sc->flows, &sc->cap_flows, sc->nflows, sizeof *sc->flows))
        return fail(c, g, where, "out of memory");
    struct sc_flow *fl = &sc->flows[sc->nflows];
    memset(fl, 0, sizeof *fl);
    fl->line =
        config_setting_source_line(g) > 0 ? (int)config_setting_source_line(g) : c->line_hint;
    const char *name, *from, *to, *type;
    if (get_str(c, g, "name", where, 0, &name) || get_str(c, g, "from", where, 1, &from) ||
        get_str(c, g, "to", where, 1, &to) || get_str(c, g, "type", where, 0, &type))
        return -1;
    fl->tcp = *base;
    if (type) {
        const config_setting_t *ts = config_setting_get_member(g, "type");
        snprintf(f, sizeof f, "%s.type", where);
        if (get_type(c, ts, f, &fl->tcp.type)) return -1;
        /* a class-specific parameter of the defaults must belong to this flow's class too */
        for (size_t k = 0; k < sizeof tp_table / sizeof tp_table[0]; k++)
            if ((base->typed_set >> k & 1) && tp_table[k].owner != (int)fl->tcp.type)
                return fail(c, ts, f, "%s, but tcp.%s (a parameter of %s) is set for every flow",
                            tcp_classes[fl->tcp.type][0], tp_table[k].name,
                            tcp_classes[tp_table[k].owner][0]);
    }
    char dflt[32];
    if (name) {
        snprintf(f, sizeof f, "%s.name", where);
        if (!*name || strpbrk(name, " ,.\t\"#")) return fail(c, g, f, "bad flow name \"%s\"", name);
    } else {
        snprintf(dflt, sizeof dflt, "tcp%d", sc->nflows + 1);
        name = dflt;
    }
    struct name_key nk = {sc, name};
    uint64_t nh = sc_index_hash_str(name);
    int dup = sc_index_find(&c->flow_ix, nh, same_flow, &nk);
    if (dup >= 0)
        return fail(c, g, where, "duplicate flow name \"%s\" (first at line %d)", name,
                    sc->flows[dup].line);
    if (!(fl->name = strdup(name))) return fail(c, g, where, "out of memory");
    sc->nflows++; /* owns fl->name from here; the checks below fail the whole load */
    snprintf(f, sizeof f, "%s.from", where);
    if ((fl->src = node_ref(c, sc, g, f, from, 0)) < 0) return -1;
    snprintf(f, sizeof f, "%s.to", where);
    if ((fl->dst = node_ref(c, sc, g, f, to, 0)) < 0) return -1;
    if (fl->src == fl->dst) return fail(c, g, f, "sender and sink are both at \"%s\"", to);
    if (get_time(c, g, "start", where, 0, 0, &fl->start) ||
        get_time(c, g, "stop", where, 0, -1, &fl->stop))
        return -1;
    if (fl->start >= sc->duration) {
        snprintf(f, sizeof f, "%s.start", where);
        return fail(c, config_setting_get_member(g, "start"), f,
                    "starts at or after the end of the run (duration %.9g s)",
                    tc_to_s(sc->duration));
    }
    if (fl->stop >= 0 && fl->stop <= fl->start) {
        snprintf(f, sizeof f, "%s.stop", where);
        return fail(c, config_setting_get_member(g, "stop"), f, "must be after start");
    }
    long ack;
    if (get_int(c, g, "sink_packetSize_", where, 1, 65535, 40, &ack)) return -1;
    fl->sink_packetSize_ = (int)ack;
    long produce, mws;
    if (get_int(c, g, "produce", where, 1, TCP_PRODUCE_MAX, 0, &produce)) return -1;
    fl->produce = (int32_t)produce;
    if (get_int(c, g, "sink_MWS_", where, 0, 1 << 30, sc->sink_MWS_, &mws)) return -1;
    fl->sink_MWS_ = (int)mws;
    fl->sink = *sbase;
    const config_setting_t *sk = config_setting_get_member(g, "sink");
    if (sk) {
        snprintf(f, sizeof f, "%s.sink", where);
        const config_setting_t *st = config_setting_get_member(sk, "type");
        if (st && config_setting_is_group(sk) && sbase->typed_set) { /* class changes here */
            struct sink_params probe = *sbase;
            if (apply_sink_group(c, sk, f, &probe)) return -1;
            if (!sink_owns(probe.type, sbase->typed_set))
                return fail(c, st, f,
                            "%s, but the top-level sink group sets %s parameters for every"
                            " flow",
                            sink_classes[probe.type][0],
                            sbase->typed_set & 1 ? "DelAck's" : "Sack1's");
        }
        if (apply_sink_group(c, sk, f, &fl->sink)) return -1;
    }
    const config_setting_t *t = config_setting_get_member(g, "tcp");
    snprintf(f, sizeof f, "%s.tcp", where);
    if (t && apply_tcp_group(c, t, f, &fl->tcp, 0)) return -1;
    if (check_tcp(c, t ? t : g, f, &fl->tcp)) return -1;
    if (sc_index_add(&c->flow_ix, nh, sc->nflows - 1)) return fail(c, g, where, "out of memory");
    return 0;
}

int scenario_windows_mode(const char *v, enum windows_mode *m)
{
    if (!strcmp(v, "auto"))
        *m = WIN_AUTO;
    else if (!strcmp(v, "all"))
        *m = WIN_ALL;
    else if (!strcmp(v, "loser"))
        *m = WIN_LOSER;
    else
        return -1;
    return 0;
}

static int parse_output(struct ctx *c, struct scenario *sc, const config_setting_t *g)
{
    static const char *const keys[] = {"cwnd", "ns2_trace", "windows", NULL};
    if (!config_setting_is_group(g)) return fail(c, g, "output", "must be a group");
    if (allowed_keys(c, g, "output", keys)) return -1;
    const config_setting_t *s = config_setting_get_member(g, "cwnd");
    if (s) {
        if (config_setting_type(s) == CONFIG_TYPE_STRING) {
            const char *v = config_setting_get_string(s);
            if (!strcmp(v, "every"))
                sc->cwnd = CWND_EVERY;
            else if (!strcmp(v, "off"))
                sc->cwnd = CWND_OFF;
            else if (tc_parse_time(v, &sc->cwnd_dt) == 0 && sc->cwnd_dt > 0)
                sc->cwnd = CWND_GRID;
            else
                return fail(c, s, "output.cwnd", "must be \"every\", \"off\" or an interval");
        } else {
            double v;
            if (get_number(s, &v) || v <= 0 || config_setting_type(s) == CONFIG_TYPE_BOOL)
                return fail(c, s, "output.cwnd", "must be \"every\", \"off\" or an interval > 0");
            if (v > TC_TIME_INPUT_MAX_S) v = 2 * TC_TIME_INPUT_MAX_S; /* refused below */
            sc->cwnd = CWND_GRID;
            sc->cwnd_dt = tc_from_s(v);
        }
        if (sc->cwnd == CWND_GRID && sc->cwnd_dt > TC_TIME_INPUT_MAX)
            return fail(c, s, "output.cwnd", "an interval must be at most %g s (the time limit)",
                        TC_TIME_INPUT_MAX_S);
    }
    const char *wm;
    if (get_str(c, g, "windows", "output", 0, &wm)) return -1;
    if (wm && scenario_windows_mode(wm, &sc->windows))
        return fail(c, config_setting_get_member(g, "windows"), "output.windows",
                    "must be \"auto\", \"all\" or \"loser\", got \"%s\"", wm);
    const char *tr;
    if (get_str(c, g, "ns2_trace", "output", 0, &tr)) return -1;
    if (tr) snprintf(sc->ns2_trace, sizeof sc->ns2_trace, "%s", tr);
    return 0;
}

/* The `model` group is kept as key/value text: the fluid model owns its meaning. */
static int keep_model_group(struct ctx *c, struct scenario *sc, const config_setting_t *g)
{
    if (!config_setting_is_group(g))
        return fail(c, g, "model", "must be a group { key = value; ... }");
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
        if (i == 0 && !(sc->model = calloc((size_t)config_setting_length(g), sizeof *sc->model)))
            return fail(c, s, "model", "out of memory");
        struct sc_setting *k = &sc->model[sc->nmodel++];
        snprintf(k->key, sizeof k->key, "%s", config_setting_name(s));
        k->line = config_setting_source_line(s);
        switch (config_setting_type(s)) {
        case CONFIG_TYPE_INT:
        case CONFIG_TYPE_INT64:
            snprintf(k->value, sizeof k->value, "%lld", (long long)config_setting_get_int64(s));
            break;
        case CONFIG_TYPE_FLOAT:
            snprintf(k->value, sizeof k->value, "%.17g", config_setting_get_float(s));
            break;
        case CONFIG_TYPE_BOOL:
            snprintf(k->value, sizeof k->value, "%s",
                     config_setting_get_bool(s) ? "true" : "false");
            break;
        case CONFIG_TYPE_STRING:
            snprintf(k->value, sizeof k->value, "%s", config_setting_get_string(s));
            break;
        default:
            return fail(c, s, "model", "%s: expected a number, boolean or string", k->key);
        }
    }
    return 0;
}

/* ---- --set overrides, applied to the libconfig tree before interpretation ---- */

static config_setting_t *list_elem_by_name(config_setting_t *list, const char *seg)
{
    for (int i = 0; i < config_setting_length(list); i++) {
        config_setting_t *e = config_setting_get_elem(list, (unsigned)i);
        const char *n = NULL, *a = NULL, *b = NULL;
        if (!config_setting_is_group(e)) continue;
        if (config_setting_lookup_string(e, "name", &n) && !strcmp(n, seg)) return e;
        if (config_setting_lookup_string(e, "from", &a) &&
            config_setting_lookup_string(e, "to", &b)) {
            size_t la = strlen(a);
            if (!strncmp(seg, a, la) && seg[la] == '-' && !strcmp(seg + la + 1, b)) return e;
        }
    }
    return NULL;
}

static int set_value(config_setting_t *s, const char *v)
{
    char *end;
    errno = 0;
    long long iv = strtoll(v, &end, 10);
    int is_int = *v && !*end && !errno;
    double dv = strtod(v, &end);
    int is_num = *v && !*end;
    int is_bool = !strcmp(v, "true") || !strcmp(v, "false");
    switch (config_setting_type(s)) {
    case CONFIG_TYPE_INT:
    case CONFIG_TYPE_INT64:
        if (is_int) return config_setting_set_int64(s, iv) ? 0 : -1;
        if (is_bool) return config_setting_set_int64(s, v[0] == 't') ? 0 : -1;
        return -1;
    case CONFIG_TYPE_FLOAT:
        return is_num ? (config_setting_set_float(s, dv) ? 0 : -1) : -1;
    case CONFIG_TYPE_BOOL:
        if (is_bool) return config_setting_set_bool(s, v[0] == 't') ? 0 : -1;
        if (is_int && (iv == 0 || iv == 1)) return config_setting_set_bool(s, (int)iv) ? 0 : -1;
        return -1;
    case CONFIG_TYPE_STRING:
        return config_setting_set_string(s, v) ? 0 : -1;
    default:
        return -1;
    }
}

static int infer_type(const char *v)
{
    char *end;
    if (!strcmp(v, "true") || !strcmp(v, "false")) return CONFIG_TYPE_BOOL;
    (void)strtoll(v, &end, 10);
    if (*v && !*end) return CONFIG_TYPE_INT64;
    (void)strtod(v, &end);
    if (*v && !*end) return CONFIG_TYPE_FLOAT;
    return CONFIG_TYPE_STRING;
}

/* ---- top level ---- */

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

/* Walk `path` (dot-separated, relative to cur) and set the value there. Returns 0, -1 with the
 * error, or 1 when a list has no entry of that name (the caller may defer the override to a
 * group's members, which do not exist yet). */
int sc_override_at(struct sc_ctx *c, config_setting_t *cur, const char *path, const char *value,
                   const char *ov)
{
    char *buf = strdup(path);
    if (!buf) {
        snprintf(c->err, (size_t)c->errlen, "%s: --set %s: out of memory", c->file, ov);
        return -1;
    }
    int rc = 0;
    char *save = NULL;
    char *seg = strtok_r(buf, ".", &save);
    while (seg && rc == 0) {
        char *next = strtok_r(NULL, ".", &save);
        config_setting_t *child = NULL;
        if (config_setting_is_list(cur) || config_setting_is_array(cur)) { /* arrays: ranges */
            char *end;
            long k = strtol(seg, &end, 10);
            child = (*seg && !*end) ? config_setting_get_elem(cur, (unsigned)k)
                                    : list_elem_by_name(cur, seg);
            if (!child) {
                snprintf(c->err, (size_t)c->errlen, "%s: --set %s: no list entry \"%s\"", c->file,
                         ov, seg);
                rc = (*seg && !*end) ? -1 : 1;
                break;
            }
        } else if (config_setting_is_group(cur)) {
            child = config_setting_get_member(cur, seg);
            if (!child)
                child = config_setting_add(cur, seg, next ? CONFIG_TYPE_GROUP : infer_type(value));
            if (!child) {
                snprintf(c->err, (size_t)c->errlen, "%s: --set %s: bad key \"%s\"", c->file, ov,
                         seg);
                rc = -1;
                break;
            }
        } else {
            snprintf(c->err, (size_t)c->errlen, "%s: --set %s: \"%s\" is not a group or list",
                     c->file, ov, seg);
            rc = -1;
            break;
        }
        cur = child;
        seg = next;
    }
    free(buf);
    if (rc) return rc;
    int t = config_setting_type(cur), vt = infer_type(value);
    long long iv = vt == CONFIG_TYPE_INT64 ? strtoll(value, NULL, 10) : 0;
    /* `duration = 10;` --set duration=2.5: a number is a number; `seed = 1;` --set
     * seed=4294967297: an integer beyond 32 bits stays that integer (libconfig's int would
     * store 0), so the range check names the value given */
    int retype = (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64) && vt == CONFIG_TYPE_FLOAT
                     ? CONFIG_TYPE_FLOAT
                 : t == CONFIG_TYPE_INT && (iv > INT_MAX || iv < INT_MIN) ? CONFIG_TYPE_INT64
                                                                          : 0;
    if (retype && config_setting_parent(cur) &&
        config_setting_is_group(config_setting_parent(cur))) {
        config_setting_t *parent = config_setting_parent(cur);
        char *name = strdup(config_setting_name(cur));
        if (!name) return -1;
        config_setting_remove(parent, name);
        cur = config_setting_add(parent, name, retype);
        free(name);
    }
    if (!cur || set_value(cur, value) != 0) {
        snprintf(c->err, (size_t)c->errlen,
                 "%s: --set %s: value \"%s\" does not fit the setting's type", c->file, ov, value);
        return -1;
    }
    return 0;
}

/* An override of the file's tree; one naming a list entry that does not exist (yet) is kept
 * for the group members (flows.f17.tcp.window_=30). */
static int apply_override(struct ctx *c, config_t *cfg, const char *ov)
{
    const char *eq = strchr(ov, '=');
    if (!eq || eq == ov) {
        snprintf(c->err, (size_t)c->errlen, "%s: --set %s: expected key=value", c->file, ov);
        return -1;
    }
    char *key = strndup(ov, (size_t)(eq - ov));
    if (!key) return -1;
    int rc = sc_override_at(c, config_root_setting(cfg), key, eq + 1, ov);
    int member = !strncmp(key, "flows.", 6) || !strncmp(key, "links.", 6);
    free(key);
    if (rc == 1 && member) {
        c->deferred[c->ndeferred++] = ov;
        return 0;
    }
    return rc ? -1 : 0;
}

/* The deferred overrides that name this member (list `what`, entry `name`): apply them. */
static int member_overrides(struct ctx *c, const char *what, const char *name, config_setting_t *m)
{
    size_t lw = strlen(what), ln = strlen(name);
    for (int i = 0; i < c->ndeferred; i++) {
        const char *ov = c->deferred[i], *eq = strchr(ov, '=');
        if (strncmp(ov, what, lw) || ov[lw] != '.' || strncmp(ov + lw + 1, name, ln) ||
            ov[lw + 1 + ln] != '.')
            continue;
        const char *rest = ov + lw + 1 + ln + 1;
        char *key = strndup(rest, (size_t)(eq - rest));
        if (!key) return -1;
        int rc = sc_override_at(c, m, key, eq + 1, ov);
        free(key);
        if (rc) return -1;
        c->deferred_used[i] = 1;
    }
    return 0;
}

/* The name a link member goes by in --set (FROM-TO), or a flow member's name. */
static void member_name(const config_setting_t *m, int links, char *buf, size_t len)
{
    const char *a = "", *b = "";
    if (links) {
        config_setting_lookup_string(m, "from", &a);
        config_setting_lookup_string(m, "to", &b);
        snprintf(buf, len, "%s-%s", a, b);
    } else {
        if (!config_setting_lookup_string(m, "name", &a)) a = "";
        snprintf(buf, len, "%s", a);
    }
}

/* ---- size: counted from the tree, checked before anything is allocated ---- */

static double num_or(const config_setting_t *g, const char *key, double dflt)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    double v;
    if (!s) return dflt;
    if (config_setting_is_aggregate(s) && config_setting_length(s) == 2)
        s = config_setting_get_elem(s, 1); /* a group's range: its last value */
    return get_number(s, &v) == 0 ? v : dflt;
}

static int count_size(struct ctx *c, const config_setting_t *root, struct sc_size *z)
{
    memset(z, 0, sizeof *z);
    const config_setting_t *nodes = config_setting_get_member(root, "nodes");
    if (nodes) z->nodes = config_setting_length(nodes);
    double w0 = 20;
    const config_setting_t *tcp = config_setting_get_member(root, "tcp");
    if (tcp && config_setting_is_group(tcp)) w0 = num_or(tcp, "window_", w0);
    static const char *const lists[] = {"links", "flows"};
    long long best_l = 0, best_f = 0;
    for (int li = 0; li < 2; li++) {
        const config_setting_t *list = config_setting_get_member(root, lists[li]);
        if (!list || !config_setting_is_list(list)) continue;
        for (int i = 0; i < config_setting_length(list); i++) {
            const config_setting_t *g = config_setting_get_elem(list, (unsigned)i);
            char where[64];
            snprintf(where, sizeof where, "%s[%d]", lists[li], i);
            long n = 1;
            if (config_setting_is_group(g) && sg_is_group(g) && (n = sg_count(c, g, where)) < 0)
                return -1;
            if (n > 1 || !(li ? z->line_flows : z->line_links)) {
                long long *best = li ? &best_f : &best_l;
                if (n > *best) {
                    *best = n;
                    int ln = (int)config_setting_source_line(g);
                    if (li)
                        z->line_flows = ln, snprintf(z->field_flows, sizeof z->field_flows, "%s%s",
                                                     where, n > 1 ? ".count" : "");
                    else
                        z->line_links = ln, snprintf(z->field_links, sizeof z->field_links, "%s%s",
                                                     where, n > 1 ? ".count" : "");
                }
            }
            if (li == 0) {
                z->links += n;
                z->nodes += 2 * n;
                if (config_setting_is_group(g))
                    z->queue_pkts +=
                        (double)n * (num_or(g, "limit", 50) + num_or(g, "reverse_limit", 50));
            } else {
                const config_setting_t *t =
                    config_setting_is_group(g) ? config_setting_get_member(g, "tcp") : NULL;
                double w = t && config_setting_is_group(t) ? num_or(t, "window_", w0) : w0;
                z->flows += n;
                z->window_pkts += (double)n * (w < 1                   ? 1
                                               : w > SC_WORKING_WINDOW ? SC_WORKING_WINDOW
                                                                       : w);
            }
        }
    }
    return 0;
}

static int check_size(struct ctx *c, const config_setting_t *root, const struct sc_size *z)
{
    if (z->flows >= PKT_MAX_FLOWS) { /* exact: counted from the file */
        c->line_hint = z->line_flows;
        int rc = fail(c, z->line_flows ? NULL : config_setting_get_member(root, "flows"),
                      *z->field_flows ? z->field_flows : "flows",
                      "%lld flows, more than %d (a flow's index travels in 16 bits)",
                      (long long)z->flows, PKT_MAX_FLOWS - 1);
        c->line_hint = 0;
        return rc;
    }
    const char *field;
    double need = scenario_estimate(z, &field), have = scenario_mem_limit();
    if (need <= have) return 0;
    int nodes = !strcmp(field, "nodes"), links = !strcmp(field, "links");
    long long n = nodes ? (long long)z->nodes : links ? (long long)z->links : (long long)z->flows;
    const char *f = links ? z->field_links : z->field_flows;
    int line = links ? z->line_links : z->line_flows;
    if (nodes || !*f) f = field, line = 0;
    c->line_hint = line;
    int rc = fail(c, line ? NULL : config_setting_get_member(root, field), f,
                  "%lld %s need about %.3g GB, more than the %.3g GB this process may use", n,
                  field, need / 1e9, have / 1e9);
    c->line_hint = 0;
    return rc;
}

/* Every entry of list `what`: a plain entry, or a group expanded one member at a time into a
 * scratch setting (its errors carry the group's line). */
static int parse_list(struct ctx *c, struct scenario *sc, const config_setting_t *list, int links,
                      const struct tcp_params *base, const struct sink_params *sbase)
{
    const char *what = links ? "links" : "flows";
    for (int i = 0; i < config_setting_length(list); i++) {
        const config_setting_t *g = config_setting_get_elem(list, (unsigned)i);
        char where[300];
        snprintf(where, sizeof where, "%s[%d]", what, i);
        if (!config_setting_is_group(g) || !sg_is_group(g)) {
            c->line_hint = 0;
            if (links ? parse_link(c, sc, g, where) : parse_flow(c, sc, g, where, base, sbase))
                return -1;
            continue;
        }
        long n = sg_count(c, g, where);
        if (n < 0) return -1;
        c->line_hint = config_setting_source_line(g);
        if (!links && (long long)sc->nflows + n > SC_FLOWS_MAX)
            return fail(c, g, where, "too many flows");
        for (long k = 0; k < n; k++) {
            config_t scratch;
            config_init(&scratch);
            config_setting_t *m =
                config_setting_add(config_root_setting(&scratch), "m", CONFIG_TYPE_GROUP);
            int rc = m ? sg_member(c, g, where, k, n, m) : fail(c, g, where, "out of memory");
            char name[256], mwhere[300];
            if (rc == 0) {
                member_name(m, links, name, sizeof name);
                snprintf(mwhere, sizeof mwhere, "%s[%d](%s)", what, i, name);
                rc = member_overrides(c, what, name, m);
            }
            if (rc == 0)
                rc = links ? parse_link(c, sc, m, mwhere)
                           : parse_flow(c, sc, m, mwhere, base, sbase);
            config_destroy(&scratch);
            if (rc) return -1;
        }
        c->line_hint = 0;
        if (fit((void **)&sc->groups, &sc->cap_groups, sc->ngroups, sizeof *sc->groups))
            return fail(c, g, where, "out of memory");
        struct sc_group *gr = &sc->groups[sc->ngroups++];
        gr->links = links;
        gr->count = (int)n;
        gr->first = (links ? sc->nlinks : sc->nflows) - (int)n;
        gr->line = config_setting_source_line(g);
    }
    return 0;
}

/* After the links: how many nodes route (more than one link), for the routing table's size. */
static int check_routing(struct ctx *c, const config_setting_t *root, struct sc_size *z)
{
    struct scenario *sc = c->sc;
    int *deg = calloc((size_t)sc->nnodes + 1, sizeof *deg);
    if (!deg) return fail(c, NULL, "nodes", "out of memory");
    for (int l = 0; l < sc->nlinks; l++)
        deg[sc->links[l].a]++, deg[sc->links[l].b]++;
    z->routers = 0;
    for (int i = 0; i < sc->nnodes; i++)
        z->routers += deg[i] > 1;
    z->nodes = sc->nnodes;
    if (z->routers == 0) z->routers = 1;
    free(deg);
    return check_size(c, root, z);
}

/* A full queue's drain time is a time the simulation computes from the input (a packet
 * accepted now starts that much later): it must stay within the time limit (core/time.h) like
 * every time given directly. */
static int check_backlogs(struct ctx *c, const struct scenario *sc)
{
    int wire = 0; /* the largest packet any flow sends */
    for (int i = 0; i < sc->nflows; i++) {
        const struct tcp_params *p = &sc->flows[i].tcp;
        int w = p->packetSize_ + p->tcpip_base_hdr_size_;
        if (w > wire) wire = w;
        if (sc->flows[i].sink_packetSize_ > wire) wire = sc->flows[i].sink_packetSize_;
    }
    for (int l = 0; l < sc->nlinks; l++)
        for (int d = 0; d < 2; d++) {
            const struct sc_link *lk = &sc->links[l];
            double drain = (double)lk->limit[d] * 8.0 * wire / (double)lk->rate_bps[d];
            if (drain <= TC_TIME_INPUT_MAX_S) continue;
            snprintf(c->err, (size_t)c->errlen,
                     "%s:%d: links[%d].%s: a full queue (%d packets of %d bytes at %lld b/s) takes "
                     "%g s to drain, more than the time limit of %g s",
                     c->file, lk->line, l, d ? "reverse_limit" : "limit", lk->limit[d], wire,
                     (long long)lk->rate_bps[d], drain, TC_TIME_INPUT_MAX_S);
            return -1;
        }
    return 0;
}

static int interpret(struct ctx *c, struct scenario *sc, config_t *cfg)
{
    static const char *const keys[] = {"name",  "duration",  "seed",  "links", "tcp",
                                       "flows", "output",    "nodes", "model", "compat",
                                       "rng",   "sink_MWS_", "sink",  NULL};
    const config_setting_t *root = config_root_setting(cfg);
    if (allowed_keys(c, root, "", keys)) return -1;
    struct sc_size z;
    if (count_size(c, root, &z) || check_size(c, root, &z)) return -1;
    const char *name;
    if (get_str(c, root, "name", "scenario", 0, &name)) return -1;
    if (name) tc_utf8_copy(sc->name, sizeof sc->name, name); /* not inside a character */
    if (get_time(c, root, "duration", "", 1, 0, &sc->duration)) return -1;
    if (sc->duration <= 0)
        return fail(c, config_setting_get_member(root, "duration"), "duration", "must be > 0");
    long seed;
    /* ns-2's RNG accepts seeds 1 .. 2^31-2 (0 would mean "from the clock") */
    if (get_int(c, root, "seed", "scenario", 1, 2147483646L, 1, &seed)) return -1;
    sc->seed = (uint64_t)seed;
    const char *compat, *rng;
    if (get_str(c, root, "compat", "scenario", 0, &compat)) return -1;
    sc->compat = COMPAT_NS235;
    if (compat && (sc->compat = compat_lookup(compat)) < 0)
        return fail(c, config_setting_get_member(root, "compat"), "compat",
                    "unknown profile \"%s\" (\"ns-2.35\" or \"ns-2.1b5\")", compat);
    if (get_str(c, root, "rng", "scenario", 0, &rng)) return -1;
    sc->rng = compat_rng(sc->compat);
    if (rng && (sc->rng = compat_rng_lookup(rng)) < 0)
        return fail(c, config_setting_get_member(root, "rng"), "rng",
                    "unknown generator \"%s\" (\"MRG32k3a\" or \"LCG16807\")", rng);
    long mws;
    /* the flows' default; each flow may set its own */
    if (get_int(c, root, "sink_MWS_", "scenario", 0, 1 << 30, compat_sink_mws(sc->compat), &mws))
        return -1;
    sc->sink_MWS_ = (int)mws;

    const config_setting_t *nodes = config_setting_get_member(root, "nodes");
    if (nodes) {
        if (!config_setting_is_array(nodes) && !config_setting_is_list(nodes))
            return fail(c, nodes, "nodes", "must be a list of names");
        for (int i = 0; i < config_setting_length(nodes); i++) {
            const config_setting_t *n = config_setting_get_elem(nodes, (unsigned)i);
            if (config_setting_type(n) != CONFIG_TYPE_STRING)
                return fail(c, n, "nodes", "entries must be strings");
            if (find_node(c, config_setting_get_string(n)) >= 0)
                return fail(c, n, "nodes", "duplicate node \"%s\"", config_setting_get_string(n));
            if (node_ref(c, sc, n, "nodes", config_setting_get_string(n), 1) < 0) return -1;
        }
    }
    const config_setting_t *links = config_setting_get_member(root, "links");
    if (!links) return fail(c, root, "links", "missing (a list of links)");
    if (!config_setting_is_list(links) || config_setting_length(links) == 0)
        return fail(c, links, "links", "must be a non-empty list ( {...}, {...} )");
    if (parse_list(c, sc, links, 1, NULL, NULL) || check_routing(c, root, &z)) return -1;

    struct tcp_params base;
    compat_tcp_defaults(sc->compat, &base);
    const config_setting_t *tcp = config_setting_get_member(root, "tcp");
    if (tcp && (apply_tcp_group(c, tcp, "tcp", &base, 1) || check_tcp(c, tcp, "tcp", &base)))
        return -1;

    struct sink_params sbase;
    sink_params_ns2_defaults(&sbase);
    const config_setting_t *sk = config_setting_get_member(root, "sink");
    if (sk && apply_sink_group(c, sk, "sink", &sbase)) return -1;

    const config_setting_t *flows = config_setting_get_member(root, "flows");
    if (!flows) return fail(c, root, "flows", "missing (a list of flows)");
    if (!config_setting_is_list(flows) || config_setting_length(flows) == 0)
        return fail(c, flows, "flows", "must be a non-empty list ( {...}, {...} )");
    if (parse_list(c, sc, flows, 0, &base, &sbase)) return -1;
    for (int i = 0; i < c->ndeferred; i++)
        if (!c->deferred_used[i]) {
            snprintf(c->err, (size_t)c->errlen, "%s: --set %s: no list entry of that name", c->file,
                     c->deferred[i]);
            return -1;
        }

    const config_setting_t *out = config_setting_get_member(root, "output");
    if (out && parse_output(c, sc, out)) return -1;
    const config_setting_t *mg = config_setting_get_member(root, "model");
    if (mg && keep_model_group(c, sc, mg)) return -1;

    if (check_backlogs(c, sc)) return -1;
    /* RED and DelAck are ns-2.35's (net/red.c, tcp/delack.c): RED draws from MRG32k3a */
    if (sc->compat != COMPAT_NS235 || sc->rng != RNG_MRG32K3A) {
        for (int i = 0; i < sc->nlinks; i++)
            for (int d = 0; d < 2; d++)
                if (queue_conf_ops(&sc->links[i].queue[d]) != &droptail_ops) {
                    snprintf(c->err, (size_t)c->errlen,
                             "%s:%d: links[%d].%s: %s is modelled as ns-2.35's only (compat"
                             " \"ns-2.35\", rng \"MRG32k3a\")",
                             c->file, sc->links[i].line, i, d ? "reverse_queue" : "queue",
                             queue_conf_ops(&sc->links[i].queue[d])->name);
                    return -1;
                }
        for (int i = 0; i < sc->nflows; i++)
            if (sc->flows[i].sink.type != SINK_TCPSINK) {
                snprintf(c->err, (size_t)c->errlen,
                         "%s:%d: flows[%d].sink.type: %s is modelled as ns-2.35's only (compat"
                         " \"ns-2.35\")",
                         c->file, sc->flows[i].line, i, sink_type_class(sc->flows[i].sink.type));
                return -1;
            }
        for (int i = 0; i < sc->nflows; i++)
            if (sc->flows[i].tcp.type == TCP_SACK1) { /* tcp/sack1.c: 2.35's scoreboard */
                snprintf(c->err, (size_t)c->errlen,
                         "%s:%d: flows[%d].type: Agent/TCP/Sack1 is modelled as ns-2.35's only"
                         " (compat \"ns-2.35\")",
                         c->file, sc->flows[i].line, i);
                return -1;
            }
    }
    /* the SACK sinks keep ns-2.35's own growing ring (tcp/sacker.c): no fixed MWS */
    for (int i = 0; i < sc->nflows; i++)
        if ((sc->flows[i].sink.type == SINK_SACK1 || sc->flows[i].sink.type == SINK_SACK1_DELACK) &&
            sc->flows[i].sink_MWS_) {
            snprintf(c->err, (size_t)c->errlen,
                     "%s:%d: flows[%d].sink_MWS_: %s has ns-2.35's growing receive ring only"
                     " (sink_MWS_ 0)",
                     c->file, sc->flows[i].line, i, sink_type_class(sc->flows[i].sink.type));
            return -1;
        }

    struct route rt;
    if (route_compute(&rt, sc) != 0) return fail(c, NULL, "routing", "out of memory");
    for (int i = 0; i < sc->nflows; i++) {
        const struct sc_flow *fl = &sc->flows[i];
        if (route_next(&rt, fl->src, fl->dst) < 0 || route_next(&rt, fl->dst, fl->src) < 0) {
            route_free(&rt);
            snprintf(c->err, (size_t)c->errlen,
                     "%s:%d: flows[%d]: no route between \"%s\" and \"%s\" (flow %s)", c->file,
                     fl->line, i, sc->nodes[fl->src].name, sc->nodes[fl->dst].name, fl->name);
            return -1;
        }
    }
    route_free(&rt);
    return 0;
}

int scenario_load(struct scenario *sc, const char *file, const char *const *overrides,
                  int noverrides, char *err, int errlen)
{
    struct ctx c = {.file = file, .err = err, .errlen = errlen, .sc = sc};
    memset(sc, 0, sizeof *sc);
    snprintf(sc->file, sizeof sc->file, "%s", file);
    const char *base = strrchr(file, '/');
    base = base ? base + 1 : file;
    char stem[sizeof sc->name * 4];
    snprintf(stem, sizeof stem, "%.*s", (int)strcspn(base, "."), base);
    tc_utf8_copy(sc->name, sizeof sc->name, stem);
    /* bounds first (net/scen_input.c): libconfig is quadratic in some inputs */
    char *text;
    size_t len;
    if (sci_read(file, &text, &len, err, errlen)) return -1;
    sc->hash = fnv1a(1469598103934665603ULL, text, len);
    config_t cfg;
    config_init(&cfg);
    int ok = config_read_string(&cfg, text);
    free(text);
    if (!ok) {
        snprintf(err, (size_t)errlen, "%s:%d: syntax: %s", file, config_error_line(&cfg),
                 config_error_text(&cfg));
        config_destroy(&cfg);
        return -1;
    }
    int rc = 0;
    c.deferred = calloc((size_t)noverrides + 1, sizeof *c.deferred);
    c.deferred_used = calloc((size_t)noverrides + 1, 1);
    if (!c.deferred || !c.deferred_used) {
        snprintf(err, (size_t)errlen, "%s: out of memory", file);
        rc = -1;
    }
    for (int i = 0; i < noverrides && rc == 0; i++) {
        sc->hash = fnv1a(sc->hash, overrides[i], strlen(overrides[i]) + 1);
        if (strlen(overrides[i]) > SCI_MAX_OVERRIDE) {
            snprintf(err, (size_t)errlen, "%s: --set %.40s...: longer than %d bytes", file,
                     overrides[i], SCI_MAX_OVERRIDE);
            rc = -1;
        } else
            rc = apply_override(&c, &cfg, overrides[i]);
    }
    if (rc == 0) rc = interpret(&c, sc, &cfg);
    config_destroy(&cfg);
    sc_index_free(&c.node_ix);
    sc_index_free(&c.flow_ix);
    sc_index_free(&c.link_ix);
    free(c.deferred);
    free(c.deferred_used);
    if (rc) scenario_free(sc);
    return rc;
}

void scenario_free(struct scenario *sc)
{
    for (int i = 0; i < sc->nnodes; i++)
        free(sc->nodes[i].name);
    for (int i = 0; i < sc->nflows; i++)
        free(sc->flows[i].name);
    free(sc->nodes);
    free(sc->links);
    free(sc->flows);
    free(sc->model);
    free(sc->groups);
    sc->nodes = NULL;
    sc->links = NULL;
    sc->flows = NULL;
    sc->model = NULL;
    sc->groups = NULL;
    sc->nnodes = sc->nlinks = sc->nflows = sc->nmodel = sc->ngroups = 0;
    sc->cap_nodes = sc->cap_links = sc->cap_flows = sc->cap_groups = 0;
}

static void *dup_array(const void *a, int n, size_t sz)
{
    void *p = malloc((size_t)(n > 0 ? n : 1) * sz);
    if (p && n > 0) memcpy(p, a, (size_t)n * sz);
    return p;
}

int scenario_copy(struct scenario *d, const struct scenario *s)
{
    *d = *s;
    d->nodes = dup_array(s->nodes, s->nnodes, sizeof *s->nodes);
    d->links = dup_array(s->links, s->nlinks, sizeof *s->links);
    d->flows = dup_array(s->flows, s->nflows, sizeof *s->flows);
    d->model = dup_array(s->model, s->nmodel, sizeof *s->model);
    d->groups = dup_array(s->groups, s->ngroups, sizeof *s->groups);
    d->cap_nodes = s->nnodes, d->cap_links = s->nlinks, d->cap_flows = s->nflows;
    d->cap_groups = s->ngroups;
    int bad = !d->nodes || !d->links || !d->flows || !d->model || !d->groups;
    d->nnodes = d->nodes ? s->nnodes : 0;
    d->nflows = d->flows ? s->nflows : 0;
    for (int i = 0; i < d->nnodes; i++)
        bad |= !(d->nodes[i].name = strdup(s->nodes[i].name));
    for (int i = 0; i < d->nflows; i++)
        bad |= !(d->flows[i].name = strdup(s->flows[i].name));
    if (bad) {
        /* names not copied are NULL or the source's: free only ours */
        for (int i = 0; i < d->nnodes; i++)
            if (d->nodes[i].name == s->nodes[i].name) d->nodes[i].name = NULL;
        for (int i = 0; i < d->nflows; i++)
            if (d->flows[i].name == s->flows[i].name) d->flows[i].name = NULL;
        scenario_free(d);
        return -1;
    }
    return 0;
}

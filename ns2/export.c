/* export.c: write an ns-2.35 script for a scenario.
 *
 * The script: one node per scenario node (index order), two simplex links with DropTail per
 * scenario link (so asymmetric directions export as they are), one sender (Agent/TCP/Reno,
 * Agent/TCP or Agent/TCP/Newreno) + TCPSink + FTP
 * per flow with fid_ = K (1-based) and every struct tcp_params field set by its ns-2 name. It
 * traces drops only (a Trace/Drop on each queue's drop head) into one file; a callback writes,
 * after every drop line, the full-precision time and every flow's cwnd_ (tcpchaos-w line). At the
 * end each flow's counters are written (tcpchaos-f lines). With trace_cwnd the agents also trace
 * cwnd_ and ssthresh_ into the same file (same channel, so line order = event order). */
#include "ns2/export.h"

#include "core/rng_lcg.h"

#include <inttypes.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "engine/trace.h"

static int fail(char *err, int errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, (size_t)errlen, fmt, ap);
    va_end(ap);
    return -1;
}

int ns2_export_check(const struct scenario *sc, char *err, int errlen)
{
    if (sc->seed < 1 || sc->seed >= 2147483647u)
        return fail(err, errlen,
                    "seed: %" PRIu64 " cannot be given to ns-2 ($defaultRNG seed takes"
                    " 1 .. 2147483646)",
                    sc->seed);
    if (sc->duration <= 0) return fail(err, errlen, "duration: must be positive");
    /* ns-2.1b5 behaviour that ns-2.35 has no parameter for (docs/ns2-2.1b5.md) */
    if (sc->rng != RNG_MRG32K3A)
        return fail(err, errlen,
                    "rng: LCG16807 (ns-2.1b5's generator) cannot be exported: ns-2.35 draws"
                    " boot_time_ from MRG32k3a (--set rng=MRG32k3a)");
    for (int i = 0; i < sc->nlinks; i++) {
        const struct sc_link *l = &sc->links[i];
        for (int j = 0; j < i; j++) {
            const struct sc_link *m = &sc->links[j];
            if ((m->a == l->a && m->b == l->b) || (m->a == l->b && m->b == l->a))
                return fail(err, errlen,
                            "line %d: links: a second link between %s and %s (ns-2"
                            " keeps one link per node pair)",
                            l->line, sc->nodes[l->a].name, sc->nodes[l->b].name);
        }
        for (int d = 0; d < 2; d++) {
            if (l->limit[d] < 1)
                return fail(err, errlen, "line %d: links: queue limit %d", l->line, l->limit[d]);
            if (l->rate_bps[d] <= 0 || l->delay[d] < 0)
                return fail(err, errlen, "line %d: links: rate/delay", l->line);
        }
    }
    for (int k = 0; k < sc->nflows; k++) {
        const struct sc_flow *f = &sc->flows[k];
        if (f->tcp.boot_time_ >= 0)
            return fail(err, errlen,
                        "line %d: flow %s: boot_time_ cannot be exported: ns-2"
                        " draws it from its RNG and no script can set it (remove boot_time_ to"
                        " use the value ns-2 draws)",
                        f->line, f->name);
        if ((f->tcp.type == TCP_RENO && !f->tcp.exitedState_) || !f->tcp.newtimerMaxseq_)
            return fail(err, errlen,
                        "line %d: flow %s: %s 0 is ns-2.1b5 logic that ns-2.35 cannot be set to"
                        " (--set tcp.exitedState_=1 --set tcp.newtimerMaxseq_=1)",
                        f->line, f->name,
                        f->tcp.newtimerMaxseq_ ? "exitedState_" : "newtimerMaxseq_");
        if (f->sink_MWS_)
            return fail(err, errlen,
                        "line %d: flow %s: sink_MWS_ %d (ns-2.1b5's fixed sink ring) cannot be"
                        " exported: ns-2.35's sink grows its ring (--set sink_MWS_=0)",
                        f->line, f->name, f->sink_MWS_);
        if (f->tcp.windowOption_ != 1)
            return fail(err, errlen, "line %d: flow %s: windowOption_ %d is not modelled", f->line,
                        f->name, f->tcp.windowOption_);
        if (f->src == f->dst)
            return fail(err, errlen, "line %d: flow %s: sender and sink on one node", f->line,
                        f->name);
    }
    return 0;
}

/* Seconds of a time, in the shortest decimal that reads back as the same double ("0.2", "0.01",
 * "20000"): the double ns-2 gets from Tcl is then the one tc_to_s gives. */
static const char *secs(tc_time t, char *buf, size_t len)
{
    double v = tc_to_s(t);
    for (int prec = 0; prec <= 12; prec++) {
        snprintf(buf, len, "%.*f", prec, v);
        if (strtod(buf, NULL) == v) return buf;
    }
    snprintf(buf, len, "%.17g", v);
    return buf;
}

static const char *tf(int v)
{
    return v ? "true" : "false";
}

/* Every ns-2.35 parameter of the flow's class, in the scenario table's order. */
static void write_tcp(FILE *out, const char *k, const struct tcp_params *p)
{
    size_t n;
    const struct tp_desc *d = tcp_param_table(&n);
    for (size_t i = 0; i < n; i++) {
        if (!d[i].ns2 || (d[i].owner >= 0 && d[i].owner != (int)p->type)) continue;
        const char *at = (const char *)p + d[i].off;
        fprintf(out, "$tcp(%s) set %s ", k, d[i].name);
        if (d[i].type == TP_DBL)
            fprintf(out, "%.17g\n", *(const double *)at);
        else if (d[i].type == TP_BOOL)
            fprintf(out, "%s\n", tf(*(const int *)at));
        else
            fprintf(out, "%d\n", *(const int *)at);
    }
}

static void write_header(const struct scenario *sc, const struct ns2_export_opts *o, FILE *out)
{
    fprintf(out,
            NS2_EXPORT_MARK " from %s (scenario %s,"
                            " fnv1a64:%016" PRIx64 ").\n# Run: ns THIS.tcl   -> trace %s; then"
                            " `tcpchaos import-ns2 %s -o DIR`.\n\n",
            sc->file, sc->name, sc->hash, o->trace_path, o->trace_path);
    fprintf(out, "# Every TCP agent's boot_time_ is its draw at `$ns run`; reset them in flow"
                 " order\n# (ns-2 walks [array names Node_], an order Tcl does not promise).\n"
                 "set tc_reset_done 0\n");
    /* on every sender class in use (OTcl: Agent/TCP/Newreno's superclass is Agent/TCP) */
    for (int ty = 0; ty < TCP_NTYPES; ty++) {
        int used = 0;
        for (int f = 0; f < sc->nflows; f++)
            used |= sc->flows[f].tcp.type == (enum tcp_type)ty;
        if (!used) continue;
        fprintf(out,
                "%s instproc reset {} {\n"
                "    global tc_reset_done tcp\n"
                "    if {!$tc_reset_done} {\n        set tc_reset_done 1\n"
                "        foreach k [lsort -integer [array names tcp]] { $tcp($k) cmd reset }\n"
                "    }\n}\n",
                tcp_type_class((enum tcp_type)ty));
    }
    fputc('\n', out);
    fprintf(out, "set ns [new Simulator]\n");
    if (sc->seed != 1) fprintf(out, "$defaultRNG seed %" PRIu64 "\n", sc->seed);
    fprintf(out, "set tf [open {%s} w]\n", o->trace_path);
    if (o->trace_all) /* before any link exists, so that every queue is traced */
        fprintf(out, "set af [open {%s} w]\n$ns trace-all $af\n", o->trace_all);
    fprintf(out, "puts $tf \"tcpchaos-meta scenario %s duration %.17g flows %d\"\n", sc->name,
            tc_to_s(sc->duration), sc->nflows);
    for (int i = 0; i < sc->nnodes; i++)
        fprintf(out, "set n(%d) [$ns node]\nputs $tf \"tcpchaos-node %d %s\"\n", i, i,
                sc->nodes[i].name);
}

/* One group of entries first..first+n-1 is written as a Tcl loop over a table of the values
 * that differ (docs/ns2.md); the loop body is the plain per-entry text with variables, so ns-2
 * runs exactly the same commands in the same order. */
static const struct sc_group *group_at(const struct scenario *sc, int links, int i)
{
    for (int g = 0; g < sc->ngroups; g++)
        if (sc->groups[g].links == links && sc->groups[g].first == i && sc->groups[g].count > 1)
            return &sc->groups[g];
    return NULL;
}

/* Every parameter of the discipline, on the queue after the link exists: ns-2 fixes them at
 * `$ns run` (REDQueue::reset), so the automatic settings (0, -1) see these values. */
static void write_queue_params(FILE *out, const char *from, const char *to,
                               const struct queue_conf *qc)
{
    if (!qc->ops || !qc->ops->nparams) return;
    fprintf(out, "set q [[$ns link $n(%s) $n(%s)] queue]\n", from, to);
    for (int k = 0; k < qc->ops->nparams; k++) {
        const struct queue_param *p = &qc->ops->params[k];
        const char *v = (const char *)qc + p->off;
        if (p->type == QP_DBL)
            fprintf(out, "$q set %s %.17g\n", p->name, *(const double *)v);
        else if (p->type == QP_BOOL)
            fprintf(out, "$q set %s %s\n", p->name, tf(*(const int *)v));
        else
            fprintf(out, "$q set %s %d\n", p->name, *(const int *)v);
    }
}

static void link_dir(FILE *out, const char *from, const char *to, const char *rate,
                     const char *delay, const char *limit, const struct queue_conf *qc, double cost)
{
    fprintf(out, "$ns simplex-link $n(%s) $n(%s) %s %s %s\n", from, to, rate, delay,
            queue_conf_ops(qc)->name + strlen("Queue/"));
    fprintf(out, "$ns queue-limit $n(%s) $n(%s) %s\n", from, to, limit);
    write_queue_params(out, from, to, qc);
    if (cost != 1.0) fprintf(out, "$ns cost $n(%s) $n(%s) %.17g\n", from, to, cost);
    fprintf(out, "tc_trace_drops %s %s\n", from, to);
}

/* Do two links have the same disciplines and parameters (one loop body serves both)? */
static int same_queues(const struct sc_link *a, const struct sc_link *b)
{
    for (int d = 0; d < 2; d++) {
        const struct queue_conf *x = &a->queue[d], *y = &b->queue[d];
        if (queue_conf_ops(x) != queue_conf_ops(y)) return 0;
        for (int k = 0; x->ops && k < x->ops->nparams; k++) {
            const struct queue_param *p = &x->ops->params[k];
            size_t n = p->type == QP_DBL ? sizeof(double) : sizeof(int);
            if (memcmp((const char *)x + p->off, (const char *)y + p->off, n)) return 0;
        }
    }
    return 1;
}

static void write_links(const struct scenario *sc, FILE *out)
{
    char b1[64];
    fprintf(out, "\n# links: each direction a simplex link with its queue; drops traced only\n");
    fprintf(out, "proc tc_trace_drops {from to} {\n"
                 "    global ns tf n\n"
                 "    set l [$ns link $n($from) $n($to)]\n"
                 "    set t [$ns create-trace Drop $tf $n($from) $n($to)]\n"
                 "    set dh [$l set drophead_]\n"
                 "    $t target [$dh target]\n    $dh target $t\n"
                 "    $t set callback_ 1\n"
                 "    $t proc handle {line} { tc_windows $line }\n}\n");
    for (int i = 0; i < sc->nlinks; i++) {
        const struct sc_group *g = group_at(sc, 1, i);
        int same_cost = 1;
        for (int k = 0; g && k < g->count; k++)
            same_cost &= sc->links[i + k].cost == sc->links[i].cost &&
                         same_queues(&sc->links[i + k], &sc->links[i]);
        if (g && same_cost) {
            fprintf(out, "# link group (line %d): %d links\n", g->line, g->count);
            fprintf(out, "foreach {a b ra da la rb db lb} {\n");
            for (int k = 0; k < g->count; k++) {
                const struct sc_link *l = &sc->links[i + k];
                char b2[64];
                fprintf(out, "    %d %d %" PRId64 " %s %d %" PRId64 " %s %d\n", l->a, l->b,
                        l->rate_bps[0], secs(l->delay[0], b1, sizeof b1), l->limit[0],
                        l->rate_bps[1], secs(l->delay[1], b2, sizeof b2), l->limit[1]);
            }
            fprintf(out, "} {\n");
            link_dir(out, "$a", "$b", "$ra", "$da", "$la", &sc->links[i].queue[0],
                     sc->links[i].cost);
            link_dir(out, "$b", "$a", "$rb", "$db", "$lb", &sc->links[i].queue[1],
                     sc->links[i].cost);
            fprintf(out, "}\n");
            i += g->count - 1;
            continue;
        }
        const struct sc_link *l = &sc->links[i];
        for (int d = 0; d < 2; d++) {
            char from[16], to[16], rate[32], lim[16];
            snprintf(from, sizeof from, "%d", d ? l->b : l->a);
            snprintf(to, sizeof to, "%d", d ? l->a : l->b);
            snprintf(rate, sizeof rate, "%" PRId64, l->rate_bps[d]);
            snprintf(lim, sizeof lim, "%d", l->limit[d]);
            link_dir(out, from, to, rate, secs(l->delay[d], b1, sizeof b1), lim, &l->queue[d],
                     l->cost);
        }
    }
}

/* The commands of one flow; every argument is text (a number, or a loop variable). */
static void flow_body(FILE *out, const struct ns2_export_opts *o, const struct sc_flow *f,
                      const char *k, const char *name, const char *src, const char *dst,
                      const char *start, const char *stop, int loop)
{
    fprintf(out, "set tcp(%s) [new %s]\n$tcp(%s) set fid_ %s\n", k, tcp_type_class(f->tcp.type), k,
            k);
    write_tcp(out, k, &f->tcp);
    fprintf(out, "$ns attach-agent $n(%s) $tcp(%s)\n", src, k);
    fprintf(out,
            "puts $tf \"tcpchaos-flow %s %s %d [$tcp(%s) set agent_addr_]"
            " [$tcp(%s) set agent_port_] %s %d\"\n",
            k, name, f->tcp.packetSize_, k, k, start, f->tcp.syn_ ? 1 : 0);
    fprintf(out, "set sink(%s) [new %s]\n$sink(%s) set packetSize_ %d\n", k,
            sink_type_class(f->sink.type), k, f->sink_packetSize_);
    if (f->sink.type == SINK_SACK1 || f->sink.type == SINK_SACK1_DELACK)
        fprintf(out, "$sink(%s) set maxSackBlocks_ %d\n", k, f->sink.maxSackBlocks_);
    if (f->sink.type == SINK_DELACK || f->sink.type == SINK_SACK1_DELACK)
        fprintf(out,
                "$sink(%s) set interval_ %.17g\n$sink(%s) set RFC2581_immediate_ack_ %s\n"
                "$sink(%s) set SYN_immediate_ack_ %s\n",
                k, f->sink.interval_, k, tf(f->sink.RFC2581_immediate_ack_), k,
                tf(f->sink.SYN_immediate_ack_));
    fprintf(out, "$ns attach-agent $n(%s) $sink(%s)\n$ns connect $tcp(%s) $sink(%s)\n", dst, k, k,
            k);
    if (o->trace_cwnd)
        fprintf(out, "$tcp(%s) attach $tf\n$tcp(%s) trace cwnd_\n$tcp(%s) trace ssthresh_\n", k, k,
                k);
    fprintf(out, "set ftp(%s) [new Application/FTP]\n$ftp(%s) attach-agent $tcp(%s)\n", k, k, k);
    if (f->produce > 0) /* FTP produce N: that many packets, then idle (as ns-2) */
        fprintf(out, "$ns at %s \"$ftp(%s) produce %d\"\n", start, k, (int)f->produce);
    else
        fprintf(out, "$ns at %s \"$ftp(%s) start\"\n", start, k);
    if (loop)
        fprintf(out, "if {$stop >= 0} { $ns at $stop \"$ftp(%s) stop\" }\n", k);
    else if (f->stop >= 0)
        fprintf(out, "$ns at %s \"$ftp(%s) stop\"\n", stop, k);
}

static int same_params(const struct sc_flow *a, const struct sc_flow *b)
{
    return !memcmp(&a->tcp, &b->tcp, sizeof a->tcp) && a->sink_packetSize_ == b->sink_packetSize_ &&
           a->produce == b->produce && a->sink_MWS_ == b->sink_MWS_ &&
           a->sink.type == b->sink.type && a->sink.interval_ == b->sink.interval_ &&
           a->sink.RFC2581_immediate_ack_ == b->sink.RFC2581_immediate_ack_ &&
           a->sink.SYN_immediate_ack_ == b->sink.SYN_immediate_ack_ &&
           a->sink.maxSackBlocks_ == b->sink.maxSackBlocks_;
}

static void write_flows(const struct scenario *sc, const struct ns2_export_opts *o, FILE *out)
{
    char b1[64], b2[64];
    for (int i = 0; i < sc->nflows; i++) {
        const struct sc_flow *f = &sc->flows[i];
        const struct sc_group *g = group_at(sc, 0, i);
        int same = 1;
        for (int k = 0; g && k < g->count; k++)
            same &= same_params(&sc->flows[i + k], f);
        if (g && same) {
            fprintf(out, "\n# flow group (line %d): flows %d..%d\n", g->line, i + 1, i + g->count);
            fprintf(out, "foreach {k name src dst start stop} {\n");
            for (int k = 0; k < g->count; k++) {
                const struct sc_flow *m = &sc->flows[i + k];
                fprintf(out, "    %d %s %d %d %s %s\n", i + k + 1, m->name, m->src, m->dst,
                        secs(m->start, b1, sizeof b1),
                        m->stop >= 0 ? secs(m->stop, b2, sizeof b2) : "-1");
            }
            fprintf(out, "} {\n");
            flow_body(out, o, f, "$k", "$name", "$src", "$dst", "$start", "$stop", 1);
            fprintf(out, "}\n");
            i += g->count - 1;
            continue;
        }
        char k[16], src[16], dst[16];
        snprintf(k, sizeof k, "%d", i + 1);
        snprintf(src, sizeof src, "%d", f->src);
        snprintf(dst, sizeof dst, "%d", f->dst);
        fprintf(out, "\n# flow %d: %s, %s -> %s\n", i + 1, f->name, sc->nodes[f->src].name,
                sc->nodes[f->dst].name);
        flow_body(out, o, f, k, f->name, src, dst, secs(f->start, b1, sizeof b1),
                  f->stop >= 0 ? secs(f->stop, b2, sizeof b2) : "", 0);
    }
}

int ns2_export_write(const struct scenario *sc, const struct ns2_export_opts *o, FILE *out)
{
    char b1[64];
    write_header(sc, o, out);
    fprintf(
        out,
        "\n# after every drop line: exact time and every flow's cwnd_ (Tcl prints %%g)\n"
        "proc tc_windows {line} {\n    global ns tf tcp\n"
        "    set s \"tcpchaos-w [$ns now]\"\n"
        "    foreach k [lsort -integer [array names tcp]] { append s \" [$tcp($k) set cwnd_]\" }\n"
        "    puts $tf $s\n}\n");
    if (!trace_wide(sc->nflows, sc->windows)) /* losses.csv's narrow layout: the loser's only */
        fprintf(out,
                "proc tc_windows {line} {\n    global ns tf tcp\n"
                "    puts $tf \"tcpchaos-w1 [$ns now] [$tcp([lindex $line 7]) set cwnd_]\"\n}\n");
    write_links(sc, out);
    write_flows(sc, o, out);
    fprintf(out, "\nproc finish {} {\n    global ns tf tcp\n");
    if (o->trace_all) fprintf(out, "    global af\n    $ns flush-trace\n    close $af\n");
    fprintf(out, "    foreach k [lsort -integer [array names tcp]] {\n"
                 "        set s \"tcpchaos-f $k\"\n"
                 "        foreach v {ack_ ndatapack_ nrexmitpack_ nrexmit_ ndatabytes_} {\n"
                 "            append s \" $v [$tcp($k) set $v]\"\n        }\n"
                 "        puts $tf $s\n    }\n"
                 "    puts $tf \"tcpchaos-end [$ns now]\"\n    close $tf\n    exit 0\n}\n");
    fprintf(out, "$ns at %s \"finish\"\n$ns run\n", secs(sc->duration, b1, sizeof b1));
    return ferror(out) ? -1 : 0;
}

/* scenario.h: a scenario file (libconfig) parsed into plain data. Everything downstream (the
 * packet-level simulator, the fluid model, the ns-2 exporter) reads this struct, never the file.
 *
 * Every TCP parameter keeps its ns-2 name (packetSize_, window_, tcpTick_, ...) so that an ns-2
 * user recognises it; their defaults are ns-2.35's `Agent/TCP` defaults. */
#ifndef TC_SCENARIO_H
#define TC_SCENARIO_H

#include <stdint.h>

#include "core/time.h"
#include "net/queue.h"

/* Nothing here has a fixed capacity: nodes, links, flows and names are sized from the file
 * (scenario_free releases them). A scenario too large for the memory is refused before anything
 * is allocated, from scenario_estimate (net/scenario_size.c). */
/* The most flows a scenario can declare (flow ids and word codes are ints); memory runs out first
 * in practice (net/scenario_size.c estimates it before anything is allocated). */
#define SC_FLOWS_MAX 0x3fffffff
#define TCP_PRODUCE_MAX 1073741824 /* ns-2's TCP_MAXSEQ: an FTP `produce` count up to it */

/* The sender classes a scenario can name (`type`): ns-2.35's Agent/TCP (Tahoe),
 * Agent/TCP/Reno, Agent/TCP/Newreno and Agent/TCP/Sack1. The engine makes each flow's sender the
 * agent type of that ns-2 class name (tcp/agents.c). */
enum tcp_type { TCP_RENO = 0, TCP_TAHOE, TCP_NEWRENO, TCP_SACK1, TCP_NTYPES };
const char *tcp_type_class(enum tcp_type t); /* "Agent/TCP/Reno", ... */

/* ns-2.35 Agent/TCP parameters we model (names as in ns-default.tcl); the ones of one class
 * only (Agent/TCP/Newreno's) are marked. */
struct tcp_params {
    enum tcp_type type;
    int packetSize_;       /* payload bytes; wire size adds tcpip_base_hdr_size_ */
    double window_;        /* receiver (advertised) window wnd_, packets */
    double windowInit_;    /* initial window, packets */
    int windowInitOption_; /* 1: windowInit_; 2: RFC 3390 by size */
    int syn_;              /* seqno 0 is a 40-byte SYN */
    int delay_growth_;     /* cwnd = 1 until the SYN is acked */
    double tcpTick_;       /* timer granularity, s */
    double minrto_, maxrto_, rtxcur_init_;
    int srtt_init_, rttvar_init_; /* integers in ns-2 (bound as int): seconds */
    int T_SRTT_BITS, T_RTTVAR_BITS, rttvar_exp_;
    int numdupacks_;
    int bugFix_, bugfix_ss_;
    int precisionReduce_; /* 0: halve to int(int(cwnd)/2) (ns-2b5, the paper); 1: cwnd/2 */
    int rfc2988_;
    int singledup_; /* limited transmit on the 1st and 2nd dupack */
    int exitFastRetrans_;
    int maxburst_;
    int maxcwnd_;
    double decrease_num_, increase_num_;
    int windowOption_; /* only 1 (standard Reno increase) is modelled */
    int restart_bugfix_, slow_start_restart_;
    int tcpip_base_hdr_size_;
    int useHeaders_;
    int timerfix_;
    int aggressive_maxburst_;
    int max_ssthresh_;
    double boot_time_; /* RTT-sampling clock offset in [0, tcpTick_); <0: draw as ns-2 does */
    /* logic switches with no ns-2 parameter (tcpchaos names; 1 = ns-2.35, 0 = ns-2.1b5) */
    int exitedState_;    /* Reno: a new ACK after fast retransmit ends the dupack state */
    int newtimerMaxseq_; /* newtimer() also re-arms when ackno < maxseq_ or cwnd_ < 1 */
    /* Agent/TCP/Newreno only */
    int newreno_changes_;          /* only 0 (ns-2's default) is modelled */
    int newreno_changes1_;         /* reset the timer on the first partial ACK only */
    int partial_window_deflation_; /* deflate dupwnd_/cwnd_ by the partial ACK's amount */
    int exit_recovery_fix_;        /* on leaving recovery cwnd_ = min(ssthresh_, outstanding) */
    /* Agent/TCP/Sack1 only */
    int partial_ack_;   /* a partial ACK sends two holes at once */
    uint64_t typed_set; /* which class-specific parameters were given (bit per tp_table row) */
};

/* The modelled Agent/TCP parameters, one row each in struct order (net/scenario.c): the scenario
 * parser reads them by name, export-ns2 writes back the ns-2.35 ones as ns-2's Tcl binds them. */
enum tp_type { TP_INT, TP_DBL, TP_BOOL, TP_FLAG }; /* FLAG: a boolean that ns-2 binds as an int */
struct tp_desc {
    const char *name;
    enum tp_type type;
    size_t off; /* in struct tcp_params: an int, or a double for TP_DBL */
    int owner;  /* -1: every Agent/TCP class; else the one enum tcp_type that has it */
    int ns2;    /* 1: an ns-2.35 parameter; 0: tcpchaos's own, or one ns-2 draws itself */
};
const struct tp_desc *tcp_param_table(size_t *n);

/* The receiver classes a flow can name (`sink = { type = ...; }`): ns-2.35's Agent/TCPSink,
 * Agent/TCPSink/DelAck, Agent/TCPSink/Sack1 and Agent/TCPSink/Sack1/DelAck, with their own
 * parameters and ns-2.35's defaults. */
enum sink_type { SINK_TCPSINK = 0, SINK_DELACK, SINK_SACK1, SINK_SACK1_DELACK, SINK_NTYPES };
const char *sink_type_class(enum sink_type t); /* "Agent/TCPSink", ... */
struct sink_params {
    enum sink_type type;
    double interval_;           /* DelAck: the delay, s (ns-2: 100ms) */
    int RFC2581_immediate_ack_; /* DelAck: acknowledge a gap-filling arrival at once */
    int SYN_immediate_ack_;     /* DelAck: acknowledge seqno 0 at once */
    int maxSackBlocks_;         /* Sack1: SACK blocks per ACK, 0..3 (ns-2: 3) */
    int typed_set;              /* DelAck's (bit 0) or Sack1's (bit 1) parameters were given */
};

struct sc_node {
    char *name;
};

/* A duplex link a<->b. Direction 0 is a->b, direction 1 is b->a. */
struct sc_link {
    int a, b;                   /* node indices */
    int64_t rate_bps[2];        /* bits per second */
    tc_time delay[2];           /* one-way propagation, ns */
    int limit[2];               /* queue limit_ (packets) of each direction */
    struct queue_conf queue[2]; /* each direction's discipline and its parameters */
    double cost;                /* routing cost (ns-2: 1) */
    int line;                   /* line in the scenario file, for messages */
};

struct sc_flow {
    char *name;
    int src, dst;  /* node indices: sender agent and sink */
    tc_time start; /* FTP start */
    tc_time stop;  /* FTP stop, or -1: runs to the end */
    struct tcp_params tcp;
    int32_t produce;      /* FTP `produce N` at start (N packets, seqnos 0..N-1); 0: `start` */
    int sink_packetSize_; /* ACK size, bytes (ns-2: 40) */
    struct sink_params sink;
    int sink_MWS_; /* sink receive ring (ns-2 MWS): 0 = grows (2.35), N = fixed (2.1b5) */
    int line;
};

/* A flow or link group of the file (docs/scenarios.md "Groups"): count members expanded in
 * place, entries first .. first+count-1 of flows[] or links[]. Kept so that export-ns2 can
 * write the group back as a Tcl loop. */
struct sc_group {
    int links; /* 1: links[], 0: flows[] */
    int first, count;
    int line;
};

enum cwnd_mode { CWND_OFF = 0, CWND_EVERY, CWND_GRID };
/* losses.csv's windows (docs/formats.md): every flow's (the paper's layout), the losing flow's
 * only, or auto: every flow's up to TRACE_WIDE_MAX flows (core/trace.h). */
enum windows_mode { WIN_AUTO = 0, WIN_ALL, WIN_LOSER };

/* The optional top-level `model` group, kept as text for the fluid model (model/model_params.c
 * interprets it; the packet engine ignores it). */
struct sc_setting {
    char key[32];
    char value[256];
    int line;
};

struct scenario {
    char file[1024];
    char name[64];
    uint64_t hash; /* FNV-1a of the file bytes and every --set override */
    tc_time duration;
    uint64_t seed;
    int compat;    /* enum compat_profile (net/compat.h): whose defaults */
    int rng;       /* enum rng_kind (core/rng_lcg.h): the generator boot_time_ is drawn from */
    int sink_MWS_; /* default of the flows' sink_MWS_ */
    int nnodes, nlinks, nflows;
    struct sc_node *nodes; /* nnodes of them */
    struct sc_link *links;
    struct sc_flow *flows;
    int cap_nodes, cap_links, cap_flows; /* allocated entries */
    /* output options (command-line flags override) */
    enum cwnd_mode cwnd;
    tc_time cwnd_dt;
    enum windows_mode windows;
    char ns2_trace[1024];
    int nmodel;
    struct sc_setting *model;
    int ngroups, cap_groups;
    struct sc_group *groups;
};

/* The paper's Fig. 1 class: one shared drop-tail bottleneck. Filled by scenario_bottleneck(). */
struct sc_bottleneck {
    int link, dir; /* the shared queue */
    double C0_bps; /* its rate */
    int B;         /* its limit_ */
    int P_bytes;   /* on-wire data packet size (all flows equal) */
    double T0_s;   /* round-trip propagation common to all flows */
    double *Ti_s;  /* nflows: each flow's own round-trip propagation part (owned) */
    double Q;      /* B + C0*T0/P + C0*sum(Ti)/(N*P), C0 in bytes/s */
};

void tcp_params_ns2_defaults(struct tcp_params *p);

/* Parse FILE, then apply overrides "key=value" (libconfig paths; flows.NAME.x and links.A-B.x
 * address list entries by name). On error: message "FILE:LINE: field: what" in err, returns -1. */
int scenario_load(struct scenario *sc, const char *file, const char *const *overrides,
                  int noverrides, char *err, int errlen);

/* Release what scenario_load allocated (the struct itself is the caller's); safe on a zeroed or
 * already released scenario. */
void scenario_free(struct scenario *sc);
/* Deep copy: dst is independent of src (scenario_free both). 0, or -1 out of memory. */
int scenario_copy(struct scenario *dst, const struct scenario *src);

int scenario_node(const struct scenario *sc, const char *name); /* index or -1 */
/* "auto", "all", "loser" -> *m; -1 for anything else. */
int scenario_windows_mode(const char *v, enum windows_mode *m);
/* 0 and fills b when the scenario has one bottleneck all flows share; -1 with a reason. On 0,
 * release b->Ti_s with scenario_bottleneck_free. */
int scenario_bottleneck(const struct scenario *sc, struct sc_bottleneck *b, char *why, int len);
void scenario_bottleneck_free(struct sc_bottleneck *b);

/* ---- size and memory (net/scenario_size.c) ---- */

/* What a scenario's size is, as counted from the file before anything is allocated. */
#define SC_WORKING_WINDOW 100
struct sc_size {
    int64_t nodes, links, flows;
    int64_t routers;    /* nodes with more than one link (0: not known yet, not counted) */
    double window_pkts; /* sum over flows of min(window_, SC_WORKING_WINDOW) */
    double queue_pkts;  /* sum over link directions of limit_ */
    /* where the file declares most of them (for the message): line and field, or 0 */
    int line_links, line_flows;
    char field_links[80], field_flows[80];
};
/* Bytes a scenario of this size needs at most to load and run (scenario, routing, simulation,
 * packet pool, output buffers): an estimate made before allocating, so that a scenario beyond
 * the memory is refused with a message rather than killed. The field that dominates is named in
 * *field ("flows", "nodes" or "links"). */
double scenario_estimate(const struct sc_size *z, const char **field);
/* Bytes this process may allocate: the smallest of physical memory, RLIMIT_AS and RLIMIT_DATA
 * (the environment variable TCPCHAOS_MEM_LIMIT, bytes, overrides it: for tests). */
double scenario_mem_limit(void);

#endif

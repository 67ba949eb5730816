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

#define SC_NAME_MAX 32
#define SC_MAX_NODES 256
#define SC_MAX_LINKS 512
#define SC_MAX_FLOWS 64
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
    char name[SC_NAME_MAX];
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
    char name[SC_NAME_MAX];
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

enum cwnd_mode { CWND_OFF = 0, CWND_EVERY, CWND_GRID };

/* The optional top-level `model` group, kept as text for the fluid model (model/model_params.c
 * interprets it; the packet engine ignores it). */
#define SC_MODEL_MAX 32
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
    struct sc_node nodes[SC_MAX_NODES];
    struct sc_link links[SC_MAX_LINKS];
    struct sc_flow flows[SC_MAX_FLOWS];
    /* output options (command-line flags override) */
    enum cwnd_mode cwnd;
    tc_time cwnd_dt;
    char ns2_trace[1024];
    int nmodel;
    struct sc_setting model[SC_MODEL_MAX];
};

/* The paper's Fig. 1 class: one shared drop-tail bottleneck. Filled by scenario_bottleneck(). */
struct sc_bottleneck {
    int link, dir;             /* the shared queue */
    double C0_bps;             /* its rate */
    int B;                     /* its limit_ */
    int P_bytes;               /* on-wire data packet size (all flows equal) */
    double T0_s;               /* round-trip propagation common to all flows */
    double Ti_s[SC_MAX_FLOWS]; /* each flow's own round-trip propagation part */
    double Q;                  /* B + C0*T0/P + C0*sum(Ti)/(N*P), C0 in bytes/s */
};

void tcp_params_ns2_defaults(struct tcp_params *p);

/* Parse FILE, then apply overrides "key=value" (libconfig paths; flows.NAME.x and links.A-B.x
 * address list entries by name). On error: message "FILE:LINE: field: what" in err, returns -1. */
int scenario_load(struct scenario *sc, const char *file, const char *const *overrides,
                  int noverrides, char *err, int errlen);

int scenario_node(const struct scenario *sc, const char *name); /* index or -1 */
/* 0 and fills b when the scenario has one bottleneck all flows share; -1 with a reason. */
int scenario_bottleneck(const struct scenario *sc, struct sc_bottleneck *b, char *why, int len);

#endif

/* tcp.h: ns-2.35's Agent/TCP/Reno sender (one-way TCP, packet-counted sequence numbers).
 *
 * The window rules (how cwnd_ and ssthresh_ move on a new ACK, a fast retransmit, a timeout)
 * are one small table of operations, `struct tcp_cc_ops`, in tcp/reno_cc.c. The loss-recovery
 * machinery (dupack counting, fast recovery with window inflation, the retransmission timer
 * and RTT estimator, send_much) is in tcp/reno.c and tcp/rtt.c and calls the table. Variable
 * names follow ns-2 (t_seqno_ -> t_seqno, ...) so the code can be read side by side with it. */
#ifndef TC_TCP_H
#define TC_TCP_H

#include <stdint.h>

#include "core/time.h"
#include "net/scenario.h"

struct sim;
struct tcp;

/* Congestion-window rules: what Reno does to cwnd_/ssthresh_, and nothing else. */
struct tcp_cc_ops {
    const char *name;
    void (*init)(struct sim *s, struct tcp *t);            /* initial cwnd_ and ssthresh_ */
    void (*syn_acked)(struct sim *s, struct tcp *t);       /* delay_growth_: open to windowInit_ */
    void (*on_newack)(struct sim *s, struct tcp *t);       /* ns-2 opencwnd() */
    void (*on_dupack_loss)(struct sim *s, struct tcp *t);  /* fast retransmit: halve */
    void (*on_timeout)(struct sim *s, struct tcp *t);      /* RTO: ssthresh_ = w/2, cwnd_ = 1 */
    void (*on_idle_timeout)(struct sim *s, struct tcp *t); /* RTO with nothing outstanding */
};
extern const struct tcp_cc_ops reno_cc;

enum {
    CWND_ACTION_NONE = 0,
    CWND_ACTION_DUPACK = 1,
    CWND_ACTION_TIMEOUT = 2,
    CWND_ACTION_ECN = 3,
    CWND_ACTION_EXITED = 4
};

#define TCP_MAXSEQ 1073741824 /* ns-2's "infinite" FTP backlog */

struct tcp {
    int flow, node, peer;
    struct tcp_params p;
    const struct tcp_cc_ops *cc;
    /* sequence state */
    int32_t t_seqno, curseq, highest_ack, last_ack, maxseq, recover;
    int dupacks, dupwnd;
    /* window state */
    double cwnd;  /* cwnd_ */
    int ssthresh; /* ssthresh_ (an int in ns-2) */
    double wnd_init;
    int first_decrease, last_cwnd_action;
    int cong_action; /* mark the next new packet (ns-2 cong_action_, a trace flag only) */
    /* RTT estimator (ticks, fixed point as ns-2) and retransmission timer */
    int rtt_active;
    int32_t rtt_seq;
    double rtt_ts; /* ns-2 clock at the timed send */
    int t_rtt, t_srtt, t_rttvar, t_backoff;
    double t_rtxcur;
    double boot_time;
    int ev_rtx, ev_start, ev_stop;
    /* The retransmission timer is re-armed on nearly every ACK. Its heap entry is moved only
     * when the expiry gets earlier; otherwise the true key is kept here and the entry, when it
     * fires early, re-arms itself with it: same event order, one heap move per RTO instead of
     * per ACK. */
    int rtx_armed;
    tc_time rtx_time, rtx_stamp;
    int32_t rtx_sub;
    double rtx_clk;
    double rto_cached;
    tc_time rto_ns;
    uint64_t rtx_seq;
    int started;
    /* statistics */
    uint64_t ndatapack, nrexmitpack, nackpack, nrexmit, nfastrx, drops;
    double cwnd_area; /* integral of cwnd_ dt (packet-ns), for the time-average */
    tc_time cwnd_since, active_since;
};

void tcp_init(struct tcp *t, int flow, int node, int peer, const struct tcp_params *p,
              double boot_time);
void tcp_start(struct sim *s, struct tcp *t);              /* FTP start: infinite backlog */
void tcp_stop(struct sim *s, struct tcp *t);               /* FTP stop: no new data */
void tcp_produce(struct sim *s, struct tcp *t, int32_t n); /* FTP produce n: n packets */
void tcp_recv(struct sim *s, struct tcp *t, int32_t pkt);  /* an ACK arrived */
void tcp_rtx_fired(struct sim *s, struct tcp *t);          /* the timer's heap entry fired */
void tcp_timeout(struct sim *s, struct tcp *t);            /* the retransmission timeout proper */
void tcp_set_cwnd(struct sim *s, struct tcp *t, double v); /* every cwnd_ assignment */
int tcp_window(const struct tcp *t); /* Reno window(): int(cwnd_) + dupwnd_, <= wnd_ */
double tcp_windowd(const struct tcp *t);

/* rtt.c: the RFC 2988 estimator in ns-2's fixed-point ticks */
void rtt_init(struct tcp *t);
void rtt_update(struct tcp *t, double now, double tao); /* ns-2 clock seconds */
double rtt_timeout(const struct tcp *t);
void rtt_backoff(struct tcp *t);

#endif

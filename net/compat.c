/* compat.c: the ns-2.1b5 profile's defaults, each from ns-2.1b5's own source (git conversion of
 * ns-2's CVS, github.com/Raj64742/ns2, commit 8cdf428b705b, VERSION 2.1b5, 17 March 1999; file
 * and line cited). Where ns-2.1b5 has no parameter, the value is the one that makes ns-2.35's
 * later code behave as 2.1b5's (docs/ns2-2.1b5.md gives both versions' code paths). */
#include "net/compat.h"

#include <string.h>

#include "net/scenario.h"

int compat_lookup(const char *name)
{
    if (!strcmp(name, "ns-2.35")) return COMPAT_NS235;
    if (!strcmp(name, "ns-2.1b5")) return COMPAT_NS21B5;
    return -1;
}

const char *compat_name(int profile)
{
    return profile == COMPAT_NS21B5 ? "ns-2.1b5" : "ns-2.35";
}

void compat_tcp_defaults(int profile, struct tcp_params *p)
{
    tcp_params_ns2_defaults(p);
    if (profile != COMPAT_NS21B5) return;
    /* tcl/lib/ns-default.tcl (2.1b5) */
    p->windowInit_ = 1;    /* :69 Agent/TCP set windowInit_ 1 */
    p->syn_ = 0;           /* :71 syn_ false: packet 0 is data */
    p->tcpTick_ = 0.1;     /* :84 */
    p->maxrto_ = 100000;   /* :85 */
    p->rtxcur_init_ = 6.0; /* :88 */
    p->delay_growth_ = 0;  /* :122 */
    /* parameters ns-2.1b5 does not have, at the value that reproduces its code */
    p->minrto_ = 0;          /* tcp.cc:249-266 rtt_timeout(): no minimum but 2 ticks */
    p->rfc2988_ = 0;         /* tcp.cc:252 rtxcur * backoff; :314 rtt_backoff() caps at 64 */
    p->precisionReduce_ = 0; /* tcp.cc:635 slowdown(): halfwin = int(window() / 2) */
    p->useHeaders_ = 0;      /* tcp.cc:345-356 output(): a data packet is packetSize_ bytes */
    p->singledup_ = 0;       /* tcp-reno.cc:86-92: no limited transmit */
    p->timerfix_ = 0;        /* tcp.cc:667 newack(): newtimer() before the RTT update */
    p->exitFastRetrans_ = 0; /* tcp-reno.cc:86-91: dupwnd_ = 3 after every 3rd dupack */
    p->bugfix_ss_ = 0;       /* tcp-reno.cc:136, tcp.cc:892-941: no first-packet fixes */
    /* logic switches (tcpchaos names: ns-2 has no parameter) */
    p->exitedState_ = 0;    /* tcp-reno.cc:75-80: a new ACK leaves last_cwnd_action_ DUPACK */
    p->newtimerMaxseq_ = 0; /* tcp.cc:537-544 newtimer(): only t_seqno_ > ackno re-arms */
}

int compat_rng(int profile)
{
    return profile == COMPAT_NS21B5 ? RNG_LCG16807 : RNG_MRG32K3A;
}

int compat_sink_mws(int profile)
{
    return profile == COMPAT_NS21B5 ? 1024 : 0; /* tcp-sink.h:45 #define MWS 1024 (2.1b5) */
}

int compat_rng_lookup(const char *name)
{
    if (!strcmp(name, "MRG32k3a")) return RNG_MRG32K3A;
    if (!strcmp(name, "LCG16807")) return RNG_LCG16807;
    return -1;
}

const char *compat_rng_name(int rng)
{
    return rng == RNG_LCG16807 ? "LCG16807" : "MRG32k3a";
}

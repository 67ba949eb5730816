/* compat.h: named compatibility profiles, i.e. which ns-2 release a scenario's defaults and logic
 * follow. "ns-2.35" (the default) is what tcpchaos reproduces event for event; "ns-2.1b5" is the
 * March 1999 release the paper used (docs/ns2-2.1b5.md). A profile only chooses defaults: every
 * value it sets is also a named scenario setting that a scenario may override. */
#ifndef TC_COMPAT_H
#define TC_COMPAT_H

#include "core/rng_lcg.h" /* enum rng_kind */

struct tcp_params;

enum compat_profile { COMPAT_NS235 = 0, COMPAT_NS21B5 = 1 };

/* The profile named NAME ("ns-2.35", "ns-2.1b5"), or -1. */
int compat_lookup(const char *name);
const char *compat_name(int profile);
/* Agent/TCP/Reno defaults of the profile (ns-2.35's are tcp_params_ns2_defaults). */
void compat_tcp_defaults(int profile, struct tcp_params *p);
/* The default RNG the profile draws boot_time_ from. */
int compat_rng(int profile);
/* The TCPSink's receive ring (ns-2 MWS): 0 = grows as needed (ns-2.35), 1024 (ns-2.1b5). */
int compat_sink_mws(int profile);
/* "MRG32k3a" / "LCG16807" <-> enum rng_kind (-1 if unknown) */
int compat_rng_lookup(const char *name);
const char *compat_rng_name(int rng);

#endif

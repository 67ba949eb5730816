/* time.h: simulated time is an int64 count of nanoseconds (about 292 years of range). Integer
 * time makes equal-time events exact and runs bit-for-bit reproducible. (Where a link's packet
 * time is not a whole ns, the scheduler also carries the exact fraction: core/sched.h.) */
#ifndef TC_TIME_H
#define TC_TIME_H

#include <stdint.h>

typedef int64_t tc_time;

#define TC_NS ((tc_time)1)
#define TC_US ((tc_time)1000)
#define TC_MS ((tc_time)1000000)
#define TC_S ((tc_time)1000000000)
#define TC_NEVER INT64_MAX

/* The largest time any input may give (duration, start/stop, delays, RTO bounds, intervals,
 * command-line times): 1e9 s, about 31.7 years. Every time-valued input is checked against it
 * when parsed (exit 2 naming the field and this limit), so that the sums the simulation forms
 * from a few inputs (now + RTO, a queue's backlog + delay, ...) stay far inside int64 ns. */
#define TC_TIME_INPUT_MAX ((tc_time)1000000000 * TC_S)
#define TC_TIME_INPUT_MAX_S 1e9

/* a + b for a time computed from user input: saturates at TC_NEVER (a time after the end of
 * any run; INT64_MIN below) instead of overflowing, which C leaves undefined. With the input
 * bounds above it never saturates in a valid run; it makes an out-of-range sum harmless. */
static inline tc_time tc_time_add(tc_time a, tc_time b)
{
    tc_time r;
    if (__builtin_add_overflow(a, b, &r)) return b > 0 ? TC_NEVER : INT64_MIN;
    return r;
}

static inline double tc_to_s(tc_time t)
{
    return (double)t / 1e9;
}
/* Nearest ns to a seconds value (used for user input, never in the event path). */
tc_time tc_from_s(double s);
/* "200ms", "1.5s", "10us", "0.2" (seconds). 0 on success, -1 on a malformed string. A time
 * beyond int64 ns gives TC_NEVER: callers check the result against TC_TIME_INPUT_MAX. */
int tc_parse_time(const char *s, tc_time *out);
/* "1Mb", "10Mb", "1.5Gb", "64kb", "1000000" (bits/s; ns-2 suffixes k/M/G, then 'b'/"bps" for
 * bits or, as ns-2, 'B'/"Bps" for bytes). */
int tc_parse_rate(const char *s, int64_t *bps);
/* Serialisation time of BYTES at BPS, exact to the ns (rounded to nearest). */
tc_time tc_txtime(int bytes, int64_t bps);

#endif

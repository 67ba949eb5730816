/* cmp_metrics.h: the numbers `tcpchaos compare` puts side by side, computed from run dirs. */
#ifndef TC_CMP_METRICS_H
#define TC_CMP_METRICS_H

#include "analysis/rundir.h"

#define CMP_TIME_TOL 1e-6 /* loss events differ when times differ by more than 1 us */
#define CMP_MAX_WORD 8
#define CMP_MAX_CLOUD 4000 /* energy distance uses at most this many points per cloud */

/* 0-based index of the first loss event that differs (flow or seqno differ, or time by more than
 * CMP_TIME_TOL, or present in only one run); -1 when both streams are identical. */
long cmp_first_diff(const struct rundir *a, const struct rundir *b);
/* Mean window of flow k (1-based) over its own loss events; NAN if it lost nothing. */
double cmp_mean_w_at_loss(const struct rundir *r, int k);
/* Jensen-Shannon divergence (bits, 0..1) of the distributions of overlapping length-n words of
 * the loss-flow sequence. NAN when either run has fewer than n losses. */
double cmp_word_jsd(const struct rundir *a, const struct rundir *b, int n);
/* Energy distance 2E|X-Y| - E|X-X'| - E|Y-Y'| (Euclidean, packets) between the window vectors
 * at loss (the Poincare-section clouds); each cloud thinned to CMP_MAX_CLOUD points by an even
 * stride. NAN when the flow counts differ or a cloud is empty. */
double cmp_energy_distance(const struct rundir *a, const struct rundir *b);

#endif

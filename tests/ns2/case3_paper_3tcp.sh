# Case 3: paper-3tcp, 20,000 s: same winner, per-flow throughput share within 0.5 pp, per-flow
# drops and timeouts within 5%; prints the index of the first differing loss event.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg p3
agree p3
finish

# Case 3: paper-3tcp, 20,000 s: README's headline claim, asserted exactly: the loss stream is
# ns-2.35's, event for event (same flow, seqno, time within 1 us; 6299 events). Also same winner,
# per-flow throughput share within 0.5 pp, per-flow drops and timeouts within 5%.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg p3
same_losses p3 6299
agree p3
finish

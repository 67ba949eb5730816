# Case 5 (beyond the issue): a 2-flow scenario whose event times are all multiples of 2^-9 s, so
# int64-ns and ns-2's double time are both exact: 20,000 s, every loss event identical. It checks
# the Reno/sink/queue/link semantics apart from floating-point tie-breaking.
. "$(dirname "$0")/common.bash"
both ns2-exact-2tcp.cfg exact --set duration=20000
same_losses exact
agree exact
finish

# Case 2: two flows with different RTTs through one bottleneck (paper-2tcp), 2,000 s:
# identical loss events.
. "$(dirname "$0")/common.bash"
both paper-2tcp.cfg two --set duration=2000
same_losses two
finish

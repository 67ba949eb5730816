# Case 4: paper-2tcp, 20,000 s: the checks of case 3; the loss stream is ns-2.35's exactly (2695
# events).
. "$(dirname "$0")/common.bash"
both paper-2tcp.cfg p2
same_losses p2 2695
agree p2
finish

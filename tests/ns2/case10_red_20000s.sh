# Case 10: paper-3tcp, 20,000 s, Reno over Queue/RED (ns-2.35's defaults) on the bottleneck: the loss stream is
# ns-2.35's, event for event (4313 events; issue 11's "identical over at least 20,000 s"), with
# the checks of case 3. About 20 s of CPU (ns-2 and tcpchaos) on a sanitizer build.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg red --set links.r0-r1.queue=RED
same_losses red 4313
agree red
finish

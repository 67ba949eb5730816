# Case 9: paper-3tcp, 20,000 s, Sack1 senders and sinks: the loss stream is
# ns-2.35's, event for event (7453 events; issue 11's "identical over at least 20,000 s"), with
# the checks of case 3. About 20 s of CPU (ns-2 and tcpchaos) on a sanitizer build.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg s1 --set tcp.type=Sack1 --set sink.type=Sack1
same_losses s1 7453
agree s1
finish

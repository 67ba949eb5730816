# Case 11: paper-3tcp, 20,000 s, Reno with Agent/TCPSink/DelAck receivers: the loss stream is
# ns-2.35's, event for event (1296 events; issue 11's "identical over at least 20,000 s"), with
# the checks of case 3. About 20 s of CPU (ns-2 and tcpchaos) on a sanitizer build.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg da --set sink.type=DelAck
same_losses da 1296
agree da
finish

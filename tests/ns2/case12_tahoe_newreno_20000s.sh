# Case 12: paper-3tcp, 20,000 s, every sender Agent/TCP (Tahoe), then every sender
# Agent/TCP/Newreno: both loss streams are ns-2.35's, event for event (issue 11's "identical
# over at least 20,000 s" for the senders that case 9 (Sack1) does not cover), with the checks of
# case 3. About 40 s of CPU (ns-2 and tcpchaos, both runs) on a sanitizer build.
. "$(dirname "$0")/common.bash"
both paper-3tcp.cfg tahoe --set tcp.type=Tahoe
same_losses tahoe 7473
agree tahoe
both paper-3tcp.cfg newreno --set tcp.type=Newreno
same_losses newreno 6918
agree newreno
finish

# Case 4: paper-2tcp, 20,000 s: the checks of case 3.
. "$(dirname "$0")/common.bash"
both paper-2tcp.cfg p2
agree p2
finish

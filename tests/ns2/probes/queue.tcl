# Probe: DropTail limit semantics and trace formats (one Reno flow, queue-limit 5).
set ns [new Simulator]
set tf [open one.tr w]
set cf [open one.cwnd w]
set r0 [$ns node]
set r1 [$ns node]
$ns duplex-link $r0 $r1 1Mb 100ms DropTail
$ns queue-limit $r0 $r1 5
$ns trace-queue $r0 $r1 $tf
set tcp [new Agent/TCP/Reno]
$tcp set packetSize_ 512
$tcp set window_ 100000
$tcp set fid_ 1
$ns attach-agent $r0 $tcp
set sink [new Agent/TCPSink]
$ns attach-agent $r1 $sink
$ns connect $tcp $sink
$tcp attach $cf
$tcp trace cwnd_
set ftp [new Application/FTP]
$ftp attach-agent $tcp
$ns at 0.0 "$ftp start"
$ns at 20.0 "close $tf; close $cf; exit 0"
$ns run

# Senders on different nodes: native Node reset order follows [array names Node_]
Agent/TCP/Reno instproc reset {} {
    puts -nonewline "[$self set fid_] "
    $self cmd reset
}
set ns [new Simulator]
for {set i 0} {$i < 12} {incr i} { set n($i) [$ns node] }
for {set i 1} {$i < 12} {incr i} { $ns duplex-link $n(0) $n($i) 1Mb 10ms DropTail }
for {set i 1} {$i < 12} {incr i} {
  set t [new Agent/TCP/Reno]; $t set fid_ $i; $ns attach-agent $n($i) $t
  set s [new Agent/TCPSink]; $ns attach-agent $n(0) $s; $ns connect $t $s
}
$ns at 0.0 {puts ""; exit 0}
$ns run

# Which TCP agent gets which default-RNG draw at `$ns run` (Node reset order)?
Agent/TCP/Reno instproc reset {} {
    global defaultRNG
    puts "reset [$self set fid_] before: [$defaultRNG all-seeds]"
    $self cmd reset
}
set ns [new Simulator]
set r0 [$ns node]
set r1 [$ns node]
set d1 [$ns node]
set d2 [$ns node]
set d3 [$ns node]
$ns duplex-link $r0 $r1 1Mb 200ms DropTail
$ns duplex-link $r1 $d1 10Mb 50ms DropTail
$ns duplex-link $r1 $d2 10Mb 75ms DropTail
$ns duplex-link $r1 $d3 10Mb 100ms DropTail
foreach k {1 2 3} d [list $d1 $d2 $d3] {
  set tcp($k) [new Agent/TCP/Reno]
  puts "created $k: [$defaultRNG all-seeds]"
  $tcp($k) set fid_ $k
  $ns attach-agent $r0 $tcp($k)
  set sink($k) [new Agent/TCPSink]
  $ns attach-agent $d $sink($k)
  $ns connect $tcp($k) $sink($k)
}
$ns at 0.0 {puts "at 0.0: [$defaultRNG all-seeds]"}
$ns at 1.0 {exit 0}
$ns run

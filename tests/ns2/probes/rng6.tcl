for {set i 1} {$i <= 10000} {incr i} { set r [$defaultRNG next-random] }
puts $r

# First six draws of ns-2.35's defaultRNG as Random::uniform(0.01), and their exact states
for {set i 0} {$i < 6} {incr i} { puts "[$defaultRNG testdouble 0.01] [$defaultRNG all-seeds]" }

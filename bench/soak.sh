#!/usr/bin/env bash
# Soak: one long run of EVENTS simulated events (default 10^9), its memory sampled as it goes.
#   bench/soak.sh [SCENARIO] [EVENTS]
# A short run measures the scenario's events per simulated second; the long run gets the
# duration that makes EVENTS. Every 0.2 s the script reads the process's resident set (VmRSS,
# /proc) and how far it got (the last time in its temporary losses.csv); it prints the RSS when
# the run passes 10 % and 50 % of its duration and, at 100 %, the peak (VmHWM, from
# /usr/bin/time's maximum resident set). Memory flat over the run means no growth with
# simulated time: the pool, the links' rings and the heap are sized by the scenario, not by
# its length; losses.csv goes to disk as it is made.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/paper-3tcp.cfg}
events=${2:-1000000000}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target tcpchaos >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/tcpchaos run "$scenario" --duration 2000 -q -o "$work/cal"
rate=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['events'] / d['sim_seconds'])" "$work/cal/summary.json")
dur=$(python3 -c "print(round($events / $rate))")
echo "soak: $scenario, $events events: $dur simulated s ($rate events per simulated s)"
t0=$(date +%s.%N)
/usr/bin/time -f '%M' -o "$work/peak" build/tcpchaos run "$scenario" --duration "$dur" -q -o "$work/run" &
tpid=$!
pid=""
marks=(10 50)
while kill -0 "$tpid" 2>/dev/null; do
    [ -z "$pid" ] && pid=$(pgrep -P "$tpid" -x tcpchaos || true)
    if [ -n "$pid" ] && [ ${#marks[@]} -gt 0 ]; then
        f=$(compgen -G "$work/run.tmp.*/losses.csv" | head -1 || true)
        if [ -n "$f" ]; then
            t=$(tail -c 4096 "$f" | tail -n 1 | cut -d, -f1)
            rss=$(awk '/^VmRSS/ { print $2 }' "/proc/$pid/status" 2>/dev/null || true)
            if [ -n "$rss" ] && [[ $t =~ ^[0-9.]+$ ]] &&
                awk -v t="$t" -v d="$dur" -v m="${marks[0]}" 'BEGIN { exit !(t >= d * m / 100) }'; then
                el=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
                printf '%3s%%: sim %.0f s, RSS %.1f MB (%s s wall)\n' "${marks[0]}" "$t" \
                    "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')" "$el"
                marks=("${marks[@]:1}")
            fi
        fi
    fi
    sleep 0.2
done
wait "$tpid"
el=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
ev=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['events'])" "$work/run/summary.json")
printf '100%%: sim %s s, peak RSS %.1f MB (%s s wall, %s events)\n' "$dur" \
    "$(awk -v k="$(cat "$work/peak")" 'BEGIN { print k / 1024 }')" "$el" "$ev"

# Full-trace identity: `tcpchaos run --ns2-trace` against ns-2.35's own `$ns trace-all` of the
# exported script, byte for byte (every + - r d line of every queue: time, nodes, type, size,
# flags, fid, ports, seqno, uid). single-loss for 30 s and paper-2tcp for 300 s (~770,000 lines).
. "$(dirname "$0")/common.bash"
for case in "single-loss.cfg sl" "paper-2tcp.cfg p2 --set duration=300"; do
    set -- $case
    scen="$TCPCHAOS_SRC/scenarios/$1" name=$2
    shift 2
    "$TCPCHAOS" export-ns2 "$scen" -o "$WORK/$name.tcl" --trace "$WORK/$name.tr" \
        --trace-all "$WORK/$name.all" "$@"
    (cd "$WORK" && ns "$name.tcl" >/dev/null)
    run=()
    [ $# -gt 0 ] && run=(--duration 300)
    "$TCPCHAOS" run "$scen" -q -o "$WORK/$name.run" --ns2-trace "$WORK/$name.ours" "${run[@]}"
    n=$(wc -l <"$WORK/$name.all")
    if cmp -s "$WORK/$name.all" "$WORK/$name.ours"; then
        echo "$name: $n trace lines byte-identical"
    else
        fail "$name: traces differ: $(cmp "$WORK/$name.all" "$WORK/$name.ours" | head -1)"
        diff "$WORK/$name.all" "$WORK/$name.ours" | head -6
    fi
    [ "$n" -gt 1000 ] || fail "$name: only $n lines in ns-2's trace"
done
finish

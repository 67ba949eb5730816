#!/usr/bin/env bash
# storage.sh: failing storage. A full file system (small tmpfs mounts, when this machine lets
# the test mount one: root), a read-only file system (same), a directory the user cannot write
# (not root), a path through a regular file, and /dev/full as standard output: each gives a
# message naming the cause, exit 1, and nothing that looks finished (no output directory or
# file under the final name, no NAME.tmp.PID, an earlier analysis untouched).
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
tl_tmpdir W storage
mounts=()
cleanup() {
    for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done
    chmod -R u+w "$W" 2>/dev/null
    rm -rf "$W"
}
trap cleanup EXIT
S3=$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg
# expect NAME RC WANT DIR CMD...: exit RC, stderr has WANT, DIR holds nothing but what it held
expect() {
    local name=$1 want_rc=$2 want=$3 dir=$4
    shift 4
    local before
    before=$(ls -A "$dir" 2>/dev/null | sort | tr '\n' ' ')
    "$@" >/dev/null 2>"$W/err"
    local rc=$? why=""
    [ $rc -eq "$want_rc" ] || why="$why exit $rc;"
    grep -qF -- "$want" "$W/err" || why="$why no '$want' in: $(head -c 300 "$W/err");"
    local after
    after=$(ls -A "$dir" 2>/dev/null | sort | tr '\n' ' ')
    [ "$before" = "$after" ] || why="$why $dir changed: [$before] -> [$after];"
    tl_verdict "$name" "$why"
}
mnt() { # mnt DIR OPTIONS: 0 if mounted
    mkdir -p "$1"
    [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o "$2" tcpchaos-test "$1" 2>/dev/null && mounts+=("$1")
}
"$TCPCHAOS" run "$S3" --duration 2000 -q -o "$W/good" || bad "the good run"
"$TCPCHAOS" export-ns2 "$S3" -o "$W/good.tcl" || bad "the good export"
if mnt "$W/full" size=64k; then
    # losses.csv does not fit
    expect "run, full disk (losses.csv)" 1 "No space left on device" "$W/full" \
        "$TCPCHAOS" run "$S3" --duration 5000 -q -o "$W/full/r"
    expect "model, full disk" 1 "No space left on device" "$W/full" \
        "$TCPCHAOS" model "$S3" --duration 5000 -q -o "$W/full/m"
    # a disk with no room left at all (a filler file takes the rest)
    "$TCPCHAOS" run "$S3" --duration 30 -q -o "$W/full/good" || fails=$((fails + 1))
    head -c 1M /dev/zero >"$W/full/filler" 2>/dev/null
    expect "export-ns2, full disk" 1 "No space left on device" "$W/full" \
        "$TCPCHAOS" export-ns2 "$S3" -o "$W/full/x.tcl"
    expect "import-ns2, full disk" 1 "No space left on device" "$W/full" \
        "$TCPCHAOS" import-ns2 "$TCPCHAOS_SRC/tests/fuzz/corpus/ns2trace/single-loss.tr" -o "$W/full/i"
    # a finished run directory on that disk: analyze's analysis/ does not fit
    expect "analyze, full disk" 1 "No space left on device" "$W/full/good" \
        "$TCPCHAOS" analyze "$W/full/good" --no-render
    rm -rf "$W/full/filler" "$W/full/good"
    # two 4 KB pages left: losses.csv may fit, summary.json and the manifest do not
    head -c $((56 * 1024)) /dev/zero >"$W/full/filler" 2>/dev/null
    # the files fit, the manifest written last does not (or summary.json): never finished
    for d in 200 100 50 20; do
        expect "run, disk full at the end (duration $d)" 1 "No space left on device" "$W/full" \
            "$TCPCHAOS" run "$S3" --duration $d -q -o "$W/full/r2"
    done
else
    echo "note: cannot mount a tmpfs here (not root?): the full-disk cases did not run"
fi
if mnt "$W/ro" ro,size=16k; then
    expect "run, read-only file system" 1 "Read-only file system" "$W/ro" \
        "$TCPCHAOS" run "$S3" --duration 10 -q -o "$W/ro/r"
    expect "export-ns2, read-only file system" 1 "Read-only file system" "$W/ro" \
        "$TCPCHAOS" export-ns2 "$S3" -o "$W/ro/x.tcl"
fi
if [ "$(id -u)" -ne 0 ]; then
    mkdir "$W/locked" && chmod 555 "$W/locked"
    expect "run, unwritable directory" 1 "Permission denied" "$W/locked" \
        "$TCPCHAOS" run "$S3" --duration 10 -q -o "$W/locked/r"
fi
: >"$W/plain"
expect "run, a path through a regular file" 1 "Not a directory" "$W" \
    "$TCPCHAOS" run "$S3" --duration 10 -q -o "$W/plain/r"
expect "export-ns2, a path through a regular file" 1 "Not a directory" "$W" \
    "$TCPCHAOS" export-ns2 "$S3" -o "$W/plain/x.tcl"
expect "import-ns2, a path through a regular file" 1 "Not a directory" "$W" \
    "$TCPCHAOS" import-ns2 "$TCPCHAOS_SRC/tests/fuzz/corpus/ns2trace/single-loss.tr" -o "$W/plain/i"
# /dev/full as standard output: the command fails and says so
expect "compare > /dev/full" 1 "writing to standard output failed: No space left" "$W" \
    bash -c "'$TCPCHAOS' compare '$W/good' '$W/good' >/dev/full"
expect "export-ns2 > /dev/full" 1 "writing to standard output failed: No space left" "$W" \
    bash -c "'$TCPCHAOS' export-ns2 '$S3' >/dev/full"
expect "run --ns2-trace - > /dev/full" 1 "No space left" "$W" \
    bash -c "'$TCPCHAOS' run '$S3' --duration 20 --ns2-trace - -o '$W/t' >/dev/full"
tl_done

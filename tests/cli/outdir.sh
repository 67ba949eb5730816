#!/usr/bin/env bash
# tests/cli/outdir.sh: -o never destroys what tcpchaos did not provably write (issue 15, item 1).
# An existing output directory is replaced only when its .tcpchaos manifest lists every entry
# in it (same type, same size) and it holds no symlink; anything else is refused with exit 2,
# a message naming the path and how to proceed, and not one byte changed.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T outdir
SC=scenarios/paper-3tcp.cfg
run() { "$BIN" run "$SC" --duration 10 -q -o "$@"; }
snap() { (cd "$1" && find . -print0 | sort -z | xargs -0 ls -ld --time-style=+%s.%N | awk '{$1=$1};1'; find . -type f -print0 | sort -z | xargs -0 -r md5sum); }
no_temps() { [ -z "$(find "$T" -name '*.tmp.*' -o -name '*.old.*' | head -1)" ]; }

# refused DIR WHAT MSG-REGEX: running into DIR exits 2, says MSG, changes nothing
refused() {
  local dir=$1 what=$2 msg=$3 before after rc
  before=$(snap "$dir")
  run "$dir" 2>"$T/err"; rc=$?
  after=$(snap "$dir")
  check "$what: exit 2 ($rc)" [ $rc -eq 2 ]
  check "$what: nothing changed" [ "$before" = "$after" ]
  check "$what: message names it and says why ($(head -c 200 "$T/err"))" grep -Eq "$msg" "$T/err"
  check "$what: message says how to proceed" grep -q "choose a new name, or remove it by hand" "$T/err"
  check "$what: no temporaries left" no_temps
}

# 1. the issue's reproduction: a foreign summary.json beside the user's files
mkdir -p "$T/d/src"; echo '{}' > "$T/d/summary.json"; echo notes > "$T/d/precious.txt"
echo 'int main(){}' > "$T/d/src/main.c"
refused "$T/d" "foreign files and a foreign summary.json" "$T/d.*not a tcpchaos output"
# 2. nothing but a foreign summary.json (what the old guard took for ours)
mkdir "$T/s"; echo '{"program": "tcpchaos"}' > "$T/s/summary.json"
refused "$T/s" "a lone foreign summary.json" "no .tcpchaos manifest"
# 3. a genuine earlier output is replaced, as before
run "$T/g"; rc=$?
check "genuine output written (exit $rc)" [ $rc -eq 0 ] && [ -s "$T/g/losses.csv" ] && [ -s "$T/g/.tcpchaos" ]
check "manifest lists what was written" python3 -c '
import json, os, sys
d = sys.argv[1]; m = json.load(open(d + "/.tcpchaos"))
assert m["program"] == "tcpchaos" and m["format"] == 1
want = {n: os.path.getsize(d + "/" + n) for n in os.listdir(d) if n != ".tcpchaos"}
assert {n: e["size"] for n, e in m["entries"].items()} == want, (m, want)' "$T/g"
ino=$(stat -c %i "$T/g/losses.csv")
run "$T/g"; rc=$?
check "genuine earlier output replaced (exit $rc)" [ $rc -eq 0 ] && [ "$(stat -c %i "$T/g/losses.csv")" != "$ino" ]
# ... also after analyze added its own analysis/ (which carries its own manifest)
"$BIN" analyze "$T/g" >/dev/null 2>&1; rc=$?
check "analyze into a run directory (exit $rc)" [ $rc -eq 0 ] && [ -s "$T/g/analysis/.tcpchaos" ]
"$BIN" analyze "$T/g" >/dev/null 2>&1; rc=$?
check "analyze again replaces its analysis/ (exit $rc)" [ $rc -eq 0 ]
run "$T/g"; rc=$?
check "run over an analyzed run directory (exit $rc)" [ $rc -eq 0 ] && [ ! -e "$T/g/analysis" ]
# 4. a genuine output plus one foreign file (anywhere in the tree) is the user's now
run "$T/f1"; echo mine > "$T/f1/notes.txt"
refused "$T/f1" "genuine output + a foreign file" "notes.txt was not written by tcpchaos"
run "$T/f2"; "$BIN" analyze "$T/f2" >/dev/null 2>&1; echo mine > "$T/f2/analysis/mine.dat"
refused "$T/f2" "genuine output + a foreign file in analysis/" "analysis/mine.dat was not written by tcpchaos"
run "$T/f3"; mkdir "$T/f3/sub"; echo x > "$T/f3/sub/x"
refused "$T/f3" "genuine output + a foreign subdirectory" "sub.*not a tcpchaos output"
# 5. a file of ours that the user edited
run "$T/e"; echo "# my note" >> "$T/e/losses.csv"
refused "$T/e" "an edited losses.csv" "losses.csv was changed after tcpchaos wrote it"
# 6. a symlink inside (even to something harmless), and a symlink as DIR itself
run "$T/l1"; echo keep > "$T/target.txt"; ln -s "$T/target.txt" "$T/l1/link"
refused "$T/l1" "a symlink inside" "link is a symbolic link"
check "the symlink's target survives" grep -q keep "$T/target.txt"
run "$T/real"; ln -s "$T/real" "$T/l2"
refused "$T/l2" "a symlink as DIR" "l2 is a symbolic link"
check "the symlinked directory survives" [ -s "$T/real/losses.csv" ] && [ -L "$T/l2" ]
# 7. a forged manifest does not cover files it does not list
mkdir "$T/m"; echo data > "$T/m/thesis.tex"
printf '{"program": "tcpchaos", "format": 1, "entries": {}}' > "$T/m/.tcpchaos"
refused "$T/m" "a manifest that does not list a file" "thesis.tex was not written by tcpchaos"
# 8. an empty directory is filled; a regular file is never replaced
mkdir "$T/empty"; run "$T/empty"; rc=$?
check "empty directory filled (exit $rc)" [ $rc -eq 0 ] && [ -s "$T/empty/losses.csv" ]
echo keep > "$T/file"; before=$(md5sum < "$T/file")
run "$T/file" 2>"$T/err"; rc=$?
check "regular file as DIR: exit 2 ($rc), untouched" [ $rc -eq 2 ] && [ "$(md5sum < "$T/file")" = "$before" ]
# 9. every command that writes a directory uses the same guard
"$BIN" model "$SC" --duration 10 -q -o "$T/d" 2>"$T/err"; rc=$?
check "model refuses the user's directory (exit $rc)" [ $rc -eq 2 ] && [ -f "$T/d/precious.txt" ]
mkdir -p "$T/an/analysis"; cp "$T/g/losses.csv" "$T/g/summary.json" "$T/an/"; echo mine > "$T/an/analysis/notes"
"$BIN" analyze "$T/an" >/dev/null 2>"$T/err"; rc=$?
check "analyze refuses a foreign analysis/ (exit $rc)" [ $rc -eq 2 ] && grep -q mine "$T/an/analysis/notes"
"$BIN" butterfly "$SC" --at 5 --delta 0.01 --until 20 -q -o "$T/d" 2>"$T/err"; rc=$?
check "butterfly refuses the user's directory (exit $rc)" [ $rc -eq 2 ] && [ -f "$T/d/precious.txt" ]
# 10. single files: export-ns2 replaces only its own script; --ns2-trace never a foreign file
"$BIN" export-ns2 "$SC" -o "$T/x.tcl"; rc1=$?
"$BIN" export-ns2 "$SC" -o "$T/x.tcl"; rc2=$?
check "export-ns2 replaces its own earlier script (exit $rc1 $rc2)" [ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && [ -s "$T/x.tcl" ]
echo 'my own ns-2 script' > "$T/mine.tcl"
"$BIN" export-ns2 "$SC" -o "$T/mine.tcl" 2>"$T/err"; rc=$?
check "export-ns2 refuses a foreign file (exit $rc)" [ $rc -eq 2 ] && grep -q 'my own' "$T/mine.tcl" && grep -q "mine.tcl" "$T/err"
echo 'precious trace' > "$T/t.tr"
"$BIN" run "$SC" --duration 5 -q -o "$T/tr" --ns2-trace "$T/t.tr" 2>"$T/err"; rc=$?
check "--ns2-trace refuses an existing file (exit $rc)" [ $rc -eq 2 ] && grep -q precious "$T/t.tr" && [ ! -e "$T/tr" ]
check "no temporaries left at the end" no_temps

tl_done

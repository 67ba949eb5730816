#!/usr/bin/env bash
# install.sh BUILD_DIR CC [SANITIZER_FLAGS]: `cmake --install` into a prefix inside the build
# directory, then build examples/butterfly.c against the INSTALLED library with pkg-config
# (nothing from the source tree) and check that it prints what `tcpchaos butterfly` says.
set -u
build=$1 cc=$2 san=${3:-}
prefix=$build/test-prefix
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null || { echo "FAIL: cmake --install"; exit 1; }
fails=0
check() { local n=$1; shift; if "$@"; then echo "ok    $n"; else echo "FAIL  $n"; fails=$((fails + 1)); fi; }
lib=$(find "$prefix" -name 'libtcpchaos.so.0*' | head -1)
check "libtcpchaos.so installed with soname libtcpchaos.so.0" \
    bash -c "objdump -p '$lib' | grep -q 'SONAME *libtcpchaos.so.0$'"
check "header installed" test -f "$prefix/include/tcpchaos.h"
check "CLI installed" test -x "$prefix/bin/tcpchaos"
pc=$(dirname "$(find "$prefix" -name tcpchaos.pc | head -1)")
check "tcpchaos.pc installed" test -f "$pc/tcpchaos.pc"
# only the public API is exported
check "no private symbols exported" \
    bash -c "! nm -D --defined-only '$lib' | awk '{print \$3}' | grep -v '^tc_' | grep -vE '^(_edata|_end|__bss_start|_init|_fini)$' | grep -q ."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp examples/butterfly.c "$work/"
flags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags --libs tcpchaos)
libdir=$(PKG_CONFIG_PATH=$pc pkg-config --variable=libdir tcpchaos)
# shellcheck disable=SC2086
(cd "$work" && $cc -std=c11 -Wall -Werror $san butterfly.c $flags -Wl,-rpath,"$libdir" -o butterfly)
check "example builds against the installed library" test -x "$work/butterfly"
"$work/butterfly" scenarios/paper-3tcp.cfg >"$work/out" 2>&1
check "example runs" test $? -eq 0
cat "$work/out"
# the same experiment on the command line: the first differing loss event agrees
"$prefix/bin/tcpchaos" butterfly scenarios/paper-3tcp.cfg --at 120 --until 200 --delta 0.01 \
    -o "$work/bf" --no-render -q
ev=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["first_differing_loss"]["event"])' "$work/bf/butterfly.json")
check "example's first differing loss (#$ev) is the CLI's" grep -q "first differing loss event #$ev\$" "$work/out"
exit $((fails > 0))

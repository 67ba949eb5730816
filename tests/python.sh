#!/usr/bin/env bash
# python.sh [SANITIZED]: the Python package's pytest suite (python/tests) against the shared
# library of this build ($TCPCHAOS_LIB) and its CLI ($TCPCHAOS). Needs Debian's python3-cffi,
# python3-numpy and python3-pytest (scripts/deps.sh); without them the test is reported as
# skipped (exit 77), never as passed. In a sanitizer build the sanitizer runtimes are preloaded
# (a sanitized library cannot be loaded into python otherwise) and leak checks are off
# (python itself does not free everything at exit).
set -u
SRC=${TCPCHAOS_SRC:-.}
py=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null && "$p" -c 'import cffi, numpy, pytest' 2>/dev/null; then
        py=$p
        break
    fi
done
if [ -z "$py" ]; then
    echo "SKIP: no python3 with cffi, numpy and pytest (apt-get install python3-cffi python3-numpy python3-pytest)"
    exit 77
fi
if [ "${1:-}" = sanitized ]; then
    export LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
    export ASAN_OPTIONS=detect_leaks=0
fi
export PYTHONPATH=$SRC/python${PYTHONPATH:+:$PYTHONPATH}
exec "$py" -m pytest -q -p no:cacheprovider "$SRC/python/tests"

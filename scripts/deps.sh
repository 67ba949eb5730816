#!/usr/bin/env bash
# Install the Debian packages tcpchaos needs, if any are missing (sourced by ./paper and
# ./run-tests). Build: cmake, gcc, pkg-config and the -dev libraries. Run: gnuplot for figures,
# ns2 as the differential-testing oracle, python3 for the differential tests' JSON checks;
# python3-cffi/-numpy/-pytest for the Python package (python/) and its tests; slurm-wlm, munge
# and parallel for the sweep's cluster tests (a real single-node Slurm); clang (and its runtime
# libraries: libFuzzer) for the fuzz harnesses and the cross-build test.
tc_deps() {
    local pkgs=(cmake gcc make pkg-config libev-dev libcmocka-dev libconfig-dev libjansson-dev
                libgsl-dev gnuplot-nox ns2 python3 python3-cffi python3-numpy python3-pytest
                slurm-wlm munge parallel clang libclang-rt-dev)
    local need=() p
    for p in "${pkgs[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
    done
    [ ${#need[@]} -eq 0 ] && return 0
    echo "installing: ${need[*]}" >&2
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}" >/dev/null
}

#!/bin/sh
# The test command of raytri (README "Testing"; .ci/run calls exactly this).
#
# 1. Installs what is missing: the EDA tools (yosys, iverilog, verilator,
#    nextpnr-ice40) with apt-get when run as root; a C/C++ toolchain and make
#    (build-essential) if absent, because Verilator compiles C++ and the
#    SoftFloat oracle is C. (Rust itself must be there: cargo on PATH or in
#    ~/.cargo/bin.)
# 2. Runs every test: `cargo test --release` (all test binaries), printing
#    the vector counts per op and simulator (`--show-output`).
#
# Under CI=true a tool still missing after step 1 is fatal (the tests also
# fail, never skip, on a missing tool under CI=true). Elsewhere the tests
# that need a missing tool are skipped with a loud message.
set -eu
cd "$(dirname "$0")"

tools_missing() {
    m=""
    for t in yosys iverilog vvp verilator nextpnr-ice40 make cc g++; do
        command -v "$t" >/dev/null 2>&1 || m="$m $t"
    done
    echo "$m"
}

missing=$(tools_missing)
if [ -n "$missing" ]; then
    echo "test.sh: missing:$missing"
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        pkgs="yosys iverilog verilator nextpnr-ice40"
        case "$missing" in *make*|*cc*|*g++*) pkgs="$pkgs build-essential" ;; esac
        export DEBIAN_FRONTEND=noninteractive
        apt-get update
        apt-get install -y $pkgs
    else
        echo "test.sh: not root (or no apt-get): install them with"
        echo "  apt-get update; apt-get install -y yosys iverilog verilator nextpnr-ice40 build-essential"
    fi
    missing=$(tools_missing)
    if [ -n "$missing" ]; then
        if [ "${CI:-}" = true ]; then
            echo "test.sh: FATAL (CI=true): still missing:$missing" >&2
            exit 1
        fi
        echo "test.sh: WARNING: still missing:$missing — the tests that need them will be SKIPPED" >&2
    fi
fi

if ! command -v cargo >/dev/null 2>&1 && [ -x "$HOME/.cargo/bin/cargo" ]; then
    PATH="$HOME/.cargo/bin:$PATH"
fi
if ! command -v cargo >/dev/null 2>&1; then
    echo "test.sh: cargo not found: install a Rust toolchain (rustup) first" >&2
    exit 1
fi

exec cargo test --release -- --show-output

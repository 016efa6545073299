#!/bin/sh
# The test command of raytri (README "Set-up"; .ci/run calls exactly this).
#
# 1. Installs what is missing: the Debian package of every command in
#    tools.tsv (the one list of the tools the tests use: EDA tools, the C/C++
#    toolchain, cmake for SoftFloat's build) with apt-get when run as root.
#    Rust itself must be there: cargo on PATH or in ~/.cargo/bin.
# 2. Runs every test: `cargo test --release --features softfloat` (all test
#    binaries; the feature builds Berkeley SoftFloat, the FPU tests' oracle),
#    printing the vector counts per op and simulator (`--show-output`).
#
# Under CI=true a tool still missing after step 1 is fatal (the tests also
# fail, never skip, on a missing tool under CI=true). Elsewhere the tests
# that need a missing tool are skipped with a loud message.
set -eu
cd "$(dirname "$0")"

# "command package" for every row of tools.tsv whose command is not on PATH.
tools_missing() {
    grep -v '^#' tools.tsv | while IFS="$(printf '\t')" read -r cmd pkg _flag _why; do
        [ -n "$cmd" ] || continue
        command -v "$cmd" >/dev/null 2>&1 || echo "$cmd $pkg"
    done
}

missing=$(tools_missing)
if [ -n "$missing" ]; then
    echo "test.sh: missing:" $(echo "$missing" | cut -d' ' -f1)
    pkgs=$(echo "$missing" | cut -d' ' -f2 | sort -u | tr '\n' ' ')
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        export DEBIAN_FRONTEND=noninteractive
        apt-get update
        apt-get install -y --no-install-recommends $pkgs
    else
        echo "test.sh: not root (or no apt-get): install them with"
        echo "  apt-get update && apt-get install -y $pkgs"
    fi
    missing=$(tools_missing)
    if [ -n "$missing" ]; then
        still=$(echo "$missing" | cut -d' ' -f1 | tr '\n' ' ')
        if [ "${CI:-}" = true ]; then
            echo "test.sh: FATAL (CI=true): still missing: $still" >&2
            exit 1
        fi
        echo "test.sh: WARNING: still missing: $still— the tests that need them will be SKIPPED" >&2
    fi
fi

if ! command -v cargo >/dev/null 2>&1 && [ -x "$HOME/.cargo/bin/cargo" ]; then
    PATH="$HOME/.cargo/bin:$PATH"
fi
if ! command -v cargo >/dev/null 2>&1; then
    echo "test.sh: cargo not found: install a Rust toolchain (rustup) first" >&2
    exit 1
fi

exec cargo test --release --features softfloat -- --show-output

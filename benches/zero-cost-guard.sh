#!/usr/bin/env bash
# The zero-cost guard for CI: the instruction counts (under valgrind, so
# the same on every run) of every tagged kernel against its untagged twin
# (src/k_twin.rs: the library's own kernels, `hassenpflug::kernel`, called on
# plain arrays with no tags). Fails if a
# tagged kernel costs more: exactly, in the single form; beyond 2 % in the
# loops of the batch and chain forms, where LLVM's register allocation of
# the same code wanders by about a percent either way.
#
# Installs valgrind when it is missing (apt-get, as root). A clean run
# builds the benchmarks (about two minutes on two cores) and counts in
# about half a minute. Called from .ci/run; by hand: benches/zero-cost-guard.sh
set -euo pipefail
cd "$(dirname "$0")"

if ! command -v valgrind >/dev/null 2>&1; then
    echo "zero-cost guard: installing valgrind" >&2
    if [ "$(id -u)" -ne 0 ]; then
        echo "zero-cost guard: valgrind is missing and this is not root: apt-get install valgrind" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq valgrind >/dev/null
fi
valgrind --version >&2

mkdir -p target
./instructions.sh --guard >target/zero-cost-guard.md 2>target/zero-cost-guard.err || {
    status=$?
    cat target/zero-cost-guard.err >&2
    echo "zero-cost guard: the tables are in benches/target/zero-cost-guard.md" >&2
    exit "$status"
}
grep -v "Illegal instruction" target/zero-cost-guard.err >&2 || true

#!/usr/bin/env bash
# Fuzzes every target of fuzz/ (libFuzzer through cargo-fuzz, on the
# nightly toolchain) for SECONDS each, starting from the committed corpus
# (tests/data/corpus/<target>/, copied: the repository's corpus is not
# changed), and fails on the first broken contract. Prints the executions
# of each target and their sum.
#
#   fuzz/run.sh [SECONDS] [JOBS]     (defaults 20 and 1)
#
# Without a nightly toolchain it says so and exits 0: the same contracts
# run on stable in `cargo test --test contracts`. To keep what a long run
# found, minimise and commit it: cargo +nightly fuzz cmin TARGET DIR, then
# copy DIR to tests/data/corpus/TARGET.
set -euo pipefail
cd "$(dirname "$0")"
seconds=${1:-20}
jobs=${2:-1}

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "*** SKIPPED fuzzing: no nightly toolchain (cargo +nightly); the contracts ran on stable ***" >&2
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "fuzz: installing cargo-fuzz" >&2
    cargo install cargo-fuzz --locked >&2
fi

total=0
for target in $(cargo +nightly fuzz list); do
    work=target/corpus/$target
    mkdir -p "$work" artifacts/"$target"
    if [ -d ../tests/data/corpus/"$target" ]; then
        cp ../tests/data/corpus/"$target"/* "$work"/ 2>/dev/null || true
    fi
    log=target/$target.log
    if ! cargo +nightly fuzz run --sanitizer none "$target" "$work" -- \
        -max_total_time="$seconds" -max_len=1024 -print_final_stats=1 \
        -jobs="$jobs" -workers="$jobs" >"$log" 2>&1; then
        tail -40 "$log" >&2
        echo "fuzz: $target broke a contract; the input is in fuzz/artifacts/$target" >&2
        exit 1
    fi
    runs=$(grep -h "stat::number_of_executed_units" "$log" fuzz-*.log 2>/dev/null | awk '{s += $2} END {print s + 0}')
    rm -f fuzz-*.log
    total=$((total + runs))
    echo "fuzz: $target: $runs executions in ${seconds} s, no contract broken"
done
echo "fuzz: $total executions in all, no contract broken"

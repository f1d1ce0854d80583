#!/usr/bin/env bash
# Fuzzes every target of fuzz/ (libFuzzer through cargo-fuzz, on the
# nightly toolchain) for SECONDS each, starting from the committed corpus
# (tests/data/corpus/<target>/, copied: the repository's corpus is not
# changed), and fails on the first broken contract. Prints the executions
# of each target and their sum.
#
#   fuzz/run.sh [SECONDS] [JOBS]     (defaults 20 and 1)
#
# With FUZZ_RUNS=N (and FUZZ_SEED, default 1) each target runs N inputs
# from that seed instead, in one process: the same inputs on any machine,
# however fast, so a run that passed here passes in CI (which uses this).
#
# Without a nightly toolchain it says so and exits 0: the same contracts
# run on stable in `cargo test --test contracts`. To keep what a long run
# found, minimise and commit it: cargo +nightly fuzz cmin TARGET DIR, then
# copy DIR to tests/data/corpus/TARGET.
set -euo pipefail
shopt -s nullglob
cd "$(dirname "$0")"
seconds=${1:-20}
jobs=${2:-1}

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "*** skipped fuzzing: no nightly toolchain (cargo +nightly); the contracts ran on stable ***" >&2
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "fuzz: installing cargo-fuzz" >&2
    cargo install cargo-fuzz --locked >&2
fi

targets=$(cargo +nightly fuzz list)
if [ -z "$targets" ]; then
    echo "fuzz: cargo fuzz list found no targets" >&2
    exit 1
fi
total=0
for target in $targets; do
    work=target/corpus/$target
    # A fixed budget starts from the committed corpus alone, as in CI.
    if [ -n "${FUZZ_RUNS:-}" ]; then rm -rf "$work"; fi
    mkdir -p "$work" artifacts/"$target"
    if [ -d ../tests/data/corpus/"$target" ]; then
        cp ../tests/data/corpus/"$target"/* "$work"/ 2>/dev/null || true
    else
        echo "fuzz: $target: no committed corpus (tests/data/corpus/$target), its copy skipped: starting from nothing" >&2
    fi
    log=target/$target.log
    if [ -n "${FUZZ_RUNS:-}" ]; then
        budget=(-runs="$FUZZ_RUNS" -seed="${FUZZ_SEED:-1}")
    else
        budget=(-max_total_time="$seconds" -jobs="$jobs" -workers="$jobs")
    fi
    if ! cargo +nightly fuzz run --sanitizer none "$target" "$work" -- \
        "${budget[@]}" -max_len=1024 -print_final_stats=1 >"$log" 2>&1; then
        tail -40 "$log" >&2
        echo "fuzz: $target broke a contract; the input is in fuzz/artifacts/$target" >&2
        exit 1
    fi
    runs=$(grep -h "stat::number_of_executed_units" "$log" fuzz-*.log 2>/dev/null | awk '{s += $2} END {print s + 0}')
    rm -f fuzz-*.log
    total=$((total + runs))
    if [ -n "${FUZZ_RUNS:-}" ]; then
        echo "fuzz: $target: $runs executions from seed ${FUZZ_SEED:-1}, no contract broken"
    else
        echo "fuzz: $target: $runs executions in ${seconds} s, no contract broken"
    fi
done
echo "fuzz: $total executions in all, no contract broken"

#!/usr/bin/env bash
# Compile time of frame tags: the stress files of gen-stress.sh, tagged
# (400 distinct frame pairs) against tags erased (every frame one type), in
# the dev and release profiles, for the library and for the thin-wrapper
# design of src/thin.rs. CPU seconds (user + sys, which the noise of a
# shared machine moves less than the wall clock) and wall seconds, the
# median of interleaved repeats, incremental compilation off.
#
#   measure.sh [REPEATS] [PAIRS]     (default 3, 400)
#
# "clean": cargo clean, then the whole build (num-traits, approx, typenum,
# the library, the stress file). "stress file": the library already built,
# only the generated binary compiled again.
set -euo pipefail
cd "$(dirname "$0")"
repeats=${1:-3}
./gen-stress.sh "${2:-400}" >/dev/null
export CARGO_TARGET_DIR="$PWD/target" CARGO_INCREMENTAL=0

# one timed cargo command: prints "cpu wall"
times=$(mktemp)
trap 'rm -f "$times"' EXIT
timed() {
    /usr/bin/time -f "%U %S %e" -o "$times" cargo "$@" --quiet 2>/dev/null >/dev/null \
        || { echo "cargo $* failed" >&2; exit 1; }
    awk '{printf "%.2f %.2f\n", $1 + $2, $3}' "$times"
}

median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }

# measure KIND PROFILE TAGGED ERASED: one row of the table
measure() {
    local kind=$1 profile=$2 tagged=$3 erased=$4 flag=() c w
    [ "$profile" = release ] && flag=(--release)
    local tc="" ec="" tw="" ew=""
    for ((r = 0; r < repeats; r++)); do
        for bin in "$tagged" "$erased"; do
            if [ "$kind" = clean ]; then
                cargo clean --quiet
            else
                cargo build "${flag[@]}" --bin "$bin" --quiet 2>/dev/null
                touch "src/bin/$bin.rs"
            fi
            read -r c w < <(timed build "${flag[@]}" --bin "$bin")
            if [ "$bin" = "$tagged" ]; then tc+="$c "; tw+="$w "; else ec+="$c "; ew+="$w "; fi
        done
    done
    awk -v d="${tagged%tagged}" -v p="$profile" -v k="$kind" \
        -v tc="$(median <<<"$tc")" -v ec="$(median <<<"$ec")" \
        -v tw="$(median <<<"$tw")" -v ew="$(median <<<"$ew")" \
        'BEGIN {
            design = (d == "thin_") ? "thin wrappers (src/thin.rs)" : "hassenpflug";
            printf "| %s | %s | %s | %.2f | %.2f | **%.2f** | %.2f | %.2f | %.2f |\n",
                design, p, k, tc, ec, tc / ec, tw, ew, tw / ew
        }'
}

echo "| design | profile | build | tagged CPU s | erased CPU s | CPU ratio | tagged wall s | erased wall s | wall ratio |"
echo "|---|---|---|---:|---:|---:|---:|---:|---:|"
for profile in dev release; do
    measure clean "$profile" tagged erased
    measure stress "$profile" tagged erased
    measure stress "$profile" thin_tagged thin_erased
done

#!/usr/bin/env bash
# Instruction counts of every kernel under valgrind (callgrind), built for
# x86-64-v3: prints the tables of benches/README.md. Deterministic: the same
# toolchain gives the same counts on any machine.
#
#   benches/instructions.sh            the tables
#   benches/instructions.sh --guard    and fail if a tagged kernel costs more
#                                      instructions than its untagged twin
set -euo pipefail
cd "$(dirname "$0")"
# This crate builds into its own target/ whatever the caller set.
export CARGO_TARGET_DIR="$PWD/target"
# A caller's RUSTFLAGS replaces .cargo/config.toml's flags: keep the cfg
# that makes `hassenpflug::kernel` public for the twin.
if [ -n "${RUSTFLAGS:-}" ]; then
    export RUSTFLAGS="--cfg hassenpflug_internals $RUSTFLAGS"
fi

cargo build --release --quiet
bin=target/release/hassenpflug-benches
out=target/callgrind.out
log=target/callgrind.log
"$bin" check >/dev/null || { "$bin" check; echo "the implementations disagree" >&2; exit 1; }

# valgrind 3.19 cannot decode a few AVX encodings that LLVM emits for
# x86-64-v3 (the VEX register form of `vmovq xmm, xmm`, C5 .. D6 /r). A
# kernel that contains one stops the run with SIGILL: it is named in the
# log, left out, and the run repeated; the tables show it as "–".
skip=""
for _ in 1 2 3 4 5 6 7 8; do
    if LD_BIND_NOW=1 valgrind --tool=callgrind --callgrind-out-file="$out" \
        --compress-strings=no --compress-pos=no \
        "$bin" count 4 ${skip:+--skip "$skip"} >"$log" 2>&1 </dev/null \
        && ! grep -q "Illegal opcode" "$log"; then
        break
    fi
    # the innermost kernel on the stack of the illegal instruction
    culprit=$(grep -A12 "Illegal opcode" "$log" \
        | grep -oE 'hassenpflug_benches::k_[a-z_]+::[a-z0-9_]+::(prepare_)?(single|batch|chain)\b' | head -1 \
        | sed 's/^hassenpflug_benches:://; s/::prepare_/::/')
    if [ -z "$culprit" ]; then
        cat "$log" >&2
        echo "valgrind failed outside the kernels" >&2
        exit 1
    fi
    echo "*** skipped $culprit: valgrind 3.19 cannot run it (an AVX encoding it does not decode), so it is left out of the counts and the guard ***" >&2
    skip="${skip:+$skip,}$culprit"
done
"$bin" report "$out" "$@"

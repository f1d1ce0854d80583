#!/usr/bin/env bash
# The packages as crates.io would get them: `cargo package --workspace`
# (each package built from its .crate, the book/ member left out as it is
# never published), each .crate under 2 MB, then both unpacked into a
# scratch directory and tested there as a dependent would get them: a
# wrapper workspace of the two unpacked directories, whose
# [patch.crates-io] makes the unpacked hassenpflug-frames use the unpacked
# hassenpflug. `cargo test --workspace` and `cargo test --workspace
# --all-features` there run the packages' own unit tests, doctests,
# examples and the integration tests their `include` lists keep.
# Called from .ci/run; by hand: .ci/package.sh [--allow-dirty]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
target_dir="${CARGO_TARGET_DIR:-$root/target}"

cargo package --workspace --exclude hassenpflug-book --exclude hassenpflug-test-support --exclude api-snapshot "$@"

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
members=()
for name in hassenpflug hassenpflug-frames; do
    id="$(cargo pkgid -p "$name")"
    version="${id##*@}"
    crate="$target_dir/package/$name-$version.crate"
    size=$(stat -c %s "$crate")
    echo "package: $(basename "$crate"): $size bytes ($(tar tzf "$crate" | wc -l) files)"
    if [ "$size" -ge $((2 * 1024 * 1024)) ]; then
        echo "package: $(basename "$crate") is 2 MiB or more" >&2
        exit 1
    fi
    tar xzf "$crate" -C "$scratch"
    members+=("$name-$version")
done

cat >"$scratch/Cargo.toml" <<TOML
# The unpacked packages, tested together (written by .ci/package.sh).
[workspace]
resolver = "2"
members = ["${members[0]}", "${members[1]}"]

[patch.crates-io]
hassenpflug = { path = "${members[0]}" }
TOML
# The repository's versions of the dependencies, not whatever is newest.
cp Cargo.lock "$scratch/Cargo.lock"

# Its own target directory (kept between runs), so as not to mix with the
# repository's builds of the same crates.
export CARGO_TARGET_DIR="$target_dir/unpacked"
(cd "$scratch" && cargo test --workspace)
(cd "$scratch" && cargo test --workspace --all-features)
echo "package: the unpacked packages' tests pass, default features and all features"

#!/usr/bin/env bash
# Builds the book (docs/book) and the API docs (target/doc), both with the
# equations typeset by the KaTeX shipped in docs/src/katex: no network access
# is needed to build or to read them. Installs mdBook from crates.io if the
# pinned version is missing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

mdbook_version="0.5.4"
if ! command -v mdbook >/dev/null || ! mdbook --version | grep -q "v$mdbook_version"; then
  echo "installing mdbook $mdbook_version (a few minutes, once)"
  cargo install --locked --no-default-features "mdbook@$mdbook_version"
fi

mdbook build docs

# The features docs.rs documents (`[package.metadata.docs.rs]`).
RUSTDOCFLAGS="-D warnings --html-in-header $root/docs/rustdoc-header.html" \
  cargo doc --workspace --no-deps \
  --features hassenpflug/serde,hassenpflug/proptest,hassenpflug/mint,hassenpflug/nalgebra,hassenpflug/glam,hassenpflug-frames/serde
target_dir="${CARGO_TARGET_DIR:-$root/target}"
mkdir -p "$target_dir/doc/katex"
cp -r docs/src/katex/. "$target_dir/doc/katex/"

echo "book: $root/docs/book/index.html"
echo "api:  $target_dir/doc/hassenpflug/index.html"

#!/usr/bin/env bash
# Builds the book and the API docs (docs/build.sh), then takes screenshots of
# a chapter and of the crate's front page with headless Chromium, so anyone
# can see that the equations render offline. Then packages both crates,
# builds the unpacked packages' docs as docs.rs does and takes screenshots of
# those too. Installs Debian's chromium if it is missing (as root).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

docs/build.sh

if ! command -v chromium >/dev/null; then
  apt-get update -qq && apt-get install -y -qq chromium
fi

out="${CARGO_TARGET_DIR:-$root/target}/screenshots"
mkdir -p "$out"
shoot() {
  local page="$1" png="$2"
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d)" --window-size=1200,1400 --virtual-time-budget=5000 \
    --screenshot="$png" "file://$page" 2>/dev/null
  echo "screenshot: $png"
}
shoot "$root/docs/book/2-1-rodrigues.html" "$out/book-2-1-rodrigues.png"
# Three chapters with figures (drawn by `cargo run --example figures`).
shoot "$root/docs/book/1-2-vector-transformations.html" "$out/book-1-2-figure-1a.png"
shoot "$root/docs/book/5-frames.html" "$out/book-5-figure-5.png"
shoot "$root/docs/book/6-points-and-poses.html" "$out/book-6-figure-6.png"
# The coverage table: every equation, where it is displayed, what tests it.
shoot "$root/docs/book/coverage.html" "$out/book-coverage.png"
shoot "${CARGO_TARGET_DIR:-$root/target}/doc/hassenpflug/index.html" "$out/api-index.png"

# The packages as docs.rs gets them: unpacked, each its own workspace, docs
# built with the features and rustdoc-args of its [package.metadata.docs.rs]
# (and docs.rs's --cfg docsrs), with nothing copied. The unpacked frames crate
# finds the unpacked hassenpflug through a [patch]. Offline: the registry
# cache has the dependencies. Here the unpacked hassenpflug's docs/src/katex is
# then copied to target/doc/katex, so the header's local-first path is the
# one taken; the jsDelivr fallback that docs.rs relies on cannot load in a
# sandbox with no network beyond package registries, so only its attempt is
# checked (the page must hold the CDN's <script> once katex/ is gone).
target_dir="${CARGO_TARGET_DIR:-$root/target}"
cargo package --workspace --exclude hassenpflug-book --no-verify --allow-dirty --offline
pkg="$(mktemp -d)"
trap 'rm -rf "$pkg"' EXIT
unpacked() { # crate name -> its unpacked directory
  local id version
  id="$(cargo pkgid --offline -p "$1")"
  version="${id##*@}"
  tar xzf "$target_dir/package/$1-$version.crate" -C "$pkg"
  echo "$pkg/$1-$version"
}
core="$(unpacked hassenpflug)"
frames="$(unpacked hassenpflug-frames)"
docs_rs() { # unpacked directory, extra cargo arguments: cargo doc as docs.rs
  local dir="$1" meta features flags
  shift
  meta="$(cargo metadata --offline --no-deps --format-version 1 --manifest-path "$dir/Cargo.toml")"
  features="$(node -e 'const m = JSON.parse(process.argv[1]).packages[0].metadata.docs.rs; console.log(m.features.join(","))' "$meta")"
  flags="$(node -e 'const m = JSON.parse(process.argv[1]).packages[0].metadata.docs.rs; process.stdout.write(["--cfg", "docsrs", ...m["rustdoc-args"]].join("\x1f"))' "$meta")"
  echo "docs.rs build of $(basename "$dir"): features [$features], rustdoc-args [${flags//$'\x1f'/ }]"
  (cd "$dir" && env -u RUSTDOCFLAGS CARGO_ENCODED_RUSTDOCFLAGS="$flags" \
    cargo doc --offline --no-deps --features "$features" --target-dir "$pkg/target" "$@")
}
docs_rs "$core"
docs_rs "$frames" --config "patch.crates-io.hassenpflug.path=\"$core\""
mkdir -p "$pkg/target/doc/katex"
cp -r "$core/docs/src/katex/." "$pkg/target/doc/katex/"
shoot "$pkg/target/doc/hassenpflug/index.html" "$out/package-api-index.png"
shoot "$pkg/target/doc/hassenpflug_frames/site/index.html" "$out/package-frames-site.png"

rm -rf "$pkg/target/doc/katex"
dom="$(chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$(mktemp -d)" --virtual-time-budget=5000 \
  --dump-dom "file://$pkg/target/doc/hassenpflug/index.html" 2>/dev/null)"
if [[ "$dom" != *'<script src="https://cdn.jsdelivr.net/npm/katex@0.16.47/dist/katex.min.js"'* ]]; then
  echo "with no katex/ beside the docs, the header did not try jsDelivr" >&2
  exit 1
fi
echo "with no katex/ beside the docs, the header tries jsDelivr's KaTeX"
echo "screenshots: $out"

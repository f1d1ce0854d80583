#!/usr/bin/env bash
# A plain `cargo doc --no-deps` in a clone (no RUSTDOCFLAGS, nothing copied
# beside the docs) gives pages whose equations KaTeX typesets: the header
# comes from .cargo/config.toml, and KaTeX from the clone's docs/src/katex
# (docs/rustdoc-header.html's second source). Run from the root of a clone
# whose target/doc has no katex/ (docs/build.sh puts one there, so run this
# first). Installs Debian's chromium if it is missing (as root); a shot of
# the page is left in target/screenshots/clone-doc.png.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
if [ -e target/doc/katex ]; then
  echo "target/doc/katex exists: the check would not see the clone's path" >&2
  exit 1
fi
env -u RUSTDOCFLAGS -u CARGO_ENCODED_RUSTDOCFLAGS cargo doc --no-deps --offline -p hassenpflug -p hassenpflug-frames
page=target/doc/hassenpflug/rotation/struct.Rotation.html
if ! grep -q 'docs/src/katex/' "$page"; then
  echo "$page: no header (is .cargo/config.toml's rustdocflags read?)" >&2
  exit 1
fi
if ! command -v chromium >/dev/null; then
  apt-get update -qq && apt-get install -y -qq chromium
fi
browse() { chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$(mktemp -d)" --virtual-time-budget=5000 "$@" 2>/dev/null; }
for page in "$page" target/doc/hassenpflug_frames/site/index.html; do
  # Counted outside <script> (the header's own comments name the class).
  written="$(perl -0pe 's/<script.*?<\/script>//gs' "$page" | grep -o 'class="math"' | wc -l)"
  typeset="$(browse --dump-dom "file://$root/$page" | grep -o 'class="math" data-typeset="1"' | wc -l)"
  echo "$page: $typeset of $written equations typeset"
  if [ "$written" -eq 0 ] || [ "$typeset" -ne "$written" ]; then
    echo "$page: the equations were not typeset" >&2
    exit 1
  fi
done
mkdir -p target/screenshots
browse --window-size=1200,1400 --screenshot="$root/target/screenshots/clone-doc.png" \
  "file://$root/target/doc/hassenpflug/rotation/struct.Rotation.html"
echo "screenshot: target/screenshots/clone-doc.png"

#!/usr/bin/env bash
# Builds the book and the API docs (docs/build.sh), then takes screenshots of
# a chapter and of the crate's front page with headless Chromium, so anyone
# can see that the equations render offline. Installs Debian's chromium if it
# is missing (as root).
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
shoot "${CARGO_TARGET_DIR:-$root/target}/doc/hassenpflug/index.html" "$out/api-index.png"

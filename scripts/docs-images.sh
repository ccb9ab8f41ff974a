#!/usr/bin/env bash
# Regenerates the README images from the committed fixture plan
# (tests/fixtures/throwing.plan.json):
#   docs/convergence.png  the ADMM convergence plot (`limms render`)
#   docs/forces.png       the contact-force plot (`limms render`)
#   docs/viewer.png       a headless-Chromium screenshot of viewer.html at knot 4
# Needs Chromium (`apt-get install -y chromium`). Usage: scripts/docs-images.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cargo run --release --quiet -- render tests/fixtures/throwing.plan.json --out "$tmp"
cp "$tmp/convergence.png" "$tmp/forces.png" docs/
# Knot 4 (t = 2.1 s): the arm accelerates the box just before the release.
chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader \
  --enable-unsafe-swiftshader --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --hide-scrollbars --user-data-dir="$tmp/profile" --window-size=1280,800 \
  --virtual-time-budget=10000 --screenshot="$PWD/docs/viewer.png" \
  "file://$tmp/viewer.html#selftest=2.1"
echo "wrote docs/convergence.png docs/forces.png docs/viewer.png"

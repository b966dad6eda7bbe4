#!/usr/bin/env bash
# Browser test of the offline report viewer (issue 12), called by .ci/run.
#  1. installs Debian's chromium if it is missing (apt-get, as root);
#  2. in viewer/: npm ci (versions pinned by package-lock.json; playwright-core
#     never downloads a browser), lint, unit tests, and a rebuild of the bundle
#     that must reproduce the committed viewer/dist byte for byte (the binary
#     embeds those files);
#  3. writes a viewer folder with `ics view` from fast inputs and checks it in
#     headless chromium (viewer/browser/check.mjs); screenshots go to
#     target/browser-shots/.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
start=$SECONDS

if ! command -v chromium >/dev/null 2>&1; then
    if [ "$(id -u)" != 0 ]; then
        echo "browser.sh: chromium is not installed and this is not root (apt-get install chromium)" >&2
        exit 1
    fi
    echo "browser.sh: installing Debian's chromium"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq chromium >/dev/null
fi
if ! command -v npm >/dev/null 2>&1; then
    echo "browser.sh: installing Debian's nodejs and npm"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq nodejs npm >/dev/null
fi
echo "browser.sh: $(chromium --version 2>/dev/null | head -1), node $(node --version)"

cd "$root/viewer"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
npm ci --no-audit --no-fund --loglevel=error
npm run --silent lint
npm test
committed=$(mktemp -d)
trap 'rm -rf "$committed"' EXIT
cp -r dist "$committed/dist"
npm run --silent build
if ! diff -r "$committed/dist" dist >/dev/null; then
    echo "browser.sh: npm run build does not reproduce viewer/dist; rebuild it and commit the result:" >&2
    diff -rq "$committed/dist" dist >&2 || true
    exit 1
fi
echo "browser.sh: the bundle is reproducible ($(wc -c < dist/ics-viewer.js) bytes)"

cd "$root"
cargo build --release -p ics-cli --quiet
ics=$root/target/release/ics
work=$(mktemp -d)
trap 'rm -rf "$committed" "$work"' EXIT
obstacles=$root/data/parts/obstacles.json
# The irregular decahedron: the best 20 fixtures of the regular tetrahedron are
# symmetric copies of one another and look alike in 3D.
"$ics" fixture decahedron --grid 3 --heights 4 --limit 20 --json --quiet > "$work/fixture.json"
"$ics" grasp tetrahedron --with-ics --json --quiet > "$work/grasp.json"
"$ics" manipulate tetrahedron --from node:0 --to node:100 --json --quiet > "$work/manipulate.json"
"$ics" robots plan triangle --robot-radius 31 --start 0,0,0 --goal 650,120,1 --obstacles "$obstacles" --json > "$work/plan.json"
"$ics" robots grasp triangle --robot-radius 31 --json > "$work/robots-grasp.json"
"$ics" robots micad pentagon --robot-radius 5 --json > "$work/micad.json"
"$ics" robots navigate triangle --robot-radius 31 --start 0,0,0 --goal 650,120,1 --obstacles "$obstacles" --json > "$work/navigate.json"
"$ics" jamming triangle --friction-angle 20 --robot-radius 5 --sweep direction --steps 40 --json > "$work/jamming.json"
(cd "$work" && "$ics" view fixture.json grasp.json manipulate.json plan.json robots-grasp.json \
    micad.json navigate.json jamming.json --obstacles "$obstacles" --out view --quiet)
shots=$root/target/browser-shots
rm -rf "$shots"
(cd viewer && node browser/check.mjs "$work/view" "$shots")
echo "browser.sh: done in $((SECONDS - start)) s"

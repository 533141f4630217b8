#!/usr/bin/env bash
# CI smoke match over real loopback TCP: 4 games greedy vs random on a short clock, a server and
# two agent processes (`ghostball match`). Fails unless every game finishes. Expects a built tree
# (default build/release; pass another build directory as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$build/cli/ghostball" match --games 4 --p1 greedy --p2 random --clock 30 --timeout 300 \
  --db "$out/smoke.db" | tee "$out/match.txt"
test "$(grep -c '^game [0-9]/4: ' "$out/match.txt")" -eq 4
echo "smoke match: 4/4 games finished"

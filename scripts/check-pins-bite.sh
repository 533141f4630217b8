#!/usr/bin/env bash
# Shows that the pinned-behaviour tests bite (issue 13 item 4): builds the release tree with one
# deliberate change at a time and runs the pinned and FastFiz conformance tests, which must fail,
# then restores the sources and runs them again (they must pass). Changes a tracked file in
# place for a few minutes and restores it on any exit. Needs a configured build/release.
#   1. one ulp in the N/S rail restitution (0.6 -> nextafter(0.6, 1)): every pinned test and
#      both physics conformance tests fail;
#   2. lambda_eight 15 -> 15.5: the two jpool-decision tests fail, the physics ones pass.
set -euo pipefail
cd "$(dirname "$0")/.."
files=(physics/collisions.cpp agent/planner/rating.cpp)
backup="$(mktemp -d)"
for f in "${files[@]}"; do cp "$f" "$backup/$(basename "$f")"; done
restore() { for f in "${files[@]}"; do cp "$backup/$(basename "$f")" "$f"; done; rm -rf "$backup"; }
trap restore EXIT
run() {
  echo "== $1"
  cmake --build --preset release --target ghostball ghostball_tests >/dev/null
  ctest --preset release -j2 -R "pinned|conforms to FastFiz|oracle-finals" 2>&1 |
    grep -E "Test +#|tests passed" || true
}
sed -i 's/kRailPerpendicularFactor \* ball.vel.y}/std::nextafter(kRailPerpendicularFactor, 1.0) * ball.vel.y}/' physics/collisions.cpp
grep -q nextafter physics/collisions.cpp || { echo "check-pins-bite: the rail line moved" >&2; exit 1; }
run "one ulp in the N/S rail restitution"
restore; mkdir -p "$backup"; for f in "${files[@]}"; do cp "$f" "$backup/$(basename "$f")"; done
sed -i 's/p.lambda_eight \* eight_open/(p.lambda_eight + 0.5) * eight_open/' agent/planner/rating.cpp
grep -q "lambda_eight + 0.5" agent/planner/rating.cpp || { echo "check-pins-bite: the rating line moved" >&2; exit 1; }
run "lambda_eight 15 -> 15.5"
restore; mkdir -p "$backup"; for f in "${files[@]}"; do cp "$f" "$backup/$(basename "$f")"; done
run "restored"

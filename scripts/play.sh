#!/usr/bin/env bash
# Sets up (as root: installs packages), builds the release preset and runs the main job: a local
# match (`ghostball match`: a server on a free loopback port, two agent processes, a results
# table). Arguments go to `ghostball match`; the default is 2 games jpool vs greedy.
#   sudo bash scripts/play.sh --games 10 --p2 random
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/cli/ghostball match "$@"

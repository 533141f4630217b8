#!/usr/bin/env bash
# Sets up (as root: installs packages), builds the release preset and runs the main job.
# Until the server and agents exist (issue 4) the main job is the physics demo: a break from
# FastFiz's racked state, printing its events and the final table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/cli/ghostball demo "$@"

#!/usr/bin/env bash
# Builds every target (release preset) and runs every test through CTest.
# The conformance tests read ../shared/fixtures/fastfiz from beside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" --output-on-failure "${@:2}"

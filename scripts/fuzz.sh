#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) in build/fuzz and runs
# each one for a while; any crash, leak or sanitizer report fails the script (the input is kept
# in build/fuzz/artifacts/). Usage: scripts/fuzz.sh [seconds per target, default 20] [targets…]
# CI runs the 20 s smoke; longer runs: scripts/fuzz.sh 600 fuzz_table_state.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_table_state fuzz_game_state fuzz_noise fuzz_log fuzz_xmlrpc)

build=build/fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DGHOSTBALL_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target "${targets[@]}" -j2

mkdir -p "$build/artifacts"
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  dict=fuzz/codec.dict
  [ -f "fuzz/$t.dict" ] && dict="fuzz/$t.dict"  # a target's own dictionary, if it has one
  echo "fuzz: $t for ${seconds}s"
  # The first directory collects new inputs; the committed seeds are only read.
  "$build/fuzz/$t" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -dict="$dict" -artifact_prefix="$build/artifacts/$t-" -print_final_stats=1 \
    "$corpus" "fuzz/seeds/$t" 2>"$build/$t.log" || {
      tail -n 40 "$build/$t.log" >&2
      echo "fuzz: $t FAILED (log: $build/$t.log)" >&2
      exit 1
    }
  grep -E '^stat::number_of_executed_units|^Done' "$build/$t.log" | sed "s/^/fuzz: $t: /"
done
echo "fuzz: all ${#targets[@]} targets ran ${seconds}s without a finding"

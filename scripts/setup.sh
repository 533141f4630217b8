#!/usr/bin/env bash
# Installs Ghostball's build and test dependencies on Debian 12 (run as root; idempotent).
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libgsl-dev libboost-dev nlohmann-json3-dev libspdlog-dev catch2 libcli11-dev
  libsqlite3-dev libsodium-dev  # the reference server's records and password hashing
  libxmlrpc-c++8-dev  # FastFiz's XML-RPC API (server /api.pl, ghostball-agent --xmlrpc)
  clang libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for scripts/fuzz.sh
  chromium chromium-driver  # the viewer's browser test (tests/browser, with playwright-core)
  libxml2-utils  # xmllint: the render test parses the SVG output
  zlib1g-dev  # reads the gzip-compressed FastFiz oracle fixture (conform, bench)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python package (python/)
  python3-matplotlib python3-setuptools python3-venv python3-pip dpkg-dev  # its examples, pip, cpack
  python3-distributed python3-optuna python3-tqdm  # eval on Dask, tuning (docs/scaling.md)
  python3-scipy  # the SPRT test's independent maximum-likelihood computation
)
# Debian's npm (and its nodejs) unless a Node.js with npm is already installed: a NodeSource
# nodejs package ships its own npm and conflicts with Debian's.
command -v npm >/dev/null 2>&1 || packages+=(npm)
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# playwright-core for the browser test, from the committed package-lock.json, into
# tests/browser/node_modules (skipped when it is already there at the locked version).
npm_install() {
  local dir="$repo/tests/browser" want have
  want=$(node -p "require('$dir/package-lock.json').packages['node_modules/playwright-core'].version")
  have=$(node -p "require('$dir/node_modules/playwright-core/package.json').version" 2>/dev/null || true)
  if [ "$want" = "$have" ]; then
    echo "setup: playwright-core $have already in tests/browser/node_modules"
    return
  fi
  (cd "$dir" && npm ci --no-audit --no-fund)
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  npm_install
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]} (run this script as root to install them)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
npm_install

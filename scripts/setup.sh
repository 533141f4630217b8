#!/usr/bin/env bash
# Installs Ghostball's build and test dependencies on Debian 12 (run as root; idempotent).
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libgsl-dev libboost-dev nlohmann-json3-dev libspdlog-dev catch2 libcli11-dev
  libsqlite3-dev libsodium-dev  # the reference server's records and password hashing
  libxmlrpc-c++8-dev  # FastFiz's XML-RPC API (server /api.pl, ghostball-agent --xmlrpc)
  clang libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for scripts/fuzz.sh
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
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

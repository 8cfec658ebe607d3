#!/usr/bin/env bash
# Installs the Debian packages segrheo's build, tests and plots need.
# Idempotent: quiet and fast when everything is present.
# Usage: scripts/setup.sh [--dev | --bench]
#   --dev adds the quality-gate tools (clang, sanitizers, fuzzer); --bench adds what the
#   benchmarks' peer needs (python3-scipy, for bench/peer_scipy.py; not a dependency of segrheo).
set -euo pipefail

pkgs=(cmake g++ make pkg-config libsundials-dev libeigen3-dev libyaml-cpp-dev libgtest-dev
      libgmock-dev libcli11-dev libbenchmark-dev gnuplot-nox
      pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)
if [[ "${1:-}" == "--dev" ]]; then
  pkgs+=(clang-14 clang-format clang-tidy libclang-rt-14-dev libomp-14-dev)
fi
if [[ "${1:-}" == "--bench" ]]; then
  pkgs+=(python3-scipy)
fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
  $SUDO apt-get update -qq >/dev/null
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

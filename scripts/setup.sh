#!/usr/bin/env bash
# Installs exactly the Debian 12 packages autodrive needs to build, test and run.
# Idempotent and non-interactive; needs root (or sudo). Usage: scripts/setup.sh
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core + vehicle
  libeigen3-dev libyaml-cpp-dev
  # map + collision (image decoding, exact checks, octree obstacle layer)
  libstb-dev libfcl-dev liboctomap-dev
  # control (Ipopt 3.11 with MUMPS; it needs LAPACK and BLAS to link)
  coinor-libipopt-dev liblapack-dev libblas-dev
  # command line and output
  libcli11-dev libfmt-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # formatting and static analysis (checked in .clang-format / .clang-tidy)
  clang-format clang-tidy
)

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"

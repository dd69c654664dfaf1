#!/usr/bin/env bash
# Installs the Debian 12 packages sphcast needs to build, test and benchmark (apt only).
set -euo pipefail
packages=(build-essential cmake pkg-config libyaml-cpp-dev libgtest-dev libbenchmark-dev python3-vtk9 libcairo2-dev libdxflib-dev libgmsh-dev libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

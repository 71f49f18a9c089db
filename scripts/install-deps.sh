#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages the whole Clay design needs, only those missing; extra package
# names given as arguments are installed too (scripts/fuzz.sh and sanitize.sh add clang and
# its sanitizer runtimes, which the normal build and .ci/run do not need).
# Idempotent: a second run installs nothing and takes a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libtbb-dev libblosc-dev
  libopenimageio-dev openimageio-tools libopencv-core-dev
  libembree-dev
  libvtk9-dev xvfb xauth xdotool
  libtet1.5-dev
  libeigen3-dev libcli11-dev libfmt-dev nlohmann-json3-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev strace
  python3-openvdb python3-numpy povray povray-includes
)
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "clay: all ${#packages[@]} Debian packages present" >&2
  exit 0
fi

echo "clay: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "clay: packages installed" >&2

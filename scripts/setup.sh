#!/usr/bin/env bash
# Installs dilatant's build and run dependencies from Debian's packages (Debian 12,
# run as root). Does nothing when they are already present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libxsimd-dev libtbb-dev libhdf5-dev
  libbenchmark-dev libgtest-dev libgmock-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  liggghts
  python3-matplotlib python3-h5py python3-numpy
  snakemake
  clang-14 libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer, ASan, UBSan
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: needs root to run apt-get (missing: ${missing[*]})" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"

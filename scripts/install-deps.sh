#!/usr/bin/env bash
# Installs the Debian packages spectrad needs, only those missing. Uses sudo when not root.
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config python3
      libeigen3-dev libopenexr-dev libopencolorio-dev catch2 colord-data
      libcli11-dev nlohmann-json3-dev libpng-dev libopenimageio-dev libpugixml-dev libembree-dev librsvg2-dev python3-jsonschema python3-scipy
      python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-nbclient python3-nbformat
      python3-ipykernel
      clang libclang-rt-dev clang-format clang-tidy gnuplot-nox
      slurmctld slurmd slurm-client munge python3-distributed python3-dask parallel)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/bin/sh
# Install the Debian packages coning builds against, only those missing.
# The Python package (python/) is built for Debian's /usr/bin/python3 with
# these python3-* packages (no PyPI): cffi, setuptools, numpy, pandas,
# pytest; xarray and tqdm optional; nbconvert + ipykernel run the notebooks.
set -eu
PKGS="build-essential cmake pkg-config libgsl-dev liblapacke-dev libopenblas-dev \
libyaml-dev libudunits2-dev libcjson-dev libplplot-dev plplot-driver-cairo \
libopenmpi-dev openmpi-bin python3-scipy python3-numpy clang libclang-rt-14-dev \
valgrind \
python3-cffi python3-dev python3-setuptools python3-pandas python3-pytest \
python3-xarray python3-tqdm python3-nbconvert python3-ipykernel \
libnetcdf-dev netcdf-bin chromium python3-netcdf4 python3-websocket"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "install-deps: installing:$missing" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >&2
fi

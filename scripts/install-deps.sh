#!/bin/sh
# Installs the Debian packages causact needs, when they are missing (run as root).
set -eu
packages="cmake g++ make pkg-config libsimbody-dev libsundials-dev coinor-libipopt-dev
libeigen3-dev libosmesa6-dev libpng-dev zlib1g-dev nlohmann-json3-dev libcli11-dev libboost-math-dev
libgtest-dev libbenchmark-dev python3-matplotlib python3-pandas
python3-nbconvert python3-ipykernel jupyter-nbconvert parallel slurm-wlm munge"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
fi

#!/usr/bin/env bash
# Installs every Debian package the IFOM fleet simulator needs to build, test and
# report. Idempotent: packages already present are left alone. Run as root (or with
# sudo available) on Debian 12.
set -euo pipefail

PACKAGES=(
  build-essential cmake git clang libclang-rt-14-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libsundials-dev
  libgtest-dev libgmock-dev
  libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev
  libsqlite3-dev
  cyclonedds-dev cyclonedds-tools
  gnuplot-nox
  procps
  openssl
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install_deps: need root to install: ${missing[*]}" >&2; exit 1
  fi
fi

echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"

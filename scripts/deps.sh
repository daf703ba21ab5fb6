#!/usr/bin/env bash
# Installs the Debian 12 packages predik needs, only those that are missing,
# and the extra ones named as arguments (scripts/deps.sh clang ...).
set -euo pipefail
pkgs=(g++ meson ninja-build pkg-config libeigen3-dev libceres-dev doctest-dev
      liburdfdom-dev libnlopt-cxx-dev libcli11-dev libfmt-dev nlohmann-json3-dev
      gnuplot-nox libbenchmark-dev liborocos-kdl-dev libtinyxml2-dev
      pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-mesonpy python3-matplotlib "$@")
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if ((${#missing[@]})); then
  echo "predik: installing ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

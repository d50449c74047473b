#!/usr/bin/env bash
# Install gaitopt's build and run-time dependencies from Debian 12 packages.
# Idempotent: does nothing (not even `apt-get update`) when everything is already installed.
# Needs root (or sudo) only when something is missing. Extra package names given as arguments
# are installed too (scripts/fuzz.sh adds clang and libFuzzer's runtime).
set -euo pipefail

packages=(
  cmake g++ make pkg-config            # build tools
  coinor-libipopt-dev                  # IPOPT 3.11 with MUMPS (pulls reference BLAS/LAPACK)
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libpugixml-dev
  libsimbody-dev                       # the oracle for our multibody dynamics (tests)
  libsuitesparse-dev
  libadolc-dev                         # the adolc derivative backend
  libtcc-dev tcc                       # codegen.compiler: libtcc (in-memory compilation)
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  gnuplot-nox                          # report plots (PNG via cairo, SVG)
  slurm-wlm                            # gaitopt sweep --slurm; the tests start a local cluster
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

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
  libmetis-dev                         # solver.ordering: metis (KKT ordering for MUMPS)
  libopenblas0-serial                  # solver.blas: openblas (gaitopt selects it per run)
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
# Installing OpenBLAS makes it the system's BLAS through update-alternatives. gaitopt picks
# its BLAS per run (solver.blas), so the system's choice is put back as it was, and on a
# machine that had none it stays the reference BLAS (which the in-process tests then run).
blas_alternatives=(libblas.so.3-x86_64-linux-gnu liblapack.so.3-x86_64-linux-gnu)
declare -A blas_before=()
for a in "${blas_alternatives[@]}"; do
  blas_before[$a]=$(update-alternatives --query "$a" 2>/dev/null | sed -n 's/^Value: //p' || true)
done
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
reference=(/usr/lib/x86_64-linux-gnu/blas/libblas.so.3 /usr/lib/x86_64-linux-gnu/lapack/liblapack.so.3)
for i in "${!blas_alternatives[@]}"; do
  a=${blas_alternatives[$i]}
  before=${blas_before[$a]}
  [ -z "$before" ] && [ -e "${reference[$i]}" ] && before=${reference[$i]}
  now=$(update-alternatives --query "$a" 2>/dev/null | sed -n 's/^Value: //p' || true)
  if [ -n "$before" ] && [ "$before" != "$now" ]; then
    "${sudo_cmd[@]}" update-alternatives --set "$a" "$before" >/dev/null
  fi
done

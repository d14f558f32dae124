#!/usr/bin/env bash
# griplab set-up on Debian 12: installs what is missing, configures, builds, then
#   ./setup.sh run   -> runs the main experiment with its defaults and prints its table
#   ./setup.sh test  -> runs the whole test suite (ctest)
# Works as root or through sudo. Extra arguments after `run` go to `griplab run`.
set -euo pipefail
cd "$(dirname "$0")"

mode=${1:-run}
shift || true

packages=(
  build-essential cmake pkg-config git ca-certificates
  libbullet-dev libbullet-extras-dev libeigen3-dev libassimp-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libsqlite3-dev libtbb-dev
  libfcl-dev libccd-dev liburdfdom-dev libtinyxml-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox libopenmpi-dev openmpi-bin
  libcgal-dev coinor-libipopt-dev libembree-dev libpng-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "griplab setup: installing ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then sudo_cmd=(); else sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
build=${GRIPLAB_BUILD_DIR:-build}
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
# GRIPLAB_SANITIZE=ON builds with AddressSanitizer + UBSan and only the unit suites (give it
# its own GRIPLAB_BUILD_DIR).
# That build optimizes at -O1 (AddressSanitizer's documentation asks for -O1 or more for
# reasonable speed): shorter to compile than -O3, with readable stack traces.
sanitize=${GRIPLAB_SANITIZE:-OFF}
optimize=()
[ "$sanitize" = "ON" ] && optimize=(-DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG")
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRIPLAB_WERROR=$werror \
  -DGRIPLAB_SANITIZE="$sanitize" -DGRIPLAB_UNIT_TESTS_ONLY="$sanitize" "${optimize[@]}" >/dev/null
cmake --build "$build" -j "$jobs"

case "$mode" in
  run)
    # The main job: LGC Table I, reduced to one trial per group (README).
    exec "$build/griplab" run kl_sweep --trials 1 --out "runs/kl_sweep-reduced-$(date +%Y%m%d-%H%M%S)" "$@"
    ;;
  test)
    # OpenMPI refuses to run as root unless told it is allowed (CI runs as root).
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
    ;;
  build) ;;
  *) echo "usage: ./setup.sh [run|test|build] [args...]" >&2; exit 2 ;;
esac

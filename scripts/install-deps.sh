#!/usr/bin/env bash
# Installs every build, test and run dependency of RoboDojo from Debian 12 packages.
# Idempotent: packages already present are skipped by apt-get; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6svg6-dev
  libqcustomplot-dev
  libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libzstd-dev
  googletest libgtest-dev libgmock-dev
  libgl-dev libgl1-mesa-dri libxkbcommon-dev fonts-dejavu-core xvfb xauth imagemagick
  # Checks: `dojo lint` (clang-format 14), `dojo tidy` (clang-tidy, run-clang-tidy), `dojo sanitize`
  # (clang with its ASan/UBSan runtime, which clang only recommends, so it is named here).
  clang-format clang-tidy clang libclang-rt-14-dev
  # 2D rigid bodies for the lunar_lander scene (Box2D 2.4.1).
  libbox2d-dev
  # robodojo sweep and robodojo study --storage: Optuna 3.1 with SQLite or PostgreSQL storage
  # (scripts/sweep_worker.py, run with /usr/bin/python3); the server for sweeps across machines
  # and for the tests' throw-away cluster.
  python3-optuna python3-psycopg2 postgresql
  # Optuna's parameter importances (fANOVA) need scikit-learn.
  python3-sklearn
  # ONNX model export: Debian's ONNX protos (onnx/onnx_pb.h, libonnx_proto) over protobuf.
  libonnx-dev libprotobuf-dev protobuf-compiler
  # URDF robots: liburdfdom, tinyxml2 for line numbers, assimp for meshes.
  liburdfdom-dev libtinyxml2-dev libassimp-dev
  # dojo fuzz: the zstd tool unpacks replay seeds (tests/fuzz/make_corpus.py), time measures CPU
  # seconds per target; libFuzzer is clang's.
  zstd python3 time
)
# Benchmarks compare against PyTorch on the CPU (Debian's build, run with /usr/bin/python3).
# Debian's torch calls BLAS through libblas.so.3; OpenBLAS registers itself as that alternative with
# a higher priority than the reference BLAS, so torch runs on OpenBLAS (pinned to one thread).
if [ "${1:-}" = "--bench" ]; then
  packages+=(python3 python3-torch python3-numpy libopenblas0-pthread)
fi

# --onnx: ONNX Runtime (CPU) for checking exported models, from the npm registry at the versions
# pinned in scripts/onnxruntime/package-lock.json, into scripts/onnxruntime/node_modules. Its install
# script only fetches GPU binaries, so it is skipped; the CPU library ships inside the package.
# Uses the machine's node and npm (Debian's npm package conflicts with NodeSource's nodejs).
if [ "${1:-}" = "--onnx" ]; then
  onnx_dir="$(cd "$(dirname "$0")" && pwd)/onnxruntime"
  if [ -f "$onnx_dir/node_modules/onnxruntime-node/package.json" ]; then
    echo "install-deps: onnxruntime-node present"
  elif command -v npm >/dev/null 2>&1; then
    (cd "$onnx_dir" && npm ci --ignore-scripts --no-audit --no-fund) || echo "install-deps: onnxruntime-node not installed; the ONNX Runtime tests will skip" >&2
  else
    echo "install-deps: npm not found; the ONNX Runtime tests will skip" >&2
  fi
fi

# Only ask apt when something is missing, so a warm machine starts at once.
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

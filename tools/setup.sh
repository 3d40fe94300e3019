#!/usr/bin/env bash
# Create .venv in the checkout and install the project with its test extras and every optional
# extra the tests exercise (distributed: Ray and fsspec; viewer: rerun; rl: Stable-Baselines3).
#
#   bash tools/setup.sh            # CPU build of torch (no multi-GB CUDA download)
#   TORCH=cuda bash tools/setup.sh # torch from PyPI as is (CUDA build on Linux x86_64)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null || PY=python3
[ -x .venv/bin/python ] || "$PY" -m venv .venv
. .venv/bin/activate
# uv installs the project's 2 GB of requirements in parallel (13 s where pip took 72 s on 2 cores);
# pip still installs torch, because only pip looks in pip's find-links, where a CPU wheel may lie.
python -m pip install --quiet --disable-pip-version-check "uv==0.13.15"
if ! python -c "import torch" 2>/dev/null; then
  if [ "${TORCH:-cpu}" = cuda ]; then
    python -m pip install --quiet --no-compile "torch==2.13.0"
  else
    # PyTorch's CPU index; where a CPU wheel of this release is already on disk
    # (pip's find-links), pip takes that and the index is not waited for.
    python -m pip install --quiet --no-compile "torch==2.13.0" --index-url https://download.pytorch.org/whl/cpu --retries 0 --timeout 10
  fi
fi
# --compile-bytecode: every .py in the environment, torch's too, on every core, so that the tests'
# first imports do not compile.
uv pip install --quiet --compile-bytecode -e ".[test,distributed,viewer,rl]"
# nuscenes-devkit 1.2.0 pins numpy<2 but runs on numpy 2; its other requirements are in the test extra.
uv pip install --quiet --no-deps "nuscenes-devkit==1.2.0"
# numba compiles the LiDAR's, the world builder's and the point codec's kernels on first use and caches
# them beside the sources: once here (about 25 s, two processes), instead of in every process that
# starts before the cache exists (each generate worker, Ray task and test worker).
python -m simlidar.precompile

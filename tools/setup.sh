#!/usr/bin/env bash
# Create .venv in the checkout and install the project with its test extras and every optional
# extra the tests exercise (distributed: Ray and fsspec; viewer: rerun).
#
#   bash tools/setup.sh            # CPU build of torch (no multi-GB CUDA download)
#   TORCH=cuda bash tools/setup.sh # torch from PyPI as is (CUDA build on Linux x86_64)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null || PY=python3
[ -x .venv/bin/python ] || "$PY" -m venv .venv
. .venv/bin/activate
python -m pip install --quiet --upgrade pip
compiling=
if ! python -c "import torch" 2>/dev/null; then
  # torch and its requirements are installed without byte-compiling them, and compiled in the background
  # while the next pip run (one core: downloads, unpacking) installs the rest: the same .pyc files, on
  # the other core. Byte-compiling is most of the time of installing torch.
  site=$(python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
  since=$(mktemp)
  if [ "${TORCH:-cpu}" = cuda ]; then
    python -m pip install --quiet --no-compile "torch==2.13.0"
  else
    # PyTorch's CPU index; where a CPU wheel of this release is already on disk
    # (pip's find-links), pip takes that and the index is not waited for.
    python -m pip install --quiet --no-compile "torch==2.13.0" --index-url https://download.pytorch.org/whl/cpu --retries 0 --timeout 10
  fi
  new=$(cd "$site" && find . -mindepth 1 -maxdepth 1 -newer "$since")  # what this pip run installed or upgraded
  rm -f "$since"
  if [ -n "$new" ]; then
    # like pip's own compiling, a file that does not compile is left as it is
    (cd "$site" && python -m compileall -q $new >/dev/null 2>&1 || true) &
    compiling=$!
  fi
fi
python -m pip install --quiet -e ".[test,distributed,viewer,rl]"
# nuscenes-devkit 1.2.0 pins numpy<2 but runs on numpy 2; its other requirements are in the test extra.
python -m pip install --quiet --no-deps "nuscenes-devkit==1.2.0"
if [ -n "$compiling" ]; then wait "$compiling"; fi

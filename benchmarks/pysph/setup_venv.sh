#!/usr/bin/env bash
# Recreate benchmarks/.venv-pysph from benchmarks/pysph/requirements-pysph.txt.
# Needs: python3.11 with venv + headers, gcc (OpenMP via -fopenmp), PyPI.
# Building PySPH's Cython extensions takes ~7 min on 2 cores.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
VENV="${VENV:-$HERE/../.venv-pysph}"
REQ="$HERE/requirements-pysph.txt"
PY="${PYTHON:-python3}"

if [[ "${1:-}" == "--force" ]]; then rm -rf "$VENV"; fi
"$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install -q "$(grep -i '^pip==' "$REQ")"
# Everything except PySPH first (these are the build dependencies too) ...
grep -v -i -e '^pysph==' -e '^pip==' -e '^#' -e '^$' "$REQ" > "$VENV/.req-nopysph.txt"
"$VENV/bin/python" -m pip install -r "$VENV/.req-nopysph.txt"
# ... then PySPH from source against exactly those versions.
"$VENV/bin/python" -m pip install --no-build-isolation --no-deps \
    "$(grep -i '^pysph==' "$REQ")"
"$VENV/bin/python" -c "import pysph, compyle, scipy; print('PySPH', pysph.__version__, 'OK')"

#!/usr/bin/env bash
# docs/USAGE.md's tables of bake maps and engine presets are what the build's table prints.
set -euo pipefail
exec python3 "${MESO_SOURCE_DIR:?}/tools/update_map_docs.py" "${MESO_EXE:?}" --check

#!/usr/bin/env bash
# Prints the one Python interpreter of the project's scripts (plots, report
# pages, cross-checks, the recorder's helpers):
#   $AUTODRIVE_PYTHON if set, else the virtual environment that scripts/setup.sh
#   made ($AUTODRIVE_VENV, default ~/.cache/autodrive/venv), else Debian's
#   /usr/bin/python3. Never the first python3 on PATH (often pyenv's or conda's).
# scripts/build.sh records the answer in the build (AUTODRIVE_PYTHON), and the
# CLI uses the recorded one unless $AUTODRIVE_PYTHON is set when it runs.
set -euo pipefail
if [[ -n "${AUTODRIVE_PYTHON:-}" ]]; then
  echo "$AUTODRIVE_PYTHON"
elif [[ -x "${AUTODRIVE_VENV:-$HOME/.cache/autodrive/venv}/bin/python" ]]; then
  echo "${AUTODRIVE_VENV:-$HOME/.cache/autodrive/venv}/bin/python"
else
  echo /usr/bin/python3
fi

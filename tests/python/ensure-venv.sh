#!/usr/bin/env bash
# Creates (or reuses) the tests' Python virtual environment: ensure-venv.sh VENV_DIR REQUIREMENTS.
# Called by the Maven build before the tests (phase generate-test-resources). The environment is
# reused while the requirements file is unchanged (a stamp holds its checksum).
set -euo pipefail
venv="$1"
req="$2"
stamp="$venv/.requirements.sha256"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [ -x "$venv/bin/python" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  exit 0
fi
python="${GRASPSIM_PYTHON:-python3}"
if ! command -v "$python" >/dev/null 2>&1; then
  echo "graspsim tests: no $python found; the tests' Python emulators need Python 3 with venv" >&2
  echo "  (Debian: apt-get install python3 python3-venv)" >&2
  exit 1
fi
echo "graspsim tests: creating the Python environment $venv from $req ..." >&2
rm -rf "$venv"
if ! "$python" -m venv "$venv" >&2; then
  echo "graspsim tests: '$python -m venv' failed; install the venv module" >&2
  echo "  (Debian: apt-get install python3-venv)" >&2
  rm -rf "$venv"
  exit 1
fi
if ! "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req" >&2; then
  echo "graspsim tests: pip could not install $req into $venv (is PyPI reachable?)" >&2
  rm -rf "$venv"
  exit 1
fi
echo "$want" > "$stamp"

#!/usr/bin/env bash
# Installs the pinned SUMO (PyPI eclipse-sumo) into the project's virtual environment .venv/
# (never the system Python) and prints the SUMO_HOME to use on its last line:
#
#     export SUMO_HOME="$(scripts/install-sumo.sh)"
#
# Idempotent: a second run only checks the version. On a bare Debian 12, SUMO's binaries also
# need libx11-6 libxext6 libxrender1 libgl1 (sumo) and libatomic1 (netconvert); pass
# --with-system-libs (as root) to apt-get install them.
set -euo pipefail

SUMO_VERSION="1.28.0"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
python="${PYTHON:-python3}"

if [[ "${1:-}" == "--with-system-libs" ]]; then
    missing=()
    for pkg in libx11-6 libxext6 libxrender1 libgl1 libatomic1; do
        status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
        [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
    done
    if ((${#missing[@]})); then
        echo "installing ${missing[*]}" >&2
        apt-get update -qq >&2
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2
    fi
fi

if [[ ! -x "$venv/bin/python" ]]; then
    echo "creating $venv" >&2
    "$python" -m venv "$venv" >&2
fi
installed="$("$venv/bin/python" -m pip show eclipse-sumo 2>/dev/null | sed -n 's/^Version: //p' || true)"
if [[ "$installed" != "$SUMO_VERSION" ]]; then
    echo "installing eclipse-sumo==$SUMO_VERSION into $venv" >&2
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "eclipse-sumo==$SUMO_VERSION" >&2
fi
home="$("$venv/bin/python" -c 'import sumo, os; print(os.path.dirname(sumo.__file__))')"
"$home/bin/sumo" --version >/dev/null
"$home/bin/netconvert" --version >/dev/null
echo "$home"

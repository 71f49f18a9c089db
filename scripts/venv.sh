# SPDX-License-Identifier: Apache-2.0
# Sourced by scripts/setup-python.sh and scripts/setup-blender.sh: one rule for the project's
# virtual environments, each made from Debian's /usr/bin/python3.
#
#   ensure_venv VENV SYSTEM_SITE REQUIREMENTS WHAT CHECK
#
# makes VENV (remade if it was made by another interpreter, for another place, or with the
# other SYSTEM_SITE: true = --system-site-packages, false = without), then installs the
# pinned REQUIREMENTS when they (or the interpreter) changed since the last run (a stamp
# file), and runs the Python statement CHECK, which must fail loudly if the packages are
# broken. WHAT names the environment in messages. A second run with nothing changed takes
# a fraction of a second.
ensure_venv() {
  local venv="$1" system_site="$2" requirements="$3" what="$4" check="$5"
  local base=/usr/bin/python3
  if [ -x "$venv/bin/python" ] &&
     ! grep -qx "include-system-site-packages = $system_site" "$venv/pyvenv.cfg" 2>/dev/null; then
    echo "clay: $venv's include-system-site-packages is not $system_site; remaking it" >&2
    rm -rf "$venv"
  fi
  if [ -x "$venv/bin/python" ] &&
     [ "$("$venv/bin/python" -c 'import sys; print(sys.base_prefix)' 2>/dev/null)" != /usr ]; then
    echo "clay: $venv was not made from $base; remaking it" >&2
    rm -rf "$venv"
  fi
  # A venv made for another place (a copied or moved checkout) has its scripts' #! lines
  # pointing there, where anyone might create a python: remade here.
  if [ -x "$venv/bin/python" ]; then
    local made_for
    made_for="$(sed -n 's/^command = .* \(\/[^ ]*\)$/\1/p' "$venv/pyvenv.cfg" 2>/dev/null)"
    if [ -n "$made_for" ] && [ "$(realpath -m "$made_for")" != "$(realpath -m "$venv")" ]; then
      echo "clay: $venv was made for $made_for; remaking it" >&2
      rm -rf "$venv"
    fi
  fi
  if [ ! -x "$venv/bin/python" ]; then
    echo "clay: making the $what $venv" >&2
    if [ "$system_site" = true ]; then
      "$base" -m venv --system-site-packages "$venv"
    else
      "$base" -m venv "$venv"
    fi
  fi
  # Reinstall only when the requirements (or the interpreter) changed since the last run.
  local stamp="$venv/.clay-requirements" want
  want="$(cat "$requirements" <("$venv/bin/python" -VV) | sha256sum | cut -d' ' -f1)"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "clay: installing the packages of $(basename "$requirements") into $venv" >&2
    "$venv/bin/python" -m pip install -q --upgrade 'pip==26.3.1'
    "$venv/bin/python" -m pip install -q -r "$requirements"
    "$venv/bin/python" -c "$check"
    echo "$want" >"$stamp"
  fi
  echo "clay: $what $venv ready" >&2
}

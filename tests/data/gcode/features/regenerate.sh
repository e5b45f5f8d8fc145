#!/usr/bin/env bash
# Regenerate the canonical output of the feature programs with LinuxCNC's standalone
# interpreter (Debian package linuxcnc-uspace; see ../rs274/regenerate.sh for the corpus).
# The tool table and ini are the corpus's. Run from anywhere; needs rs274 on PATH.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for prog in "$here"/*.ngc; do
  name=$(basename "$prog" .ngc)
  (cd "$here" && rs274 -i ../rs274/rs274.ini -t ../rs274/tool.tbl -g "$name.ngc" < /dev/null \
     > "$name.canon" 2> "$name.stderr") || { echo "$name: refused: $(tail -1 "$name.stderr")"; }
  rm -f "$name.stderr"
done

#!/usr/bin/env bash
# Regenerate the LinuxCNC reference output of the cutter-compensation fixtures
# (tests/data/gcode/kerf/*.ngc) used by tests/feeddrive/cnc/test_kerf.py.
#
# Needs LinuxCNC's standalone interpreter rs274 (Debian package linuxcnc-uspace; the
# checked-in files were made with linuxcnc-uspace
# 2.9.0~pre1+git20230208.f1270d6ed7-1+deb12u2, Debian 12):
#     apt-get update && apt-get install -y linuxcnc-uspace
#
# For each program NAME.ngc, run in this directory:
#     rs274 -t tool.tbl -g NAME.ngc < /dev/null > NAME.canon 2> stderr
# * tool.tbl holds T1 with diameter 0; every program sets the kerf in program units (mm)
#   with "G10 L1 P1 R<radius>" then "T1 M6" (the tool table itself is read as inches);
#   arc_arc.ngc also uses G41.1 D<diameter>.
# * Every line of a program carries N<its line number>; rs274 prints the N word of the
#   block being executed when a canonical call is issued (see test_kerf.py for how the
#   test maps calls back to moves).
# * stdout is kept byte for byte as NAME.canon. rs274 always writes "executing" on
#   stderr; anything else there (the error message, then the offending block) is kept
#   as NAME.err, and the program counts as refused (the err_*.ngc programs must be).
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"
RS274="${RS274:-rs274}"
command -v "$RS274" >/dev/null 2>&1 || { echo "rs274 not found (apt-get install linuxcnc-uspace)" >&2; exit 2; }
cd "$HERE" || exit 2
rm -f ./*.canon ./*.err
status=0
for prog in ./*.ngc; do
    name="$(basename "$prog" .ngc)"
    "$RS274" -t tool.tbl -g "$(basename "$prog")" < /dev/null > "$name.canon" 2> "$name.stderr"
    rc=$?
    grep -v -x 'executing' "$name.stderr" > "$name.err"
    rm -f "$name.stderr"
    if [ -s "$name.err" ]; then
        echo "$name: refused (rc $rc): $(head -n 1 "$name.err")"
        case "$name" in err_*) ;; *) status=1 ;; esac
    else
        rm -f "$name.err"
        echo "$name: accepted"
        case "$name" in err_*) status=1 ;; esac
    fi
done
echo "rs274 from linuxcnc-uspace $(dpkg-query -W -f='${Version}' linuxcnc-uspace 2>/dev/null || echo '(version unknown)')"
exit $status

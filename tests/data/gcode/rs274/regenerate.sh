#!/usr/bin/env bash
# Regenerate the LinuxCNC canonical reference output for every program in
# ../programs/ .  Needs the standalone interpreter `rs274` (Debian package
# linuxcnc-uspace; the checked-in .canon files were made with
#   linuxcnc-uspace 2.9.0~pre1+git20230208.f1270d6ed7-1+deb12u2  (Debian 12 bookworm)
# ).  Install with:  apt-get update && apt-get install -y linuxcnc-uspace
#
# Exact command line used for each program P (run from any directory):
#
#     rs274 -i rs274.ini -t tool.tbl -g P  < /dev/null  > NAME.canon  2> stderr
#
#   (run with the program's own directory as working directory)
#   * rs274.ini (this directory) only sets [TRAJ] SPINDLES = 3 so that
#     "M3 $1" (second spindle) is legal; no -v var file (rs274 then uses its built-in defaults:
#     all numbered parameters 0, G54 offsets 0, block delete OFF,
#     continue mode 2 = stop on first error);
#   * tool.tbl (this directory) gives tools T0..T6 and T26 with the
#     diameters listed there (inches, as the LinuxCNC tool table is read here);
#   * stdout is stored byte-for-byte; rs274 always prints the single line
#     "executing" on stderr, which is ignored.
#
# A program is "accepted" when rs274 exits 0 and stderr holds nothing but
# that "executing" line.  Otherwise it is "refused": the first error line
# is recorded in results.tsv and whatever rs274 printed on stdout before it
# stopped goes to partial/NAME.canon (NOT a reference, just a debugging aid).
#
# Substituted runs (files NAME.subst.canon): rs274 outside a running
# LinuxCNC has no HAL, so #<_hal[...]> reads fail with
# "Named parameter #<_hal[...]> not defined".  For programs that contain
# #<_hal[plasmac.cut-feed-rate]> a temporary copy is made in which that
# text is replaced by a number and the copy is run with the same command:
#     G21 (metric) programs:  #<_hal[plasmac.cut-feed-rate]>  ->  1000   (mm/min)
#     G20 (inch)   programs:  #<_hal[plasmac.cut-feed-rate]>  ->  40     (in/min)
# (a program is taken to be inch when it contains a G20 word, else metric).
# #<_hal[plasmac.float-switch-travel]> is left alone (that program is
# refused anyway: rotary + probing).  The corpus files themselves are never
# modified.  The substituted copy keeps the original file name so that
# COMMENT()/MESSAGE() lines are unaffected.
#
# Usage:  bash regenerate.sh            (writes into this directory)
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"
PROGS="$HERE/../programs"
TOOLS="$HERE/tool.tbl"
INI="$HERE/rs274.ini"
RS274="${RS274:-rs274}"
TIMEOUT="${TIMEOUT:-120}"

command -v "$RS274" >/dev/null 2>&1 || { echo "rs274 not found (apt-get install linuxcnc-uspace)" >&2; exit 2; }

mkdir -p "$HERE/partial"
rm -f "$HERE"/*.canon "$HERE"/partial/*.canon
RESULTS="$HERE/results.tsv"
printf 'file\trun\tstatus\tmessage\n' > "$RESULTS"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

run_one() {   # $1 = program path, $2 = output stem, $3 = run label
    local prog="$1" stem="$2" label="$3" rc msg
    ( cd "$(dirname "$prog")" && timeout "$TIMEOUT" "$RS274" -i "$INI" -t "$TOOLS" -g "$(basename "$prog")" \
          < /dev/null > "$TMP/out" 2> "$TMP/err" )
    rc=$?
    msg="$(grep -v -x 'executing' "$TMP/err" | head -n 1 | tr '\t' ' ')"
    if [ "$rc" -eq 0 ] && [ -z "$msg" ]; then
        cp "$TMP/out" "$HERE/$stem.canon"
        printf '%s\t%s\taccepted\t\n' "$(basename "$prog")" "$label" >> "$RESULTS"
    else
        [ -z "$msg" ] && msg="exit status $rc"
        [ "$rc" -eq 124 ] && msg="timeout after ${TIMEOUT}s"
        cp "$TMP/out" "$HERE/partial/$stem.canon"
        printf '%s\t%s\trefused\t%s\n' "$(basename "$prog")" "$label" "$msg" >> "$RESULTS"
    fi
}

for prog in "$PROGS"/*; do
    [ -f "$prog" ] || continue
    base="$(basename "$prog")"
    stem="${base%.*}"
    run_one "$prog" "$stem" plain
    if grep -q '#<_hal\[plasmac.cut-feed-rate\]>' "$prog"; then
        if grep -q -i -E '(^|[^0-9.])G20([^0-9.]|$)' "$prog"; then feed=40; else feed=1000; fi
        mkdir -p "$TMP/subst"
        sed "s/#<_hal\[plasmac\.cut-feed-rate\]>/$feed/g" "$prog" > "$TMP/subst/$base"
        run_one "$TMP/subst/$base" "$stem.subst" "subst(cut-feed-rate=$feed)"
    fi
done

echo "rs274 from linuxcnc-uspace $(dpkg-query -W -f='${Version}' linuxcnc-uspace 2>/dev/null || echo '(version unknown)')"
awk -F'\t' 'NR>1{n[$3]++} END{for (k in n) print k": "n[k]}' "$RESULTS"

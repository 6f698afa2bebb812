#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# run_golden.sh ISD NUMDIFF CASE [EXPECTED-DIR]
#
# Runs one golden case and compares it with its expected files, which sit
# beside the case (or in EXPECTED-DIR, used for examples/):
#   CASE = DIR/NAME.isd  run `isd [ARGS] NAME.isd` with stdin from /dev/null
#   CASE = DIR/NAME.in   run `isd --interactive [ARGS]` with NAME.in as stdin
#                        (a REPL transcript)
#   NAME.out   expected stdout, compared with numdiff (numbers to a relative
#              tolerance, default 1e-6 with an absolute floor 1e-12; text
#              exactly); a missing .out means no output
#   NAME.err   expected stderr, exact (caret lines included); when it exists
#              the exit status must be 1 (0 for a REPL transcript, which
#              carries on after errors), otherwise stderr must be empty and
#              the exit status 0
#   NAME.args  extra command-line arguments, split and unquoted as sh does
#              (e.g. --csv)
#   NAME.argv  arguments after the script (its `args`), split the same way
#   NAME.exit  the exit status expected with a .err, instead of the case's
#              `# exit:` line (an example run with a bad argument)
# The leading comment lines of the case may say
#   # tolerance: RTOL [ATOL]   numeric tolerance for this case
#   # needs: PROGRAM...        skip (exit 77) when a program is missing
#   # exit: N                  the exit status expected with a .err (warnings)
#
# The case runs in a scratch folder holding symbolic links to every file of
# DIR, so diagnostics name `NAME.isd:LINE:COL`, data files beside the case
# are found, and files the case writes (export, plot) stay out of the
# source tree.  LC_ALL=C; HOME, XDG_STATE_HOME and ISD_HISTORY point into
# the scratch folder.  Exit status: 0 pass, 1 fail (diffs on stdout), 77
# skip, 99 bad case.

if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "usage: run_golden.sh ISD NUMDIFF CASE [EXPECTED-DIR]" >&2
  exit 99
fi

# abspath PATH: PATH made absolute against the starting folder.
abspath()
{
  case $1 in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s/%s\n' "$PWD" "$1" ;;
  esac
}

isd=$(abspath "$1")
numdiff=$(abspath "$2")
case_file=$(abspath "$3")
dir=$(dirname "$case_file")
base=$(basename "$case_file")
name=${base%.*}
ext=${base##*.}
expdir=$dir
[ $# -eq 4 ] && expdir=$(abspath "$4")

if [ ! -f "$case_file" ] || { [ "$ext" != isd ] && [ "$ext" != in ]; }; then
  echo "run_golden.sh: $case_file: no such .isd or .in case" >&2
  exit 99
fi
for prog in "$isd" "$numdiff"; do
  if [ ! -x "$prog" ]; then
    echo "run_golden.sh: $prog: not an executable" >&2
    exit 99
  fi
done

# Leading comment block (a #! line included).
header=$(awk '/^#/ { print; next } { exit }' "$case_file")

rtol=1e-6
atol=1e-12
tol=$(printf '%s\n' "$header" | sed -n 's/^#[[:space:]]*tolerance:[[:space:]]*//p' | head -n 1)
if [ -n "$tol" ]; then
  # shellcheck disable=SC2086
  set -- $tol
  rtol=$1
  [ $# -ge 2 ] && atol=$2
fi
needs=$(printf '%s\n' "$header" | sed -n 's/^#[[:space:]]*needs:[[:space:]]*//p')
# `# exit: 0` for a case whose stderr holds warnings but that succeeds
exit_header=$(printf '%s\n' "$header" | sed -n 's/^#[[:space:]]*exit:[[:space:]]*\([0-9]*\).*/\1/p' | head -n 1)
if [ -f "$expdir/$name.exit" ]; then
  exit_header=$(cat "$expdir/$name.exit")
fi
for prog in $needs; do
  if ! command -v "$prog" >/dev/null 2>&1; then
    echo "SKIP: $name needs $prog, which is not installed"
    exit 77
  fi
done

tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
work=$tmp/work
mkdir "$work" "$tmp/home" || exit 99
for f in "$dir"/* "$dir"/.[!.]*; do
  [ -e "$f" ] || continue
  ln -s "$f" "$work/$(basename "$f")" || exit 99
done

set --
if [ -f "$expdir/$name.args" ]; then
  # Shell words, so that quoted arguments (-e '1 + 2') work.
  eval "set -- $(tr '\n' ' ' <"$expdir/$name.args")"
fi
# The script's own arguments follow its name: then "$@" holds it.
script_named=
if [ "$ext" = isd ] && [ -f "$expdir/$name.argv" ]; then
  eval "set -- \"\$@\" \"\$name.isd\" $(tr '\n' ' ' <"$expdir/$name.argv")"
  script_named=yes
fi

cd "$work" || exit 99
HOME=$tmp/home
XDG_STATE_HOME=$tmp/home/state
ISD_HISTORY=$tmp/home/history
LC_ALL=C
export HOME XDG_STATE_HOME ISD_HISTORY LC_ALL
if [ "$ext" = in ]; then
  shown="isd --interactive${*:+ $*} < $name.in"
  "$isd" --interactive "$@" <"$case_file" >"$tmp/out" 2>"$tmp/err"
elif [ -n "$script_named" ]; then
  shown="isd $*"
  "$isd" "$@" </dev/null >"$tmp/out" 2>"$tmp/err"
else
  shown="isd${*:+ $*} $name.isd"
  "$isd" "$@" "$name.isd" </dev/null >"$tmp/out" 2>"$tmp/err"
fi
status=$?

failed=0
if [ -f "$expdir/$name.out" ]; then
  "$numdiff" -r "$rtol" -a "$atol" "$expdir/$name.out" "$tmp/out"
  nd=$?
  if [ "$nd" -eq 2 ]; then
    echo "run_golden.sh: numdiff could not compare (tolerance '$rtol' '$atol'?)" >&2
    exit 99
  fi
  if [ "$nd" -ne 0 ]; then
    echo "--- stdout differs from $name.out (rtol $rtol, atol $atol):"
    diff -u "$expdir/$name.out" "$tmp/out"
    failed=1
  fi
elif [ -s "$tmp/out" ]; then
  echo "--- stdout should be empty (there is no $name.out):"
  diff -u /dev/null "$tmp/out"
  failed=1
fi

if [ -f "$expdir/$name.err" ]; then
  # a script stops at its first error with status 1; the REPL carries on
  want_status=1
  [ "$ext" = in ] && want_status=0
  [ -n "$exit_header" ] && want_status=$exit_header
  if ! cmp -s "$expdir/$name.err" "$tmp/err"; then
    echo "--- stderr differs from $name.err:"
    diff -u "$expdir/$name.err" "$tmp/err"
    failed=1
  fi
else
  want_status=0
  if [ -s "$tmp/err" ]; then
    echo "--- stderr should be empty (there is no $name.err):"
    diff -u /dev/null "$tmp/err"
    failed=1
  fi
fi

if [ "$status" -ne "$want_status" ]; then
  echo "--- exit status $status, want $want_status"
  failed=1
fi
if [ "$failed" -ne 0 ]; then
  echo "FAIL: (cd $dir && $shown): exit status $status"
  exit 1
fi
exit 0

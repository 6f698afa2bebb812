#!/bin/sh
# Output that is not a terminal is never paged: a script, -e code and
# --interactive, with PAGER set to a pager that records what it reads.  TAP.
# Usage: pager_notty.sh ISD RECORD_PAGER
# SPDX-License-Identifier: GPL-3.0-or-later
isd=$1
n=0
failed=0
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
export LC_ALL=C
export PAGER="/bin/sh $2 $tmp/paged"

# shellcheck source=tests/repl/tap.sh
. "$(dirname "$0")/tap.sh"

"$isd" -e 'help()' -e 'sweep((x) -> x, x = 1 .. 40)' >"$tmp/out" 2>&1
check "$?:$(grep -c -e '^Topics:' -e '^40  *40$' "$tmp/out")" "0:2" "-e: help() and a long table are printed"
printf 'help\n?sqrt\n' >"$tmp/in"
"$isd" --interactive <"$tmp/in" >"$tmp/out" 2>&1
check "$?:$(grep -c -e 'Topics:' -e 'Square root' "$tmp/out")" "0:2" "--interactive: help is printed"
check "$(ls "$tmp")" "in
out" "the pager never ran"

echo "1..$n"
exit $failed

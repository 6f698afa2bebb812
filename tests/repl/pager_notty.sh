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

# check GOT WANT DESCRIPTION
check() {
	n=$((n + 1))
	if [ "$1" = "$2" ]; then
		echo "ok $n - $3"
	else
		echo "not ok $n - $3"
		printf '%s\n' "$1" | sed 's/^/#   got:  /'
		printf '%s\n' "$2" | sed 's/^/#   want: /'
		failed=1
	fi
}

"$isd" -e 'help()' -e 'sweep((x) -> x, x = 1 .. 40)' >"$tmp/out" 2>&1
check "$?:$(grep -c -e '^Topics:' -e '^40  *40$' "$tmp/out")" "0:2" "-e: help() and a long table are printed"
printf 'help\n?sqrt\n' >"$tmp/in"
"$isd" --interactive <"$tmp/in" >"$tmp/out" 2>&1
check "$?:$(grep -c -e 'Topics:' -e 'Square root' "$tmp/out")" "0:2" "--interactive: help is printed"
check "$(ls "$tmp")" "in
out" "the pager never ran"

echo "1..$n"
exit $failed

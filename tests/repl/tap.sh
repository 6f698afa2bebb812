# The TAP check of the shell tests in this folder, sourced by them:
# check GOT WANT DESCRIPTION prints "ok N" when GOT is WANT, else "not ok N"
# with both, and sets failed=1.  The sourcing script starts n=0 failed=0
# and ends with echo "1..$n"; exit $failed.
# SPDX-License-Identifier: GPL-3.0-or-later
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

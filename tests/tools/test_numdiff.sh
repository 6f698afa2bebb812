#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# TAP test of tests/tools/numdiff: crafted pairs of files with the exit
# status each must give (0 same, 1 different, 2 usage or I/O error).
# Usage: test_numdiff.sh NUMDIFF
numdiff=$1
[ -x "$numdiff" ] || { echo "usage: test_numdiff.sh NUMDIFF" >&2; exit 99; }
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
n=0
failures=0

# check WANT EXPECTED ACTUAL DESCRIPTION [OPTION...]: EXPECTED and ACTUAL
# are printf formats (no arguments) for the two files.
check()
{
  want=$1
  desc=$4
  # shellcheck disable=SC2059
  printf -- "$2" >"$tmp/e"
  # shellcheck disable=SC2059
  printf -- "$3" >"$tmp/a"
  shift 4
  "$numdiff" "$@" "$tmp/e" "$tmp/a" >"$tmp/out" 2>&1
  got=$?
  n=$((n + 1))
  if [ "$got" -eq "$want" ]; then
    echo "ok $n - $desc"
  else
    echo "not ok $n - $desc (exit $got, want $want)"
    sed 's/^/# /' "$tmp/out"
    failures=$((failures + 1))
  fi
}

check 0 'x = 3 kN/m\n[1, 2, 3]\n' 'x = 3 kN/m\n[1, 2, 3]\n' 'identical files'
check 0 '1\n' '1.0000005\n' 'relative difference 5e-7 is within the default 1e-6'
check 1 '1\n' '1.000002\n' 'relative difference 2e-6 is not'
check 0 '2.5e3\n' '2500.001\n' 'rtol scales with |expected| (4e-7 of 2500)'
check 1 '1\n' '1.00001\n' '1e-5 fails at the default'
check 0 '1\n' '1.00001\n' '-r 1e-4 accepts 1e-5' -r 1e-4
check 0 '0\n' '1e-13\n' 'absolute floor 1e-12 near zero'
check 1 '0\n' '1e-9\n' '1e-9 is beyond the absolute floor'
check 0 '0\n' '1e-9\n' '-a 1e-8 accepts 1e-9' -a 1e-8
check 0 '1.5e-3 -0 +2\n' '0.0015 0 2.0\n' 'exponents, signs and zeros compare by value'
check 0 'inf -inf nan infinity\n' 'inf -inf nan inf\n' 'inf and nan'
check 1 'inf\n' '-inf\n' 'inf differs from -inf'
check 1 'nan\n' '1\n' 'nan differs from a number'
check 1 '3 kg\n' '3 g\n' 'text must match exactly'
check 1 'J1\n' 'J2\n' 'digits inside a word are text'
check 1 'x1e5\n' 'x1.0000000001e5\n' 'a number glued to a name is text'
check 1 '0x10\n' '0x1A\n' 'hexadecimal is text'
check 1 '1.2.3\n' '1.2.4\n' 'dotted versions are text'
check 0 'information\n' 'information\n' '"inf" inside a word is text'
check 0 'a      1.5   m\nbb     20    m\n' 'a 1.5 m\nbb 20 m\n' 'runs of spaces compare equal (column alignment)'
check 0 '  3\n\t4\n' '3\n4\n' 'leading whitespace is ignored'
check 0 '3   \n' '3\n' 'trailing whitespace is ignored'
check 1 '[1, 2]\n' '[1,2]\n' 'presence of whitespace between tokens matters'
check 1 '12\n' '1 2\n' 'a space splits a number'
check 1 '1 2\n' '1\n2\n' 'newlines must match'
check 1 '1\n2\n' '1\n\n2\n' 'an extra blank line is a difference'
check 1 '1\n2\n' '1\n' 'a missing line is a difference'
check 0 '3\n' '3' 'a missing final newline is ignored'
check 0 '45%%\n' '45.00000001%%\n' 'number followed by a percent sign'
check 1 '45%%\n' '45.1%%\n' 'number followed by a percent sign differs'
check 0 '3 \302\265m\n' '3.0000000001 \302\265m\n' 'UTF-8 units'
check 1 '\302\2652\n' '\302\2653\n' 'digits after a UTF-8 byte are text'
check 0 '0 .. 1\n1..3\n' '0 .. 1.0\n1..3\n' 'ranges'
check 2 '1\n' '1\n' 'bad -r is a usage error' -r abc
check 2 '1\n' '1\n' 'negative tolerance is a usage error' -a -1

# The report names both lines and both tokens.
printf 'a\nb\nc 1.5\n' >"$tmp/e"
printf 'a\nb\nc 1.7\n' >"$tmp/a"
"$numdiff" "$tmp/e" "$tmp/a" >"$tmp/out"
n=$((n + 1))
if grep -q "$tmp/e:3 and $tmp/a:3 differ" "$tmp/out" && grep -q "expected '1.5'" "$tmp/out" &&
  grep -q "actual   '1.7'" "$tmp/out"; then
  echo "ok $n - report names lines and tokens"
else
  echo "not ok $n - report names lines and tokens"
  sed 's/^/# /' "$tmp/out"
  failures=$((failures + 1))
fi

"$numdiff" "$tmp/e" "$tmp/missing" >/dev/null 2>&1
got=$?
n=$((n + 1))
if [ "$got" -eq 2 ]; then
  echo "ok $n - unreadable file gives 2"
else
  echo "not ok $n - unreadable file gives 2 (exit $got)"
  failures=$((failures + 1))
fi

echo "1..$n"
[ "$failures" -eq 0 ]

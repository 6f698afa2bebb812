#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# man_sync.sh ISD PAGE: the BUILTINS section of isd(7) must be exactly what
# `isd --man-builtins` generates from the builtins table (run scripts/genman
# after changing a builtin's help).
set -u
isd=$1
page=$2
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
"$isd" --man-builtins > "$tmp/want" || exit 99
awk '/^\.\\" BEGIN BUILTINS/ { on = 1; next } /^\.\\" END BUILTINS/ { on = 0 } on' "$page" > "$tmp/have"
if ! cmp -s "$tmp/want" "$tmp/have"; then
  echo "man/isd.7 is out of step with the builtins table; run scripts/genman:"
  diff -u "$tmp/have" "$tmp/want" | head -40
  exit 1
fi
echo "BUILTINS section of isd(7) matches the builtins table ($(grep -c '^\.TP' "$tmp/want") entries)"

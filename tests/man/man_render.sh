#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# man_render.sh ISD PAGE: render isd(7) as a reader sees it (man -l, else
# groff -man, else mandoc; skip, 77, without any) and check that every
# builtin's synopsis and every example of its help appears in the rendered
# text verbatim, double quotes and spaces included, each example on a line
# of its own.
set -u
isd=$1
page=$2
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
# wide enough that no synopsis wraps; examples are displays (no filling)
MANWIDTH=400
LC_ALL=C.UTF-8
export MANWIDTH LC_ALL
if command -v man >/dev/null 2>&1 && man -l "$page" > "$tmp/raw" 2>/dev/null && [ -s "$tmp/raw" ]; then
  how="man -l"
elif command -v groff >/dev/null 2>&1; then
  how="groff -man -Tutf8"
  groff -man -Tutf8 -rLL=400n "$page" > "$tmp/raw" 2>/dev/null || exit 99
elif command -v mandoc >/dev/null 2>&1; then
  how="mandoc -Tutf8"
  mandoc -Tutf8 -O width=400 "$page" > "$tmp/raw" || exit 99
else
  echo "SKIP: no man, groff or mandoc to render the page"
  exit 77
fi
# drop overstriking (bold, underline) and the indentation
if command -v col >/dev/null 2>&1; then
  col -bx < "$tmp/raw" > "$tmp/text"
else
  sed 's/.\x08//g' "$tmp/raw" > "$tmp/text"
fi
sed 's/^ *//; s/ *$//' "$tmp/text" > "$tmp/lines"

failed=0
n=0
for name in $("$isd" --list-builtins); do
  "$isd" -e "help(\"$name\")" > "$tmp/help" || exit 99
  sed -n 's/^  example: //p' "$tmp/help" > "$tmp/examples"
  while IFS= read -r ex; do
    n=$((n + 1))
    if ! grep -qxF -- "$ex" "$tmp/lines"; then
      echo "FAIL $name: example not rendered verbatim: $ex"
      failed=$((failed + 1))
    fi
  done < "$tmp/examples"
  syn=$(head -n 1 "$tmp/help")
  if ! grep -qF -- "$syn" "$tmp/lines"; then
    echo "FAIL $name: synopsis not rendered verbatim: $syn"
    failed=$((failed + 1))
  fi
done
echo "$n examples checked in the page rendered by $how"
[ "$n" -gt 0 ] || { echo "FAIL: no examples"; exit 1; }
[ "$failed" -eq 0 ]

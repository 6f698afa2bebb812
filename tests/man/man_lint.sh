#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# man_lint.sh PAGE...: `mandoc -Tlint -W warning` must find nothing in the
# manual pages (style suggestions are not reported at that level).  Skips
# (77) when mandoc is not installed.
if ! command -v mandoc >/dev/null 2>&1; then
  echo "SKIP: mandoc is not installed"
  exit 77
fi
[ $# -gt 0 ] || { echo "usage: man_lint.sh PAGE..." >&2; exit 99; }
failed=0
for page in "$@"; do
  if [ ! -s "$page" ]; then
    echo "$page: empty or missing"
    failed=1
    continue
  fi
  if ! mandoc -Tlint -W warning "$page"; then
    failed=1
  fi
done
exit "$failed"

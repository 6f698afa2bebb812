#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# docs_sync.sh ISD TOP: the numbers README.md, examples/README.md and the
# examples' headers quote between isd:begin/isd:end markers must be exactly
# what scripts/gendocs makes by running the examples, and the claims it
# checks must hold.
set -u
isd=$1
top=$2
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
if ! sh "$top/scripts/gendocs" "$isd" "$tmp" > "$tmp/log" 2>&1; then
  cat "$tmp/log"
  echo "scripts/gendocs failed: correct the example or the document's claim, then run scripts/gendocs"
  exit 1
fi
status=0
files=$(cd "$tmp" && find . -type f ! -name log | sed 's|^\./||' | sort)
[ -n "$files" ] || { echo "scripts/gendocs wrote no document"; exit 1; }
for f in $files; do
  if ! cmp -s "$tmp/$f" "$top/$f"; then
    echo "$f is out of step with what the examples print; run scripts/gendocs:"
    diff -u "$top/$f" "$tmp/$f" | cut -c 1-200 | head -40
    status=1
  fi
done
[ $status -eq 0 ] && echo "the generated numbers of" $files "match the examples' output"
exit $status

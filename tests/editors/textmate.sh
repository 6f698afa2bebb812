#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# textmate.sh ISD TOP: check editors/textmate against the lists of ISD
# (textmate_check.py with python3; with only jq, that the JSON files are
# valid and the grammar names every builtin).  Skips (77) without either.
set -u
isd=$1
top=$2
dir=$top/editors/textmate
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
"$isd" --list-builtins > "$tmp/builtins" || exit 99
"$isd" --list-keywords > "$tmp/keywords" || exit 99
"$isd" --list-units > "$tmp/units" || exit 99
if command -v python3 > /dev/null 2>&1; then
  exec python3 "$top/tests/editors/textmate_check.py" "$dir" "$tmp/builtins" "$tmp/keywords" "$tmp/units"
fi
command -v jq > /dev/null 2>&1 || { echo "neither python3 nor jq is installed: skipped"; exit 77; }
for f in isd.tmLanguage.json package.json language-configuration.json; do
  jq empty "$dir/$f" || { echo "$f is not valid JSON"; exit 1; }
done
jq -r '.repository.builtin.match' "$dir/isd.tmLanguage.json" | sed 's/^\\b(?:\(.*\))\\b$/\1/' | tr '|' '\n' > "$tmp/have"
missing=$(grep -vxF -f "$tmp/have" "$tmp/builtins")
if [ -n "$missing" ]; then
  echo "the TextMate grammar lacks these builtins (run scripts/geneditors):" $missing
  exit 1
fi
echo "TextMate grammar: valid JSON, all $(wc -l < "$tmp/builtins") builtins"

#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# list_words.sh ISD: the lists the editor files are made from tell the truth.
# `isd --list-units`: every symbol listed is a unit, and of the listed
# symbols with one more SI prefix of isd(7) (n u µ μ m c k M G) in front,
# exactly the listed ones are units.  `isd --list-keywords`: a reserved
# word is no field name; a word that is a keyword only after a range is
# one, and follows a range's bounds.
set -u
isd=$1
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
"$isd" --list-units > "$tmp/units" || exit 99
"$isd" --list-keywords > "$tmp/keywords" || exit 99
[ -s "$tmp/units" ] && [ -s "$tmp/keywords" ] || { echo "empty list"; exit 1; }
status=0

# candidates: the listed symbols, then every prefix before every one of them
{
  cat "$tmp/units"
  for p in n u µ μ m c k M G; do sed "s/^/$p/" "$tmp/units"; done
} | sort -u > "$tmp/cand"
sed 's/^/1 /' "$tmp/cand" | "$isd" --interactive > /dev/null 2> "$tmp/err"
# a candidate is rejected when its line has an error (unknown unit; '%'
# takes no prefix, so "k%" is the unit k and a stray '%')
sed -n 's/^<stdin>:\([0-9]*\):[0-9]*: error: .*/\1/p' "$tmp/err" > "$tmp/badlines"
awk 'NR == FNR { bad[$1] = 1; next } !(FNR in bad)' "$tmp/badlines" "$tmp/cand" | sort > "$tmp/accepted"
sort "$tmp/units" > "$tmp/listed"
if ! cmp -s "$tmp/listed" "$tmp/accepted"; then
  echo "isd --list-units differs from the symbols isd accepts (- listed only, + accepted only):"
  diff "$tmp/listed" "$tmp/accepted" | grep '^[<>]' | sed 's/^</-/; s/^>/+/' | head -20
  status=1
fi

# keywords: a reserved word is no field name; a range word is one, and
# ends a range's bounds
tab=$(printf '\t')
while IFS="$tab" read -r k ctx; do
  if printf '{%s: 1}.%s\n' "$k" "$k" | "$isd" - > /dev/null 2>&1; then
    [ -n "$ctx" ] || { echo "{$k: 1}.$k runs, but $k is listed as a reserved word"; status=1; }
  else
    [ -z "$ctx" ] || { echo "{$k: 1}.$k fails, but $k is listed as a keyword only after a range"; status=1; }
  fi
  if [ -n "$ctx" ] && ! printf 'len(0 .. 1 %s 2)\n' "$k" | "$isd" - > /dev/null 2>&1; then
    echo "0 .. 1 $k 2 fails, but $k is listed as a keyword after a range"
    status=1
  fi
done < "$tmp/keywords"
[ $status -eq 0 ] && echo "$(wc -l < "$tmp/units") unit symbols and $(wc -l < "$tmp/keywords") keywords listed truly"
exit $status

#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# help_listing.sh ISD: help() lists every builtin exactly once, under one
# heading per topic, the headings in the order of its Topics list, and the
# topic titles in one column.
set -u
isd=$1
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
"$isd" -e 'help()' > "$tmp/help" || exit 99
"$isd" --list-builtins | sort > "$tmp/names" || exit 99
failed=0

# the topics: "  name  title" lines between "Topics:" and the blank line
awk '/^Topics:/ { on = 1; next } on && /^$/ { exit } on' "$tmp/help" > "$tmp/topics"
[ -s "$tmp/topics" ] || { echo "FAIL: no Topics list"; exit 1; }
# the column where each title starts (after the name and at least 2 spaces)
cols=$(awk '{ match($0, /^  [^ ]+ +/); print RLENGTH }' "$tmp/topics" | sort -u)
if [ "$(printf '%s\n' "$cols" | wc -l)" -ne 1 ]; then
  echo "FAIL: topic titles start in different columns:"
  cat "$tmp/topics"
  failed=1
fi
if awk '{ match($0, /^  [^ ]+ +/); if (substr($0, RLENGTH - 1, 2) != "  ") exit 1 }' "$tmp/topics"; then :; else
  echo "FAIL: a topic name runs into its title:"
  cat "$tmp/topics"
  failed=1
fi

# the headings: each once, in the order of the Topics list
sed -n 's/^Builtins (\(.*\)):$/\1/p' "$tmp/help" > "$tmp/headings"
if [ "$(sort "$tmp/headings" | uniq -d)" != "" ]; then
  echo "FAIL: topics listed twice: $(sort "$tmp/headings" | uniq -d | tr '\n' ' ')"
  failed=1
fi
awk '{ print $1 }' "$tmp/topics" > "$tmp/order"
if ! awk 'NR == FNR { rank[$1] = NR; next }
          { if (!($1 in rank)) { print "FAIL: heading " $1 " is no topic"; exit 1 }
            if (rank[$1] < last) { print "FAIL: heading " $1 " out of the topics order"; exit 1 }
            last = rank[$1] }' "$tmp/order" "$tmp/headings"; then
  failed=1
fi

# the builtins: every one exactly once
awk '/^Builtins \(/ { on = 1; next } on { for (i = 1; i <= NF; ++i) print $i }' "$tmp/help" |
  sort > "$tmp/listed"
if ! cmp -s "$tmp/names" "$tmp/listed"; then
  echo "FAIL: help() does not list each builtin once (- missing, + extra):"
  diff "$tmp/names" "$tmp/listed"
  failed=1
fi
[ "$failed" -eq 0 ] && echo "help() lists $(wc -l < "$tmp/names") builtins under $(wc -l < "$tmp/headings") topics"
exit "$failed"

#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# man_coverage.sh ISD ISD.7: every builtin that `isd --list-builtins` names
# (one per line) must have an entry in isd(7) -- a `.B name`, `.SS name`
# line (optionally followed by its arguments, `name(...)`) or `\fBname\fR`
# -- and `isd -e 'help("name")'` must exit 0 with some output.  Fails with
# the list of names missing either.
if [ $# -ne 2 ]; then
  echo "usage: man_coverage.sh ISD ISD.7" >&2
  exit 99
fi
isd=$1
page=$2
LC_ALL=C
export LC_ALL
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

if ! "$isd" --list-builtins >"$tmp/builtins" 2>"$tmp/err"; then
  echo "isd --list-builtins failed:"
  cat "$tmp/err"
  exit 1
fi
if [ ! -s "$tmp/builtins" ]; then
  echo "isd --list-builtins printed no names"
  exit 1
fi

# Names documented in the page: the first word of .B/.SS lines and the
# text of \fB...\fR (or \fP) runs, each cut at '(' and without quotes.
awk '
  function add(w) {
    gsub(/"/, "", w)
    sub(/\(.*/, "", w)
    gsub(/\\&/, "", w)
    if (w != "") print w
  }
  /^\.(B|SS)[ \t]/ { add($2) }
  {
    line = $0
    while ((i = index(line, "\\fB")) > 0) {
      line = substr(line, i + 3)
      j = index(line, "\\f")
      add(j > 0 ? substr(line, 1, j - 1) : line)
    }
  }' "$page" | sort -u >"$tmp/documented"

undocumented=
nohelp=
while IFS= read -r name; do
  [ -n "$name" ] || continue
  if ! grep -Fqx -- "$name" "$tmp/documented"; then
    undocumented="$undocumented $name"
  fi
  if ! "$isd" -e "help(\"$name\")" >"$tmp/help" 2>&1 || [ ! -s "$tmp/help" ]; then
    nohelp="$nohelp $name"
  fi
done <"$tmp/builtins"

status=0
if [ -n "$undocumented" ]; then
  echo "builtins without an entry in $(basename "$page"):$undocumented"
  status=1
fi
if [ -n "$nohelp" ]; then
  echo "builtins whose help(\"name\") fails or prints nothing:$nohelp"
  status=1
fi
[ "$status" -eq 0 ] && echo "$(wc -l <"$tmp/builtins") builtins documented and with help"
exit "$status"

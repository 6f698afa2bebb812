#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# vim_syntax.sh ISD TOP: load editors/vim into `vim -es` and check that the
# syntax file gives every builtin, keyword and unit symbol of ISD its group,
# and comments, strings, escapes, numbers, units and operators theirs; that
# ftdetect recognises *.isd and the #!/usr/bin/env isd line; and that the
# ftplugin sets the comment string.  Skips (77) without vim.
set -u
isd=$1
top=$2
command -v vim > /dev/null 2>&1 || { echo "vim is not installed: skipped"; exit 77; }
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT

buf=$tmp/all.isd
exp=$tmp/expect
: > "$buf"
: > "$exp"
n=0
# add TEXT [COL GROUP]...: a line of the buffer and what is expected on it
add() {
  n=$((n + 1))
  printf '%s\n' "$1" >> "$buf"
  shift
  while [ $# -ge 2 ]; do
    printf '%s %s %s\n' "$n" "$1" "$2" >> "$exp"
    shift 2
  done
}

add '#!/usr/bin/env isd' 1 isdComment
add '# a comment with TODO' 1 isdComment 18 isdTodo
"$isd" --list-builtins > "$tmp/builtins" || exit 99
"$isd" --list-keywords > "$tmp/keywords" || exit 99
"$isd" --list-units > "$tmp/units" || exit 99
while read -r b; do add "$b(x)" 1 isdBuiltin; done < "$tmp/builtins"
while IFS="$(printf '\t')" read -r k ctx; do
  if [ -n "$ctx" ]; then
    # a keyword after a range only: a name elsewhere
    add "r = 0 .. 1 $k 2" 12 isdRangeKeyword
    add "$k = 3" 1 "$(grep -qxF "$k" "$tmp/builtins" && echo isdBuiltin || echo -)"
    add "1 $k" 1 isdNumber 3 "$(grep -qxF "$k" "$tmp/builtins" && echo isdBuiltin || echo -)"
  else
    add "$k" 1 isdKeyword
    # a keyword right after a number is not its unit
    add "1 $k" 1 isdNumber 3 isdKeyword
  fi
done < "$tmp/keywords"
# every unit symbol, after a space and right after the number
while read -r u; do
  col=$(( $(printf '1 %s + 2' "$u" | wc -c) + 1 ))
  add "1 $u + 2$u" 1 isdNumber 3 isdUnitName "$col" isdUnitName
done < "$tmp/units"
add '19 kN/m' 1 isdNumber 4 isdUnitName 6 isdUnitOp 7 isdUnitName
add '0.897 kN*s/m + 2436 kg*m^2' 7 isdUnitName 9 isdUnitOp 10 isdUnitName 11 isdUnitOp \
  12 isdUnitName 14 isdOperator 16 isdNumber 21 isdUnitName 24 isdUnitName 25 isdUnitOp 26 isdUnitOp
add '45 % + 3	deg' 4 isdUnitName 6 isdOperator 10 isdUnitName
add '19 kN / m' 4 isdUnitName 7 isdOperator 9 -
add '3 furlong' 3 isdUnitUnknown
add '3 kN*furlong' 3 isdUnitName 6 isdUnitUnknown
add '2e + 1e5 + 1.5E-3 + .5' 1 isdNumber 2 isdUnitUnknown 4 isdOperator 6 isdNumber 8 isdNumber \
  12 isdNumber 17 isdNumber 21 isdNumber 22 isdNumber
add 'x = 1..2' 5 isdNumber 6 isdOperator 7 isdOperator 8 isdNumber
add 'x1 = a.b' 1 - 2 - 7 isdOperator
add 'k in kN/m' 3 isdKeyword 6 isdUnitName 8 isdUnitOp
add 'f = (b) -> b >= 2 and b != 3' 9 isdArrow 14 isdOperator 19 isdKeyword 25 isdOperator
add 'fn strut(b, k2) = b' 1 isdKeyword 4 isdFunctionName 10 -
add 's = "a\"b\\c\n\t" + "\q" # c' 5 isdString 7 isdEscape 10 isdEscape 13 isdEscape \
  15 isdEscape 17 isdString 22 isdBadEscape 26 isdComment
add 'u = "no # comment"' 10 isdString
add 'step(1 cm) + 0 .. 1 step 0.1' 1 isdBuiltin 8 isdUnitName 21 isdRangeKeyword
add 'points = 200' 1 -
add 'sweep(f, x = 0 .. 10 points 5)' 1 isdBuiltin 22 isdRangeKeyword
add 'y = 1 \' 7 isdContinuation

res=$tmp/result
vim -es -N -u NONE -i NONE -n --cmd 'set encoding=utf-8' \
  --cmd "set runtimepath^=$top/editors/vim" \
  --cmd "let g:isd_expect = '$exp' | let g:isd_result = '$res'" \
  --cmd 'filetype plugin on' --cmd 'syntax on' -c "source $top/tests/editors/vim_check.vim" \
  "$buf" < /dev/null > /dev/null 2>&1
if [ ! -s "$res" ]; then
  echo "vim wrote no results"
  exit 1
fi
status=0
[ "$(sed -n 1p "$res")" = "filetype isd" ] || { echo "*.isd: $(sed -n 1p "$res"), want filetype isd"; status=1; }
[ "$(sed -n 2p "$res")" = "commentstring # %s" ] || { echo "ftplugin: $(sed -n 2p "$res"), want commentstring # %s"; status=1; }
[ "$(sed -n 3p "$res")" = "error " ] || { echo "loading editors/vim: $(sed -n 3p "$res")"; status=1; }
checked=$(awk 'NR > 3' "$res" | wc -l)
[ "$checked" -eq "$(wc -l < "$exp")" ] || { echo "vim checked $checked of $(wc -l < "$exp") places"; status=1; }
awk 'NR > 3 && $3 != $4' "$res" > "$tmp/bad"
if [ -s "$tmp/bad" ]; then
  status=1
  echo "editors/vim/syntax/isd.vim highlights these places wrongly (run scripts/geneditors if a list is stale):"
  while read -r l c want got; do
    printf '  line %s col %s: %s: want %s, got %s\n' "$l" "$c" "$(sed -n "${l}p" "$buf")" "$want" "$got"
  done < "$tmp/bad" | head -40
fi

# A script without the .isd suffix is recognised by its first line.
printf '#!/usr/bin/env isd\nx = 1 kg\n' > "$tmp/script"
vim -es -N -u NONE -i NONE -n --cmd "set runtimepath^=$top/editors/vim" --cmd 'filetype on' \
  -c "call writefile([&filetype], '$tmp/ft')" -c 'qall!' "$tmp/script" < /dev/null > /dev/null 2>&1
[ "$(cat "$tmp/ft" 2>/dev/null)" = isd ] || { echo "#!/usr/bin/env isd: filetype '$(cat "$tmp/ft" 2>/dev/null)', want isd"; status=1; }
[ $status -eq 0 ] && echo "vim: $checked places highlighted as expected, ftdetect and ftplugin work"
exit $status

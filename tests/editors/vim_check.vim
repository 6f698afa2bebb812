" SPDX-License-Identifier: GPL-3.0-or-later
" Run by vim_syntax.sh: for each line "LINE COL GROUP" of g:isd_expect, the
" syntax group at that place of the current buffer; the results, one
" "LINE COL WANT GOT" per line, go to g:isd_result, after the filetype and
" the commentstring the ftdetect and ftplugin files gave the buffer and the
" last error message, if loading them gave one.
let s:out = ['filetype ' . &filetype, 'commentstring ' . &commentstring, 'error ' . v:errmsg]
for s:e in readfile(g:isd_expect)
  let [s:line, s:col, s:want] = split(s:e)
  let s:got = synIDattr(synID(str2nr(s:line), str2nr(s:col), 1), 'name')
  call add(s:out, join([s:line, s:col, s:want, s:got == '' ? '-' : s:got]))
endfor
call writefile(s:out, g:isd_result)
qall!

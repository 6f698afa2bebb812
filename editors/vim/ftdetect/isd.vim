" isd scripts: *.isd, and any file whose first line runs isd
" (#!/usr/bin/env isd, #!/usr/local/bin/isd, ...).
" SPDX-License-Identifier: GPL-3.0-or-later
autocmd BufRead,BufNewFile *.isd setfiletype isd
autocmd BufRead,BufNewFile * if getline(1) =~# '^#!.*[/ ]isd\%(\s\|$\)' | setfiletype isd | endif

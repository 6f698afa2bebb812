libisd_src += files('arena.c', 'diag.c', 'printable.c', 'ranks.c', 'status.c', 'textbuf.c', 'units.c')

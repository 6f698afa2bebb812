libisd_src += files('arena.c', 'diag.c', 'printable.c', 'ranks.c', 'status.c', 'suggest.c', 'textbuf.c',
  'units.c')

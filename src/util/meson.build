libisd_src += files('arena.c', 'diag.c', 'ranks.c', 'status.c')

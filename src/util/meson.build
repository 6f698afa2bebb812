libisd_src += files('arena.c', 'diag.c', 'status.c')

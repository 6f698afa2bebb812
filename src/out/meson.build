libisd_src += files(
  'atomic_file.c',
  'numfmt.c',
  'table.c',
)

libisd_src += files(
  'numfmt.c',
  'table.c',
)

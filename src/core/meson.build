libisd_src += files(
  'units.c',
)

libisd_src += files(
  'network.c',
  'poly.c',
  'quarter.c',
  'units.c',
)

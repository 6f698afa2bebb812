libisd_src += files(
  'half.c',
  'network.c',
  'poly.c',
  'quarter.c',
  'road.c',
  'road_csv.c',
  'simmodel.c',
  'units.c',
)

libisd_src += files(
  'airspring.c',
  'full.c',
  'half.c',
  'network.c',
  'poly.c',
  'quarter.c',
  'road.c',
  'road_csv.c',
  'road_tracks.c',
  'simmodel.c',
  'units.c',
  'vehicle.c',
)

libisd_src += files(
  'atomic_file.c',
  'gnuplot.c',
  'numfmt.c',
  'plot.c',
  'table.c',
  'termplot.c',
)

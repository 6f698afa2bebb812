libisd_src += files(
  'atomic_file.c',
  'gp_text.c',
  'gnuplot.c',
  'numfmt.c',
  'plot.c',
  'table.c',
  'termplot.c',
)

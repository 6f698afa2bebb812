libisd_src += files(
  'freq.c',
  'h2.c',
  'interrupt.c',
  'linalg.c',
  'modes.c',
  'optim_nlopt.c',
  'progress.c',
  'weighting.c',
)

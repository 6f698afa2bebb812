libisd_src += files(
  'freq.c',
  'h2.c',
  'interrupt.c',
  'linalg.c',
  'matfun.c',
  'modes.c',
  'optim_nlopt.c',
  'progress.c',
  'run.c',
  'sim_cvode.c',
  'sim_exact.c',
  'weighting.c',
)

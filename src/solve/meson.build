# Numerics that know nothing about vehicles: polynomials, dense linear
# algebra, matrix functions, H2 norms, weighting filters, the linear model
# form, the simulation engine, optimisation.  No model header here
# (tests/layering.sh).
libisd_src += files(
  'cvode_glue.c',
  'freqgrid.c',
  'h2.c',
  'interrupt.c',
  'linalg.c',
  'matfun.c',
  'modes_table.c',
  'optim_nlopt.c',
  'poly.c',
  'progress.c',
  'run.c',
  'sim_cvode.c',
  'sim_exact.c',
  'sim_sines.c',
  'simmodel.c',
  'weighting.c',
)

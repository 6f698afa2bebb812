subdir('tools')
subdir('unit')
subdir('golden')
subdir('repl')
subdir('fuzz')
subdir('man')
subdir('memory')

# No function in src/ longer than 120 lines (scripts/funclen).
# FUNCLEN_SKIP: files still being split; drop these -x pairs once they are.
test('funclen', find_program('sh'),
  args : [files('../scripts/funclen'),
          '-x', 'src/core/half.c', '-x', 'src/core/full.c', '-x', 'src/core/vehicle.c'],
  suite : 'style')

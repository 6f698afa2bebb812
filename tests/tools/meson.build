# Test tools.  numdiff compares golden output: numbers to a tolerance, text
# exactly (see numdiff.c); its own test feeds it crafted files.
numdiff_exe = executable('numdiff', 'numdiff.c', dependencies : [m_dep])
test('numdiff', find_program('sh'),
  args : [files('test_numdiff.sh'), numdiff_exe],
  protocol : 'tap', suite : 'tools')
# peak_rss prints a command's peak memory (the memory test, bench/).
peak_rss_exe = executable('peak_rss', 'peak_rss.c')

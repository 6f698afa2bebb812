# Manual pages: lint both (skips without mandoc); every builtin must be in
# isd(7) and answer help("name").
man_pages = files('../../man/isd.1', '../../man/isd.7')
test('man_lint', find_program('sh'),
  args : [files('man_lint.sh'), man_pages],
  suite : 'man')
test('man_coverage', find_program('sh'),
  args : [files('man_coverage.sh'), isd_exe, files('../../man/isd.7')],
  suite : 'man')
test('man_sync', find_program('sh'),
  args : [files('man_sync.sh'), isd_exe, files('../../man/isd.7')],
  suite : 'man')
test('help_examples', find_program('sh'),
  args : [files('help_examples.sh'), isd_exe],
  suite : 'man', timeout : 120)
test('help_listing', find_program('sh'),
  args : [files('help_listing.sh'), isd_exe],
  suite : 'man')
test('man_render', find_program('sh'),
  args : [files('man_render.sh'), isd_exe, files('../../man/isd.7')],
  suite : 'man', timeout : 120)
test('help_options', find_program('sh'),
  args : [files('help_options.sh'), isd_exe],
  suite : 'man', timeout : 120)

# The documents' numbers against the examples' output (scripts/gendocs).
test('docs_sync', find_program('sh'),
  args : [files('docs_sync.sh'), isd_exe, meson.project_source_root()],
  suite : 'docs', timeout : 120)

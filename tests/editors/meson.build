# Editor syntax files (editors/): in step with the builtins, keywords and
# units of isd, and highlighting them in vim (skips without vim) and in the
# TextMate grammar (skips without python3 or jq).
editors_top = meson.project_source_root()
test('editors_sync', find_program('sh'),
  args : [files('editors_sync.sh'), isd_exe, editors_top],
  suite : 'editors')
test('editors_vim', find_program('sh'),
  args : [files('vim_syntax.sh'), isd_exe, editors_top],
  suite : 'editors', timeout : 60)
test('editors_textmate', find_program('sh'),
  args : [files('textmate.sh'), isd_exe, editors_top],
  suite : 'editors')
test('editors_lists', find_program('sh'),
  args : [files('list_words.sh'), isd_exe],
  suite : 'editors', timeout : 60)

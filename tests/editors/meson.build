# The word lists the editor syntax files are made from (editors/).
test('editors_lists', find_program('sh'),
  args : [files('list_words.sh'), isd_exe],
  suite : 'editors', timeout : 60)

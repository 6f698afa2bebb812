# Memory of long scripts.  Not under sanitizers: ASan keeps freed memory in
# quarantine, so peak RSS says nothing there.
if get_option('b_sanitize') == 'none'
  test('script_memory', find_program('sh'),
    args : [files('script_memory.sh'), peak_rss_exe, isd_exe],
    suite : 'memory', timeout : 120)
endif

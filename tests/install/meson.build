# meson install into a scratch folder, then the installed isd runs tour().
meson_prog = find_program('meson', required : false)
if meson_prog.found()
  test('install', find_program('sh'),
    args : [files('install.sh'), meson_prog.full_path(), meson.project_build_root(),
            meson.project_source_root(), get_option('prefix'), get_option('bindir'),
            get_option('datadir'), get_option('mandir'), numdiff_exe],
    protocol : 'tap', suite : 'install', timeout : 120)
endif

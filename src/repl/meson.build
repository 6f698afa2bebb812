repl_src += files(
  'complete.c',
  'history.c',
  'line_plain.c',
  'line_readline.c',
  'pager.c',
  'repl.c',
)
# ISD_VERSION for --version and the banner, from project().
repl_version = configuration_data()
repl_version.set_quoted('ISD_VERSION', meson.project_version())
repl_src += configure_file(output : 'version.h', configuration : repl_version)

lang_src += files(
  'builtins.c',
  'builtins_list.c',
  'builtins_math.c',
  'env.c',
  'eval.c',
  'help.c',
  'lexer.c',
  'parser.c',
  'print.c',
  'session.c',
  'value.c',
)

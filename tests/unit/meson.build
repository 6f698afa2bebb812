# One TAP executable per library module: tests/unit/test_<module>.c.
unit_tests = [
  'units',
  'optim',
  'poly',
  'network',
  'quarter',
  'h2',
  'assembly',
  'road',
  'sim',
  'half',
  'airspring',
  'plot',
  'full',
  'vehicle',
  'layouts',
  'stability',
]
foreach name : unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [libisd_dep])
  test(name, exe, protocol : 'tap', suite : 'unit')
endforeach

# Tests of the language (lexer, parser, evaluator) link the language library.
lang_unit_tests = [
  'lang',
]
foreach name : lang_unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [liblang_dep])
  test(name, exe, protocol : 'tap', suite : 'unit')
endforeach

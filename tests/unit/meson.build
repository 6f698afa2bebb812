# One TAP executable per library module: tests/unit/test_<module>.c.
unit_tests = [
  'units',
]
foreach name : unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [libisd_dep])
  test(name, exe, protocol : 'tap', suite : 'unit')
endforeach

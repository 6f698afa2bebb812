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
  'road_csv',
  'sim',
  'iso2631',
  'half',
  'airspring',
  'airspring_limits',
  'inerter_device',
  'mechatronic',
  'sim_device',
  'plot',
  'full',
  'vehicle',
  'vehicle_ls',
  'layouts',
  'bridge',
  'atomic_file',
  'stability',
  'lti',
  'positive_real',
  'linalg',
  'diag',
  'suggest',
  'printable',
]
foreach name : unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [libisd_dep])
  test(name, exe, protocol : 'tap', suite : 'unit')
endforeach

# The peak gain over 10,000 random cars (a few seconds; room for a busy
# machine).
test('hinf', executable('test_hinf', 'test_hinf.c', dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 120)

# synthesize() on the catalogue: every layout of at most 4 elements and every
# 19th of at most 5 (ISD_SYNTH_CATALOGUE=5: all 551, three value sets).
test('synthesis', executable('test_synthesis', 'test_synthesis.c', dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 300)

# synthesize() against published statements (Jiang & Smith 2011 on regular
# biquadratics, Chen & Smith 2009 on one damper and one inerter); a larger
# sample with ISD_SYNTH_PUBLISHED=N.
test('synthesis_published', executable('test_synthesis_published',
  'test_synthesis_published.c', dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 300)

# The rigid-body assembler against frozen copies of the assemblers it
# replaced (ref_*.c).
test('body', executable('test_body', 'test_body.c', 'ref_half.c', 'ref_full.c',
  'ref_vehicle.c', dependencies : [libisd_dep]), protocol : 'tap', suite : 'unit')

# The quarter car's frequency evaluation against a frozen copy of the code
# it replaced (ref_quarter_freq.c).
test('quarter_freq', executable('test_quarter_freq', 'test_quarter_freq.c',
  'ref_quarter_freq.c', dependencies : [libisd_dep]), protocol : 'tap', suite : 'unit')

# One BLAS thread: stand-in setters exported by the test itself.
test('blas_threads', executable('test_blas_threads', 'test_blas_threads.c',
  dependencies : [libisd_dep], export_dynamic : true), protocol : 'tap', suite : 'unit')

# Values shared by threads (also in the suite the ThreadSanitizer build runs).
test_threads_exe = executable('test_threads', 'test_threads.c',
  dependencies : [libisd_dep])
test('threads', test_threads_exe, protocol : 'tap', suite : ['unit', 'threads'])

# Tests of the language (lexer, parser, evaluator) link the language library.
lang_unit_tests = [
  'lang',
  'defined',
  'fields',
  'builtin_calls',
  'resolve',
  'fold',
  'globals',
  'note_log',
  'options',
  'explore_memo',
  'explore_seeds',
  'explore_run',
]
foreach name : lang_unit_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [liblang_dep])
  test(name, exe, protocol : 'tap', suite : 'unit')
endforeach
# Value blocks kept per thread, one made on a thread and freed on another
# (also in the suite the ThreadSanitizer build runs).
test('value_pool', executable('test_value_pool', 'test_value_pool.c',
  dependencies : [liblang_dep]), protocol : 'tap', suite : ['unit', 'threads'])
# Every pair of members of every family of the 551 layouts of at most five
# elements realises the other's draws (some twenty seconds).
test('explore_family', executable('test_explore_family', 'test_explore_family.c',
  dependencies : [liblang_dep]), protocol : 'tap', suite : 'unit', timeout : 300)
# Rewrites of layouts into their families: the canonical form, the ladder
# lemma on networks, and every rewrite of the 551 layouts of at most five
# elements against the exact decision.
test('family_rewrite', executable('test_family_rewrite', 'test_family_rewrite.c',
  dependencies : [liblang_dep]), protocol : 'tap', suite : 'unit', timeout : 300)
# families() against Wang & Chen's 22 series-parallel configurations of
# bicubic admittances with five elements.
test('families_published', executable('test_families_published', 'test_families_published.c',
  dependencies : [liblang_dep]), protocol : 'tap', suite : 'unit', timeout : 300)
# Scripts of 100,000 statements and 20,000-deep expressions: a minute under
# the sanitizers.
test('deep', executable('test_deep', 'test_deep.c', dependencies : [liblang_dep]),
  protocol : 'tap', suite : 'unit', timeout : 300)

# The bound over positive-real admittances against every layout of at most
# four elements, each optimised, and the degree-4 valley (some forty seconds).
test('best_admittance',
  executable('test_best_admittance', 'test_best_admittance.c', dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 300)

# The piecewise CVODE driver of the nonlinear models, a private header of
# libisd (src/solve/cvode_piecewise.h), on models with known solutions.
test('cvode_piecewise', executable('test_cvode_piecewise', 'test_cvode_piecewise.c',
  include_directories : libisd_inc, dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit')

# A bridge's series-parallel forms by the delta-wye transform, a private
# header of libisd (src/core/bridge_wye.h), and the exact decision of a
# bridge through them.
test('bridge_wye', executable('test_bridge_wye', 'test_bridge_wye.c',
  include_directories : libisd_inc, dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 120)

# The box decision of the coefficient equations (src/core/synthesis_box.h,
# a private header of libisd) on every layout of at most five elements.
test('synthesis_box', executable('test_synthesis_box', 'test_synthesis_box.c',
  include_directories : libisd_inc, dependencies : [libisd_dep]),
  protocol : 'tap', suite : 'unit', timeout : 120)

# synthesize() on the 81 five-element bridge classes and one six-element
# bridge network (about 20 s).
test('synthesis_bridge', executable('test_synthesis_bridge', 'test_synthesis_bridge.c',
  dependencies : [libisd_dep]), protocol : 'tap', suite : 'unit', timeout : 300)

# Golden tests: one test() per case, through run_golden.sh (see its header
# for the files of a case).  Add a case by adding its name to its area's
# list; a name is looked up as <area>/<name>.isd, or <area>/<name>.in in the
# 'repl' area (a name with an extension is used as written).
golden_cases = {
  'lang' : [
    'angle_notes',
    'angle_notes_repl.in',
    'arith',
    'call_shapes.in',
    'csv',
    'digits',
    'frames.in',
    'functions',
    'help_overview',
    'lists_ranges',
    'table_rows',
    'table_counts',
    'table_counts_csv',
    'loops',
    'loops_errors.in',
    'math',
    'number',
    'bad_number.in',
    'bad_number_control',
    'bad_control_echo',
    'numbers_units',
    'printed_units',
    'records',
    'remainder.in',
    'scopes',
    'fold',
    'fold_notes',
    'fold_repl.in',
    'script_args',
    'script_args_none',
    'shebang',
    'slices.in',
    'strings_bools',
    'units_customary',
    'undefined.in',
    'updates.in',
  ],
  'air' : [
    'air',
    'bad_air_charge',
    'bad_air_exact',
    'bad_air_volume',
    'air_limits',
    'bad_air_stop',
  ],
  'inerter' : [
    'real_inerter',
    'bad_inerter.in',
    'device_strut',
    'bad_device_strut.in',
    'mechatronic',
    'bad_mechatronic.in',
  ],
  'errors' : [
    'backslash_at_end',
    'bad_keyword',
    'did_you_mean.in',
    'dim_in_function',
    'foreign_forms.in',
    'lexical_each_statement',
    'nested_too_deeply',
    'number_too_large',
    'messages.in',
    'units_hints.in',
    'stops_at_first',
    'syntax_nothing_runs',
    'unclosed',
    'unknown_unit',
  ],
  'models' : [
    'compare_cars',
    'bad_car',
    'bad_full',
    'corners.in',
    'bad_vehicle_paper',
    'bad_vehicle_zs_at',
    'bad_negative',
    'bad_response',
    'bad_series',
    'bad_spring',
    'bad_weighting',
    'bad_huge_damper',
    'bad_huge_mass',
    'bad_unresolvable',
    'full',
    'networks',
    'positive_real',
    'bad_positive_real',
    'synthesize',
    'bad_synthesize.in',
    'quarter',
    'stability',
    'vehicle',
    'vehicle_zs_at',
    'phase_quarter',
    'phase_half',
    'phase_full',
    'phase_vehicle',
    'every_model',
    'bad_analyses.in',
    'response_outputs',
    'hinf',
    'locus',
    'zero_response',
    'weak_response',
    'admittance_strut',
    'bad_admittance_strut.in',
    'bridge_strut',
    'bad_bridge.in',
  ],
  'optim' : [
    'bad_bounds',
    'bad_best_admittance.in',
    'best_admittance',
    'bad_explore',
    'bad_explore_limit',
    'bad_explore_limit_dim',
    'bad_explore_budget',
    'bad_explore_nolayouts',
    'bad_families',
    'bad_explore_checkpoint',
    'bad_explore_checkpoint_empty',
    'bad_method',
    'bad_objective',
    'bad_sweep',
    'bad_sweep_field',
    'bounds',
    'constraint_inf',
    'explore',
    'explore_bridges',
    'explore_method',
    'explore_undamped',
    'explore_lossless',
    'explore_budget',
    'explore_confirm',
    'explore_seeded',
    'explore_catalogue',
    'explore_degree',
    'families',
    'families4',
    'families5',
    'families6',
    'minimize',
    'minimize_slsqp',
    'quarter_inerter',
    'sweep',
    'pareto',
    'montecarlo',
    'montecarlo_inf',
    'worst',
    'bad_robust.in',
    'layouts_max',
    'bad_layouts_max.in',
  ],
  'time' : [
    'bad_frequency',
    'bad_missing_profile',
    'bad_output',
    'bad_profile',
    'bad_profile_unit',
    'profile_units',
    'bad_speed',
    'compare_zero',
    'bad_compare_measures',
    'bad_iso2631',
    'bad_iso2631_zero',
    'bad_sim_weighting',
    'iso2631_bump',
    'iso2631_compare',
    'iso2631_models',
    'iso2631_sine',
    'iso2631_with_model',
    'rms_window',
    'roads',
    'simulate',
    'sim_method',
    'sim_options.in',
  ],
  'output' : [
    'bad_plot_column',
    'bad_plot_ext',
    'bad_plot_path',
    'plot',
    'show',
  ],
  # lessons: the default check and its hints, ask() in a script,
  # --check-lesson, and a lesson walked at the prompt (walk_lesson.isd)
  'lesson' : [
    'ask_args',
    'ask_script',
    'ask_script_fail',
    'check_broken',
    'check_no_step',
    'check_no_title',
    'check_stops',
    'compare',
    'lesson_errors.in',
    'lesson_script',
    'walk.in',
  ],
  'repl' : [
    'backslash',
    'caveats',
    'errors',
    'redefine',
    'session',
    'workspace',
  ],
}

# examples/<name>.isd, expected output in tests/golden/examples/<name>.out.
example_cases = [
  'aisd',
  'aisd_optimise',
  'aisd_quarter',
  'best_strut',
  'comfort',
  'explore',
  'full_vehicle_isd',
  'half_car',
  'layouts',
  'networks',
  'layouts_optimal',
  'real_inerter',
  'speed_sweep',
  'step_response',
  'tour',
]

run_golden = files('run_golden.sh')
sh = find_program('sh')

foreach area, names : golden_cases
  foreach name : names
    if name.contains('.')
      file = name
    else
      file = name + (area == 'repl' ? '.in' : '.isd')
    endif
    test(area + '/' + name.split('.')[0], sh,
      args : [run_golden, isd_exe, numdiff_exe, files(area / file)],
      # families5, families6 and explore_bridges: some four, fifteen and
      # seven seconds of processor time, which a loaded machine (or the
      # sanitizers) stretch past the default 30 s
      suite : 'golden',
      timeout : name in ['families5', 'families6', 'explore_bridges'] ? 180 : 30)
  endforeach
endforeach

foreach name : example_cases
  test('examples/' + name, sh,
    args : [run_golden, isd_exe, numdiff_exe,
            files('../../examples' / name + '.isd'),
            meson.current_source_dir() / 'examples'],
    # best_strut: about 20 s plain, over a minute under the sanitizers
    suite : 'golden', timeout : name == 'best_strut' ? 300 : 120)
endforeach

# An example run with a bad argument stops with a clear message, before any
# work: the expected files in examples/bad_<what>/, named after the example.
foreach bad : [['best_strut', 'budget_word'], ['best_strut', 'budget_range']]
  test('examples/bad_' + bad[0] + '_' + bad[1], sh,
    args : [run_golden, isd_exe, numdiff_exe, files('../../examples' / bad[0] + '.isd'),
            meson.current_source_dir() / 'examples' / 'bad_' + bad[1]],
    suite : 'golden')
endforeach

# A parallel sweep gives the serial sweep's table, bit for bit.
test('sweep_threads', sh,
  args : [files('sweep_threads.sh'), isd_exe, files('../../examples/layouts_optimal.isd')],
  suite : ['golden', 'threads'], timeout : 120)

# pareto() and montecarlo() give the same front and samples with one
# thread and with two.
foreach name : ['pareto', 'montecarlo']
  test('threads/' + name + '_serial', sh,
    args : [files('sweep_threads.sh'), isd_exe, files('optim' / name + '.isd'), '2'],
    suite : ['golden', 'threads'], timeout : 120)
endforeach

# explore() gives the serial ranking with threads and across MPI ranks.
test('explore_ranks', sh,
  args : [files('explore_ranks.sh'), isd_exe, files('../../examples/explore.isd')] +
         (mpi_dep.found() ? [mpirun.full_path()] : []),
  suite : ['golden', 'threads'], timeout : 180)
# explore(checkpoint = F): an interrupted run resumes to the same table;
# a checkpoint of other arguments is an error.
test('explore_checkpoint', sh,
  args : [files('explore_checkpoint.sh'), isd_exe],
  suite : ['golden'], timeout : 120)
# ... and over the catalogue of at most four elements, the ranks taking
# layouts from rank 0 as they finish.
test('explore_ranks_catalogue', sh,
  args : [files('explore_ranks.sh'), isd_exe, files('optim/explore_catalogue.isd')] +
         (mpi_dep.found() ? [mpirun.full_path()] : []),
  suite : ['golden', 'threads'], timeout : 180)

# Threaded sweeps that share every kind of value and print: golden cases
# run with 8 threads, and (those that succeed) compared byte for byte with
# a serial run.  The suite 'threads' is what the ThreadSanitizer build of
# scripts/test runs.
foreach name : ['shared', 'roads', 'print_order', 'warnings', 'scopes', 'frames', 'notes',
             'result_notes', 'robust', 'pool', 'folds', 'families']
  test('threads/' + name, sh,
    args : [run_golden, isd_exe, numdiff_exe, files('threads' / name + '.isd')],
    env : ['ISD_THREADS=8'], suite : ['golden', 'threads'], timeout : 120)
endforeach
foreach name : ['shared', 'roads', 'scopes', 'frames', 'notes', 'result_notes', 'robust', 'pool',
                 'folds', 'families']
  test('threads/' + name + '_serial', sh,
    args : [files('sweep_threads.sh'), isd_exe, files('threads' / name + '.isd'), '8'],
    suite : ['golden', 'threads'], timeout : 120)
endforeach

# Hostile strings through every string parameter of plot, show, export and
# folder: nothing is executed, only the files asked for appear.
test('hostile', executable('hostile', 'hostile.c'),
  args : [isd_exe], protocol : 'tap', suite : 'golden', timeout : 600)

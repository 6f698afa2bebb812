# Fuzzing the language.  fuzz_corpus_replay (every build) runs the seed
# corpus and the fixed crashers of crashes/ through the fuzz target, so that
# a crash once found stays fixed.  With -Dfuzz=true (clang; scripts/fuzz)
# the libFuzzer executable fuzz_parse is built as well.
fuzz_src = files('fuzz_parse.c')
fuzz_replay = executable('fuzz_replay', 'replay.c', fuzz_src,
  dependencies : [liblang_dep])
test('fuzz_corpus_replay', fuzz_replay,
  args : [meson.current_source_dir() / 'corpus',
          meson.current_source_dir() / 'crashes'],
  workdir : meson.current_build_dir(),
  suite : 'fuzz', timeout : 120)

if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang: CC=clang meson setup ... (see scripts/fuzz)')
  endif
  fuzz_flags = ['-fsanitize=fuzzer,address,undefined']
  executable('fuzz_parse', fuzz_src,
    dependencies : [liblang_dep],
    c_args : fuzz_flags, link_args : fuzz_flags)
endif

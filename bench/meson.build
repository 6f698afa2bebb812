# Benchmarks: built, not run by meson test (see scripts/bench).

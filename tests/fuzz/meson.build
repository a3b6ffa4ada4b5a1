# libFuzzer targets; scripts/fuzz.sh builds them and runs each on its seed corpus
# (tests/fuzz/corpus/NAME) for a bounded time.
fuzz_link = ['-fsanitize=fuzzer']
executable('fuzz-mavlink', 'fuzz_mavlink.cpp', dependencies : [core_dep], link_args : fuzz_link)
executable('fuzz-core', 'fuzz_core.cpp', dependencies : [core_dep], link_args : fuzz_link)
executable('fuzz-element', 'fuzz_element.cpp',
  dependencies : [meta_dep, dependency('gstreamer-check-1.0'), dependency('gstreamer-video-1.0')],
  link_args : fuzz_link)

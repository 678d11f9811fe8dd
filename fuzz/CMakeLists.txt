# libFuzzer targets (PDAMP_FUZZ=ON, clang only): one executable per reader of outside input. The libraries
# are built with the same sanitizers and coverage hooks (top-level CMakeLists.txt); docs/reliability.md has
# the campaign commands and seed corpora.
foreach(target scenario set mesh state cor results)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE pdamp_scenarios pdamp_containers pdamp_results pdamp_engine
                                               pdamp_geometry pdamp_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# libFuzzer targets (clang): the scenario parser and the checkpoint loader.
foreach(target scenario_fuzzer checkpoint_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE sim)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

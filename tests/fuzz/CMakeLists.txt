# libFuzzer targets (clang): the scenario parser (with its protocol stages), the
# checkpoint loader, the sweep spec and the tables that resume reads back.
foreach(target scenario_fuzzer checkpoint_fuzzer sweep_fuzzer step_table_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE sim)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

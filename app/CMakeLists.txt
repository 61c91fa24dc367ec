# Executables: the sulci command line and the benchmark.
add_executable(sulci main.cpp run_command.cpp render_command.cpp movie_command.cpp frame_renderer.cpp
                     frame_options_cli.cpp progress_bar.cpp output_folder.cpp)
target_include_directories(sulci PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sulci PRIVATE sim render_offscreen CLI11::CLI11 sulci_warnings)

add_executable(sulci_bench bench_main.cpp)
target_link_libraries(sulci_bench PRIVATE sim sulci_warnings)

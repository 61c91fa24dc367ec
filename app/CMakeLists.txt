# Executables: the sulci command line and the benchmark.
# The window and the headless commands in one executable. GL is reached only
# through the current context's GetProcAddress (GLFW's or OSMesa's).
add_executable(sulci main.cpp run_command.cpp render_command.cpp movie_command.cpp frame_renderer.cpp frame_record.cpp
                     frame_options_cli.cpp progress_bar.cpp output_folder.cpp run_records.cpp sweep_command.cpp scan_command.cpp export_command.cpp analyse_command.cpp refine_command.cpp stability_command.cpp morphology_output.cpp
                     gui/gui_app.cpp gui/gui_script.cpp gui/sim_worker.cpp gui/snapshot_maker.cpp gui/protocol_panel.cpp gui/widgets.cpp gui/paper_presets.cpp gui/message_log.cpp gui/view_figures.cpp)
target_include_directories(sulci PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sulci PRIVATE SULCI_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_include_directories(sulci SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(sulci PRIVATE sim render_offscreen CLI11::CLI11 PkgConfig::IMGUI PkgConfig::GLFW nlohmann_json::nlohmann_json
                                    Threads::Threads sulci_warnings)

add_executable(sulci_bench bench_main.cpp bench_newton_products.cpp bench_hessian_spectrum.cpp
  bench_contact_gaps.cpp)
target_link_libraries(sulci_bench PRIVATE sim sulci_warnings)

add_executable(sim_tests
  sim/contact/feature_centre_grid_test.cpp
  sim/io/checkpoint_test.cpp
  sim/contact/contact_model_test.cpp
  sim/contact/contact_pair_batch_test.cpp
  sim/contact/contact_hessian_test.cpp
  sim/elastic/element_hessian_test.cpp
  sim/elastic/elastic_hessian_product_test.cpp
  sim/elastic/cube_kernel_test.cpp
  sim/elastic/elastic_forces_test.cpp
  sim/mesh/hex_prism_mesh_test.cpp
  sim/core/homogeneous_state_test.cpp
  sim/contact/mold_stamp_test.cpp
  sim/protocol/paper_bounds_test.cpp
  sim/protocol/protocol_runner_test.cpp
  sim/protocol/run_driver_test.cpp
  sim/scenario/scenario_test.cpp
  sim/protocol/cell_side_scan_test.cpp
  sim/dynamics/simulation_test.cpp
  sim/dynamics/lattice_multigrid_test.cpp
  sim/dynamics/newton_minimizer_test.cpp
  sim/analysis/sulcus_analysis_test.cpp
  sim/analysis/surface_analysis_test.cpp
  sim/analysis/surface_snapshot_builder_test.cpp
  sim/analysis/state_mirror_test.cpp
  sim/analysis/flat_stability_test.cpp
  sim/analysis/sulcus_morphology_test.cpp
  sim/protocol/sweep_spec_test.cpp
  sim/mesh/tet_mesh_test.cpp
  sim/mesh/state_refinement_test.cpp
  sim/mesh/batch_slabs_test.cpp
  sim/io/vtu_export_test.cpp
)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_tests PRIVATE sim GTest::gtest_main sulci_warnings)
include(GoogleTest)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

add_executable(render_tests render/colormap_test.cpp render/surface_renderer_test.cpp render/text_quads_test.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(render_tests PRIVATE SULCI_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/goldens")
target_link_libraries(render_tests PRIVATE render_offscreen sim GTest::gtest_main sulci_warnings)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# The GUI's thread hand-off, with no OpenMP so ThreadSanitizer sees every access.
find_package(Threads REQUIRED)
add_executable(thread_handoff_tests app/thread_handoff_test.cpp)
target_include_directories(thread_handoff_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(thread_handoff_tests PRIVATE GTest::gtest_main Threads::Threads sulci_warnings)
gtest_discover_tests(thread_handoff_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh $<TARGET_FILE:sulci>)
# The window's plot ranges and message log (Dear ImGui linked, no window).
# The caption, colour range and camera framing of the window's view.
add_executable(gui_widget_tests app/gui_widgets_test.cpp app/view_figures_test.cpp
               ${PROJECT_SOURCE_DIR}/app/gui/widgets.cpp ${PROJECT_SOURCE_DIR}/app/gui/message_log.cpp
               ${PROJECT_SOURCE_DIR}/app/gui/view_figures.cpp)
target_include_directories(gui_widget_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(gui_widget_tests SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(gui_widget_tests PRIVATE render sim PkgConfig::IMGUI GTest::gtest_main sulci_warnings)
gtest_discover_tests(gui_widget_tests DISCOVERY_TIMEOUT 60)

# Each window preset does what its text promises, on the window's layer (headless).
add_executable(preset_outcome_tests app/preset_outcomes_test.cpp ${PROJECT_SOURCE_DIR}/app/gui/paper_presets.cpp)
target_include_directories(preset_outcome_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(preset_outcome_tests PRIVATE SULCI_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(preset_outcome_tests PRIVATE sim GTest::gtest_main sulci_warnings)
gtest_discover_tests(preset_outcome_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1500 LABELS presets)

# A screenshot's colours in a rectangle, for the window's smoke test.
add_executable(png_probe app/png_probe.cpp)
target_include_directories(png_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(png_probe PRIVATE sulci_common sulci_warnings)
add_test(NAME gui_smoke_under_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_smoke_test.sh $<TARGET_FILE:sulci> $<TARGET_FILE:png_probe>)
add_test(NAME kill_and_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_test.sh $<TARGET_FILE:sulci> 20)
add_test(NAME sweep_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_test.sh $<TARGET_FILE:sulci>)
add_test(NAME vtu_files_read_back COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/vtu_files_test.sh $<TARGET_FILE:sulci>)
add_test(NAME vtu_files_read_by_vtk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/vtk_reader_test.sh $<TARGET_FILE:sulci>)
set_tests_properties(vtu_files_read_by_vtk PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cut_sides_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cut_sides_test.sh $<TARGET_FILE:sulci>)
add_test(NAME movie_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/movie_test.sh $<TARGET_FILE:sulci>)
set_tests_properties(movie_end_to_end PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME refine_from_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/refine_from_test.sh $<TARGET_FILE:sulci>)
# The reduced relaxed-threshold and morphology studies, with bounds from the full ones.
add_test(NAME paper_study_bounds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/paper_study_bounds_test.sh
         $<TARGET_FILE:sulci> ${PROJECT_SOURCE_DIR})

# The module map and the format, checked on the tree itself.
add_test(NAME layering_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering_check_refuses_forbidden_includes
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_layers.sh --self-test)
add_test(NAME clang_format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_format.sh)

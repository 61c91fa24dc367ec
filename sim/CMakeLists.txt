# The physics library: Eigen and OpenMP only, never GL, GLFW or ImGui.
add_library(sim STATIC
  atomic_file.cpp
  checkpoint.cpp
  contact_model.cpp
  centre_grid.cpp
  elastic_forces.cpp
  energy_log.cpp
  homogeneous_state.cpp
  scenario.cpp
  simulation.cpp
  surface_geometry.cpp
  surface_intersections.cpp
  surface_snapshot.cpp
  tet_mesh.cpp
  hex_prism_mesh.cpp
  layer_mesh.cpp
  mold_stamp.cpp
  protocol_runner.cpp
  step_table.cpp
  sulcus_analysis.cpp
  sweep_spec.cpp
  side_scan.cpp
  vtu_export.cpp
  surface_analysis.cpp
  cube_kernel.cpp
  cube_lanes.cpp
  pair_lanes.cpp
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
# The contact pairs' lanes take square roots that never see a negative
# number: without errno to set, the compiler keeps them in vector lanes.
set_property(SOURCE pair_lanes.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-math-errno")
# The centre grid's lanes round to whole periods: GCC turns floor() into a
# vector instruction only when no floating-point trap has to be kept.
set_property(SOURCE centre_grid.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-trapping-math")
# The fast pass's and the contact pairs' lanes (Eigen-free) use AVX-512 where
# the building machine has it, though the rest of the program stays without
# (see ../CMakeLists.txt).
if(SULCI_NATIVE_AVX512)
  set_property(SOURCE cube_lanes.cpp pair_lanes.cpp APPEND PROPERTY COMPILE_OPTIONS
               "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw")
endif()
target_link_libraries(sim
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE nlohmann_json::nlohmann_json sulci_warnings)

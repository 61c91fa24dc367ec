# The physics library: Eigen and OpenMP only (and zlib for the VTU files),
# never GL, GLFW or ImGui.
add_library(sim STATIC
  scenario/scenario.cpp
  scenario/physical_units.cpp
  core/homogeneous_state.cpp
  mesh/tet_mesh.cpp
  mesh/layer_mesh.cpp
  mesh/hex_prism_mesh.cpp
  mesh/state_refinement.cpp
  mesh/batch_slabs.cpp
  elastic/elastic_forces.cpp
  elastic/cube_kernel.cpp
  elastic/lattice_force_batch.cpp
  elastic/element_hessian.cpp
  elastic/tangent_eigensystem.cpp
  elastic/elastic_hessian_product.cpp
  contact/contact_model.cpp
  contact/feature_centre_grid.cpp
  contact/contact_pair_batch.cpp
  contact/surface_geometry.cpp
  contact/surface_intersections.cpp
  contact/mold_stamp.cpp
  contact/contact_hessian.cpp
  dynamics/simulation.cpp
  dynamics/block_sparse_matrix.cpp
  dynamics/lattice_multigrid.cpp
  dynamics/newton_minimizer.cpp
  analysis/sulcus_analysis.cpp
  analysis/surface_analysis.cpp
  analysis/surface_snapshot_builder.cpp
  analysis/state_mirror.cpp
  analysis/flat_stability.cpp
  analysis/sulcus_morphology.cpp
  protocol/protocol_runner.cpp
  protocol/run_driver.cpp
  protocol/sweep_spec.cpp
  protocol/cell_side_scan.cpp
  io/checkpoint.cpp
  io/vtu_export.cpp
  io/step_table.cpp
  io/energy_log.cpp
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
# The contact pairs' lanes take square roots that never see a negative
# number: without errno to set, the compiler keeps them in vector lanes.
set_property(SOURCE contact/contact_pair_batch.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-math-errno")
# The centre grid's lanes round to whole periods: GCC turns floor() into a
# vector instruction only when no floating-point trap has to be kept.
set_property(SOURCE contact/feature_centre_grid.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-trapping-math")
# The fast pass's and the contact pairs' lanes (Eigen-free) use AVX-512 where
# the building machine has it, though the rest of the program stays without
# (see ../CMakeLists.txt).
if(SULCI_NATIVE_AVX512)
  set_property(SOURCE elastic/lattice_force_batch.cpp contact/contact_pair_batch.cpp APPEND PROPERTY COMPILE_OPTIONS
               "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw")
endif()
target_link_libraries(sim
  PUBLIC sulci_common Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB sulci_warnings)

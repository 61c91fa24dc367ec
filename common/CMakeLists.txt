# The plain pieces that sim, render and app share: whole-file atomic writes,
# digests, PNG files (stb) and the surface snapshot type. No Eigen, no OpenMP, no GL.
add_library(sulci_common STATIC atomic_file.cpp digest.cpp png_image.cpp surface_snapshot.cpp)
target_include_directories(sulci_common PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(sulci_common SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(sulci_common PRIVATE ${STB_LIBRARIES} sulci_warnings)

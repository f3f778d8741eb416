add_library(regolith_core
  contact_law.cpp
  particles.cpp
  neighbor.cpp
  world.cpp
  balanced_split.cpp
  pair_forces.cpp
  hdf5_io.cpp
  checkpoint.cpp
  bed_io.cpp
  lammps_data.cpp
  state_hash.cpp
  engine_fingerprint.cpp
  ${CMAKE_BINARY_DIR}/generated/build_info_static.cpp)
add_dependencies(regolith_core git_describe)
target_include_directories(regolith_core PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_include_directories(regolith_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(regolith_core PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(regolith_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt hwy::hwy ${HDF5_LIBRARIES})

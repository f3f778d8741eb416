find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)

add_library(regolith_studies bench.cpp bench_bed.cpp parameters.cpp manifest.cpp expand.cpp scenario.cpp measure.cpp
  specimen.cpp consolidation.cpp runner.cpp snapshots.cpp
  cutting.cpp peer.cpp study_tables.cpp study.cpp slurm.cpp repose.cpp biaxial.cpp scenario_table.cpp commands.cpp)
target_include_directories(regolith_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(regolith_studies PUBLIC regolith_core regolith_tables spdlog::spdlog CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus ${VTK_LIBRARIES})

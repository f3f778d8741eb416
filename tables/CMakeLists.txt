# The shared layer of records and tables, below the runner and the analysis alike: CSV tables
# and their diff, run results and atomic writes, statistics and series reductions, the --only
# filter over runs, the bodies a gravity may name, how a repose record reads, and the
# earthmoving equation with the project's calibrated envelope. It knows
# nothing of the engine, manifests or studies.
find_package(nlohmann_json REQUIRED)
add_library(regolith_tables table_diff.cpp results.cpp reductions.cpp run_filter.cpp bodies.cpp earthmoving.cpp analytic_cut.cpp)
# (repose_reading.hpp is header-only.)
target_include_directories(regolith_tables PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(regolith_tables PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE Boost::headers)
# The calibrated envelope the earthmoving equation is read with (the biaxial study's records).
target_compile_definitions(regolith_tables PRIVATE
  REGOLITH_CALIBRATION_ENVELOPE="${CMAKE_SOURCE_DIR}/data/records/biaxial/mohr_coulomb.csv")

# The shared layer of records and tables, below the runner and the analysis alike: CSV tables
# and their diff, run results and atomic writes, statistics and series reductions, the --only
# filter over runs, the bodies a gravity may name, and how a repose record reads. It knows
# nothing of the engine, manifests or studies.
find_package(nlohmann_json REQUIRED)
add_library(regolith_tables table_diff.cpp results.cpp reductions.cpp run_filter.cpp bodies.cpp)
# (repose_reading.hpp is header-only.)
target_include_directories(regolith_tables PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(regolith_tables PUBLIC fmt::fmt nlohmann_json::nlohmann_json)

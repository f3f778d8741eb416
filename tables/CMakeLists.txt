# The shared layer of records and tables, below the runner and the analysis alike: CSV tables
# and their diff, run results and atomic writes, statistics and series reductions. It knows
# nothing of the engine, manifests or studies.
find_package(nlohmann_json REQUIRED)
add_library(regolith_tables table_diff.cpp results.cpp reductions.cpp)
target_include_directories(regolith_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regolith_tables PUBLIC fmt::fmt PRIVATE nlohmann_json::nlohmann_json)

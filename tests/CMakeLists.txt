include(GoogleTest)
add_executable(core_tests
  core/test_contact_law.cpp
  core/test_physics.cpp
  core/test_neighbor.cpp
  core/test_walls.cpp
  core/test_lammps_data.cpp
  core/test_determinism.cpp
  core/test_pair_forces.cpp
  core/test_balanced_split.cpp)
target_link_libraries(core_tests PRIVATE regolith_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The benchmark is built and checked for its interface and bit identity, never timed here.
add_test(NAME bench_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_smoke.sh $<TARGET_FILE:regolith>)

add_executable(tables_tests tables/test_table_diff.cpp tables/test_reductions.cpp tables/test_earthmoving.cpp)
target_link_libraries(tables_tests PRIVATE regolith_tables Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(tables_tests DISCOVERY_TIMEOUT 60)

add_executable(studies_tests studies/test_manifest.cpp studies/test_cutting.cpp
  studies/test_snapshots.cpp studies/test_runner.cpp studies/test_specimen.cpp
  studies/test_consolidation.cpp studies/test_bench_bed.cpp
  studies/test_repose.cpp studies/test_biaxial.cpp studies/test_peer.cpp)
# VTK directly: the snapshot test reads its files back with VTK's readers.
target_link_libraries(studies_tests PRIVATE regolith_studies GTest::gtest_main ${VTK_LIBRARIES})
target_compile_definitions(studies_tests PRIVATE REGOLITH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(studies_tests DISCOVERY_TIMEOUT 60)

add_test(NAME runner_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/runner_test.sh $<TARGET_FILE:regolith>
          ${CMAKE_CURRENT_SOURCE_DIR}/studies/data/small_consolidation.toml)
set_tests_properties(runner_end_to_end PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

add_test(NAME smoke_study
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/smoke_test.sh $<TARGET_FILE:regolith>
          ${CMAKE_SOURCE_DIR}/manifests/smoke.toml ${CMAKE_SOURCE_DIR}/manifests/reference/smoke)
set_tests_properties(smoke_study PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# The floors of the house: no part includes a higher one (tests/layering_test.py).
add_test(NAME layering COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py ${CMAKE_SOURCE_DIR})

add_test(NAME records
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/records_test.sh $<TARGET_FILE:regolith>
          ${CMAKE_SOURCE_DIR}/data/records)

# The paper queue refuses a binary built from an uncommitted tree, and runs its steps in order.
add_test(NAME paper_queue COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/paper_queue_test.sh)

# make peer-cutting's pipeline on a tiny ground, both codes (skipped without LAMMPS).
add_test(NAME peer_cutting_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/peer/peer_smoke.sh $<TARGET_FILE:regolith>)
set_tests_properties(peer_cutting_smoke PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# A real one-node Slurm (needs root; skipped otherwise).
add_test(NAME slurm_submit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:regolith>
          ${CMAKE_SOURCE_DIR}/manifests/smoke.toml)
set_tests_properties(slurm_submit PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# Analysis (render, figures, report, excavator, ladder) on a synthetic study written with the project's
# own writers; everything draws off-screen under a private Xvfb when there is no display.
add_library(analysis_fixture STATIC analysis/fixture.cpp)
target_include_directories(analysis_fixture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(analysis_fixture PUBLIC regolith_studies fmt::fmt)
add_executable(make_analysis_fixture analysis/make_fixture.cpp)
target_link_libraries(make_analysis_fixture PRIVATE analysis_fixture)
add_executable(analysis_tests analysis/test_render.cpp analysis/test_figures.cpp
  analysis/test_report.cpp analysis/test_calibration.cpp analysis/test_paper_claims.cpp
  analysis/test_peer_report.cpp analysis/test_ladder.cpp)
target_link_libraries(analysis_tests PRIVATE regolith_analysis analysis_fixture GTest::gtest_main)
target_compile_definitions(analysis_tests PRIVATE
  ANALYSIS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/analysis/data")
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60)
add_test(NAME analysis_render_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/analysis/render_cli_test.sh $<TARGET_FILE:regolith>
          $<TARGET_FILE:make_analysis_fixture>
          ${CMAKE_CURRENT_SOURCE_DIR}/analysis/data/smoke_run/snapshots/particles_002.vtp)

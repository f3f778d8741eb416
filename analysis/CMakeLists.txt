# Reads study outputs only (files); draws with VTK off-screen (under a private Xvfb when there is
# no display, see headless.hpp).
find_package(nlohmann_json REQUIRED)
find_package(X11 REQUIRED)

add_library(regolith_analysis headless.cpp colormap.cpp image.cpp render.cpp study_data.cpp
  charts.cpp paper_reference.cpp paper_claims.cpp run_groups.cpp calibration.cpp figures.cpp report.cpp scenario_views.cpp excavator.cpp peer_report.cpp ladder.cpp commands.cpp)
target_include_directories(regolith_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(regolith_analysis PUBLIC regolith_tables Boost::headers spdlog::spdlog fmt::fmt CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json X11::X11 ${VTK_LIBRARIES})
# VTK's rendering back ends register through its object factories.
vtk_module_autoinit(TARGETS regolith_analysis MODULES ${VTK_LIBRARIES})
# The paper's published values the report sets beside ours.
target_compile_definitions(regolith_analysis PRIVATE
  REGOLITH_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/data/paper")

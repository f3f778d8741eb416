# The `regolith` command line, on top of both: the study runner's subcommands
# (studies/commands.hpp) and the analysis ones (analysis/commands.hpp). Nothing below includes it.
add_executable(regolith main.cpp)
target_link_libraries(regolith PRIVATE regolith_studies regolith_analysis CLI11::CLI11)

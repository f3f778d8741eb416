// Writes the synthetic analysis fixture study for the script tests: make_fixture OUT [1]
// (a trailing 1: one seed only).
#include <cstdio>
#include <string>

#include "fixture.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT [1]\n", argv[0]);
    return 2;
  }
  const bool one_seed = argc > 2 && std::string(argv[2]) == "1";
  std::printf("%s\n", regolith::fixture::writeStudy(argv[1], !one_seed).c_str());
  return 0;
}

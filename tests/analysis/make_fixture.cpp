// Writes a synthetic analysis fixture study for the script tests and for looking at figures:
// make_fixture OUT [1 | biaxial | biaxial-axis | repose | repose-gravity]
// (1: the cutting study with one seed only; the others: the calibration studies).
#include <cstdio>
#include <string>

#include "tests/analysis/fixture.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT [1 | biaxial | biaxial-axis | repose | repose-gravity]\n",
                 argv[0]);
    return 2;
  }
  using namespace regolith::fixture;
  const std::string out = argv[1], kind = argc > 2 ? argv[2] : "";
  std::string study;
  if (kind == "biaxial" || kind == "biaxial-axis")
    study = writeBiaxialStudy(out, kind == "biaxial-axis");
  else if (kind == "repose")
    study = writeReposeStudy(out, {0.2, 0.4, 0.6});
  else if (kind == "repose-gravity")
    study = writeReposeStudy(out, {0.4});
  else
    study = writeStudy(out, kind != "1");
  std::printf("%s\n", study.c_str());
  return 0;
}

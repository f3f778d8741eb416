#pragma once
// `regolith diff`: compares two study summary tables (CSV) within tolerances; the CI gate.
#include <cstdio>
#include <string>
#include <vector>

namespace regolith::tables {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// Reads a comma-separated table whose first line is the header. Fields wrapped in double quotes
// have the quotes stripped. Throws std::runtime_error "FILE:LINE: ..." (LINE 0: the file itself).
CsvTable readCsv(const std::string& path);

struct DiffOptions {
  double rtol = 1e-9;
  double atol = 1e-12;
  std::vector<std::string> columns;      // empty = all shared value columns
  std::vector<std::string> key_columns;  // empty = default keys
};

// One value that disagrees; kept structured so printDiff can align it.
struct ValueDiff {
  std::string key;
  std::string column;
  std::string reference;
  std::string candidate;
  double abs_diff = 0.0;  // NaN when the values compared as strings
  double rel_diff = 0.0;
};

struct DiffResult {
  int compared_rows = 0;
  int compared_values = 0;
  std::vector<std::string> problems;   // human-readable lines; one per disagreement or mismatch
  std::vector<ValueDiff> differences;  // the value disagreements among problems
  std::vector<std::string> key_columns;
  std::vector<std::string> columns;  // the value columns compared
  double rtol = 0.0;
  double atol = 0.0;
  bool ok() const { return problems.empty(); }
};

// Matches rows on key columns and compares the value columns; see the `diff` help for the rules.
DiffResult diffTables(const CsvTable& ref, const CsvTable& cand, const DiffOptions& options);

void printDiff(const DiffResult& result, const CsvTable& ref, const CsvTable& cand, std::FILE* out);

// Returns 0 when the tables agree, 1 when they differ, 2 when a file cannot be read.
int runDiff(const std::string& ref_path, const std::string& cand_path, const DiffOptions& options);

}  // namespace regolith::tables

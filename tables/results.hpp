#pragma once
// Writing results so that nothing partial looks complete: every file goes to a temporary
// name and is renamed into place when whole.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace regolith::tables {

// Shortest text that reads back to the same double (deterministic across runs).
std::string fmtNumber(double v);

class CsvWriter {
 public:
  CsvWriter(std::string path, const std::vector<std::string>& header);
  ~CsvWriter();  // an uncommitted table is discarded
  void row(const std::vector<std::string>& fields);
  void commit();

 private:
  std::string path_;
  std::string text_;
  std::size_t columns_;
  bool committed_ = false;
};

// Writes `text` to a temporary name unique to this process and call, then renames it to `path`.
void writeTextAtomically(const std::string& path, const std::string& text);

// A job's scenario results (column -> text) with its particle-steps and wall time.
void writeResult(const std::string& path, const std::map<std::string, std::string>& columns,
                 double particle_steps, double wall_seconds);
struct JobResult {
  std::map<std::string, std::string> columns;
  double particle_steps = 0, wall_seconds = 0;
};
JobResult readResult(const std::string& path);

// What recordedBinary and recordedEngine give where a record does not say.
inline constexpr const char* kUnknownMaker = "unknown";

// A string of a run record's provenance ("git_commit", "engine_fingerprint", ...); "unknown"
// where it has none.
std::string provenanceField(const nlohmann::json& run_record, const char* key);
// The binary that made a run: its run.json's git commit, "unknown" where the record has none.
std::string recordedBinary(const nlohmann::json& run_record);
// The engine fingerprint (core/engine_fingerprint.hpp) of the binary that made a run, as hex;
// "unknown" for records written before run.json carried it.
std::string recordedEngine(const nlohmann::json& run_record);

}  // namespace regolith::tables

#include "tables/results.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace regolith::tables {

std::string fmtNumber(double v) { return fmt::format("{}", v); }

void writeTextAtomically(const std::string& path, const std::string& text) {
  // A temporary name of this process and call: two runners on one study (or two threads) that
  // write the same table at once each rename a whole file over it, and never one another's half.
  static std::atomic<unsigned> calls{0};
  const std::string tmp = fmt::format("{}.{}-{}.tmp", path, static_cast<long>(::getpid()), calls++);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp));
  }
  std::filesystem::rename(tmp, path);
}

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& header)
    : path_(std::move(path)), columns_(header.size()) {
  row(header);
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::row(const std::vector<std::string>& fields) {
  if (fields.size() != columns_)
    throw std::logic_error(fmt::format("{}: row of {} fields, header has {}", path_, fields.size(), columns_));
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (fields[k].find_first_of(",\n\"") != std::string::npos)
      throw std::logic_error(fmt::format("{}: field '{}' needs quoting", path_, fields[k]));
    text_ += fields[k];
    text_ += k + 1 < fields.size() ? ',' : '\n';
  }
}

void CsvWriter::commit() {
  writeTextAtomically(path_, text_);
  committed_ = true;
}

void writeResult(const std::string& path, const std::map<std::string, std::string>& columns,
                 double particle_steps, double wall_seconds) {
  nlohmann::json j = {{"columns", columns}, {"particle_steps", particle_steps}, {"wall_seconds", wall_seconds}};
  writeTextAtomically(path, j.dump(2) + "\n");
}

JobResult readResult(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  const auto j = nlohmann::json::parse(in);
  JobResult r;
  r.columns = j.at("columns").get<std::map<std::string, std::string>>();
  r.particle_steps = j.at("particle_steps");
  r.wall_seconds = j.at("wall_seconds");
  return r;
}

std::string provenanceField(const nlohmann::json& run_record, const char* key) {
  const std::string unknown = kUnknownMaker;
  if (!run_record.is_object() || !run_record.contains("provenance") || !run_record["provenance"].is_object())
    return unknown;
  const auto& p = run_record["provenance"];
  const std::string v = p.contains(key) && p[key].is_string() ? p[key].get<std::string>() : "";
  return v.empty() ? unknown : v;
}

std::string recordedBinary(const nlohmann::json& run_record) { return provenanceField(run_record, "git_commit"); }

std::string recordedEngine(const nlohmann::json& run_record) {
  return provenanceField(run_record, "engine_fingerprint");
}

}  // namespace regolith::tables

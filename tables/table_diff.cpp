#include "tables/table_diff.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

#include <fmt/format.h>

namespace regolith::tables {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(fmt::format("{}:{}: {}", path, line, what));
}

// Splits on commas; a field wrapped in double quotes loses them (and may then hold commas, with ""
// for a literal quote), so tables written by spreadsheets still read.
std::vector<std::string> splitLine(std::string_view line, const std::string& path, int lineno) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    std::size_t j = i;
    while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
    std::string field;
    if (j < line.size() && line[j] == '"') {
      bool closed = false;
      for (++j; j < line.size(); ++j) {
        if (line[j] != '"') {
          field += line[j];
        } else if (j + 1 < line.size() && line[j + 1] == '"') {
          field += '"';
          ++j;
        } else {
          closed = true;
          ++j;
          break;
        }
      }
      if (!closed)
        fail(path, lineno, fmt::format("field {}: unterminated quote", fields.size() + 1));
      while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
      if (j < line.size() && line[j] != ',')
        fail(path, lineno, fmt::format("field {}: text after closing quote", fields.size() + 1));
    } else {
      j = std::min(line.find(',', i), line.size());
      field = std::string(trim(line.substr(i, j - i)));
    }
    fields.push_back(std::move(field));
    if (j >= line.size()) break;
    i = j + 1;  // past the comma
  }
  return fields;
}

// Full-string parse only: "1.5x" or "" stay strings.
std::optional<double> parseNumber(std::string_view s) {
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// Numeric keys compare by value, so "1" in one table matches "1.0" in the other.
std::string normalizeKey(const std::string& s) {
  const auto v = parseNumber(s);
  if (!v) return s;
  return fmt::format("{}", *v == 0.0 ? 0.0 : *v);
}

bool agree(double a, double b, double rtol, double atol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= atol + rtol * std::fabs(a);
}

std::string formatDiff(double x) {
  return std::isnan(x) ? "-" : fmt::format("{:.3g}", x);
}

std::string describe(const ValueDiff& d) {
  if (!(parseNumber(d.reference) && parseNumber(d.candidate)))
    return fmt::format("{}: {}: reference \"{}\", candidate \"{}\" (strings differ)", d.key,
                       d.column, d.reference, d.candidate);
  return fmt::format("{}: {}: reference {}, candidate {} (abs diff {}, rel diff {})", d.key,
                     d.column, d.reference, d.candidate, formatDiff(d.abs_diff),
                     formatDiff(d.rel_diff));
}

std::map<std::string, std::size_t> columnIndex(const CsvTable& t) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < t.header.size(); ++i) index.emplace(t.header[i], i);
  return index;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::error_code ec;
    fail(path, 0, std::filesystem::exists(path, ec) ? "cannot open file" : "no such file");
  }
  CsvTable table;
  table.path = path;
  std::string line;
  int lineno = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;  // blank lines (often a trailing one) carry no row
    auto fields = splitLine(line, path, lineno);
    if (!have_header) {
      std::set<std::string> seen;
      for (const auto& name : fields)
        if (!seen.insert(name).second)
          fail(path, lineno, fmt::format("duplicate column '{}'", name));
      table.header = std::move(fields);
      have_header = true;
    } else if (fields.size() != table.header.size()) {
      fail(path, lineno,
           fmt::format("{} fields, but the header has {}", fields.size(), table.header.size()));
    } else {
      table.rows.push_back(std::move(fields));
    }
  }
  if (!have_header) fail(path, lineno == 0 ? 1 : lineno, "empty file, expected a header line");
  return table;
}

DiffResult diffTables(const CsvTable& ref, const CsvTable& cand, const DiffOptions& options) {
  DiffResult result;
  result.rtol = options.rtol;
  result.atol = options.atol;
  const auto ref_index = columnIndex(ref);
  const auto cand_index = columnIndex(cand);
  const auto inRef = [&](const std::string& c) { return ref_index.count(c) > 0; };
  const auto inCand = [&](const std::string& c) { return cand_index.count(c) > 0; };
  const auto inBoth = [&](const std::string& c) { return inRef(c) && inCand(c); };
  const auto missingFrom = [&](const std::string& c) {
    return inRef(c) ? fmt::format("candidate ({})", cand.path)
                    : fmt::format("reference ({})", ref.path);
  };

  // Keys. run_id is deliberately not one: it changes with every parameter, yet rows must still
  // match.
  std::vector<std::string>& keys = result.key_columns;
  if (!options.key_columns.empty()) {
    for (const auto& k : options.key_columns) {
      if (inBoth(k)) {
        if (!contains(keys, k)) keys.push_back(k);
      } else {
        result.problems.push_back(fmt::format("key column {} missing from {}", k, missingFrom(k)));
      }
    }
  } else {
    for (const char* k : {"gravity", "environment", "seed"})
      if (inBoth(k)) keys.push_back(k);
    for (const auto& c : ref.header)
      if (c.find('.') != std::string::npos && inBoth(c) && !contains(keys, c)) keys.push_back(c);
    // Keys of the derived tables: biaxial confinement, and fits.csv's quantity.
    for (const char* k : {"confining_kPa", "quantity"})
      if (inBoth(k) && !contains(keys, k)) keys.push_back(k);
  }

  // Value columns. Timings are machine-dependent; run_id and scenario are identity, not results.
  static const std::set<std::string> kIgnored = {"run_id", "scenario", "wall_time_s",
                                                 "particle_steps_per_s"};
  std::vector<std::string>& columns = result.columns;
  if (!options.columns.empty()) {
    for (const auto& c : options.columns) {
      if (!inBoth(c))
        result.problems.push_back(fmt::format("column {} missing from {}", c, missingFrom(c)));
      else if (!contains(columns, c))
        columns.push_back(c);
    }
  } else {
    for (const auto& c : ref.header) {
      if (contains(keys, c) || kIgnored.count(c)) continue;
      if (inCand(c))
        columns.push_back(c);
      else  // an extra candidate column is fine; a lost reference column is not
        result.problems.push_back(fmt::format("column {} missing from {}", c, missingFrom(c)));
    }
  }
  if (columns.empty() && options.columns.empty())
    result.problems.push_back("no value columns in common to compare");

  const auto label = [&](const CsvTable& t, const std::map<std::string, std::size_t>& index,
                         std::size_t row) {
    if (keys.empty()) return fmt::format("row {}", row + 1);
    std::string s;
    for (const auto& k : keys)
      s += fmt::format("{}{}={}", s.empty() ? "" : ", ", k, t.rows[row][index.at(k)]);
    return s;
  };
  const auto matchKey = [&](const CsvTable& t, const std::map<std::string, std::size_t>& index,
                            std::size_t row) {
    if (keys.empty()) return std::to_string(row);  // no keys: match by position
    std::string s;
    for (const auto& k : keys) s += normalizeKey(t.rows[row][index.at(k)]) + '\x1f';
    return s;
  };

  std::map<std::string, std::size_t> cand_rows;
  for (std::size_t r = 0; r < cand.rows.size(); ++r) {
    if (!cand_rows.emplace(matchKey(cand, cand_index, r), r).second)
      result.problems.push_back(fmt::format("row {} appears more than once in candidate ({})",
                                            label(cand, cand_index, r), cand.path));
  }
  std::set<std::string> ref_keys;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    const std::string key = matchKey(ref, ref_index, r);
    const std::string name = label(ref, ref_index, r);
    if (!ref_keys.insert(key).second) {
      result.problems.push_back(
          fmt::format("row {} appears more than once in reference ({})", name, ref.path));
      continue;
    }
    const auto it = cand_rows.find(key);
    if (it == cand_rows.end()) {
      result.problems.push_back(fmt::format("row {} missing from candidate ({})", name, cand.path));
      continue;
    }
    ++result.compared_rows;
    const auto& rrow = ref.rows[r];
    const auto& crow = cand.rows[it->second];
    for (const auto& c : columns) {
      ++result.compared_values;
      const std::string& a = rrow[ref_index.at(c)];
      const std::string& b = crow[cand_index.at(c)];
      const auto x = parseNumber(a);
      const auto y = parseNumber(b);
      ValueDiff d{.key = name,
                  .column = c,
                  .reference = a,
                  .candidate = b,
                  .abs_diff = kNaN,
                  .rel_diff = kNaN};
      if (x && y) {
        if (agree(*x, *y, options.rtol, options.atol)) continue;
        d.abs_diff = std::fabs(*x - *y);
        d.rel_diff =
            *x != 0.0 ? d.abs_diff / std::fabs(*x) : std::numeric_limits<double>::infinity();
      } else if (a == b) {
        continue;
      }
      result.problems.push_back(describe(d));
      result.differences.push_back(std::move(d));
    }
  }
  for (const auto& [key, r] : cand_rows) {
    if (!ref_keys.count(key))
      result.problems.push_back(
          fmt::format("row {} missing from reference ({})", label(cand, cand_index, r), ref.path));
  }
  return result;
}

void printDiff(const DiffResult& result, const CsvTable& ref, const CsvTable& cand,
               std::FILE* out) {
  fmt::print(out, "diff: reference {} ({} rows), candidate {} ({} rows)\n", ref.path,
             ref.rows.size(), cand.path, cand.rows.size());
  std::string keys;
  for (const auto& k : result.key_columns) keys += (keys.empty() ? "" : ", ") + k;
  fmt::print(out, "diff: {} rows matched on {}; {} values compared in {} columns\n",
             result.compared_rows, keys.empty() ? "row order" : keys, result.compared_values,
             result.columns.size());

  std::unordered_set<std::string> value_lines;
  for (const auto& d : result.differences) value_lines.insert(describe(d));
  for (const auto& p : result.problems)
    if (!value_lines.count(p)) fmt::print(out, "  {}\n", p);

  if (!result.differences.empty()) {
    const std::vector<std::string> head = {"key",       "column",   "reference",
                                           "candidate", "abs diff", "rel diff"};
    std::vector<std::vector<std::string>> lines;
    for (const auto& d : result.differences)
      lines.push_back({d.key, d.column, d.reference, d.candidate, formatDiff(d.abs_diff),
                       formatDiff(d.rel_diff)});
    std::vector<std::size_t> width(head.size());
    for (std::size_t i = 0; i < head.size(); ++i) {
      width[i] = head[i].size();
      for (const auto& l : lines) width[i] = std::max(width[i], l[i].size());
    }
    const auto row = [&](const std::vector<std::string>& cells) {
      std::string s = " ";
      for (std::size_t i = 0; i < cells.size(); ++i)
        s += fmt::format(" {:<{}} {}", cells[i], width[i], i + 1 < cells.size() ? "|" : "");
      while (!s.empty() && s.back() == ' ') s.pop_back();
      fmt::print(out, "{}\n", s);
    };
    row(head);
    std::vector<std::string> rule;
    for (const auto w : width) rule.push_back(std::string(w, '-'));
    row(rule);
    for (const auto& l : lines) row(l);
  }

  if (result.ok())
    fmt::print(out, "diff: OK ({} values within rtol={:g}, atol={:g})\n", result.compared_values,
               result.rtol, result.atol);
  else
    fmt::print(out, "diff: FAILED ({} difference{})\n", result.problems.size(),
               result.problems.size() == 1 ? "" : "s");
}

int runDiff(const std::string& ref_path, const std::string& cand_path, const DiffOptions& options) {
  CsvTable ref, cand;
  try {
    ref = readCsv(ref_path);
    cand = readCsv(cand_path);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "diff: {}\n", e.what());
    return 2;
  }
  const DiffResult result = diffTables(ref, cand, options);
  printDiff(result, ref, cand, stdout);
  std::fflush(stdout);
  return result.ok() ? 0 : 1;
}

}  // namespace regolith::tables

#include "studies/slurm.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "studies/study.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a command, returning its standard output; throws on a non-zero exit.
std::string capture(const std::string& command) {
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + command);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = ::pclose(p);
  if (status != 0)
    throw std::runtime_error(fmt::format("{} failed (exit {}): {}", command, WEXITSTATUS(status), out));
  return out;
}

struct ArrayStage {
  std::string name;                // "specimens", "grounds", "runs"
  std::vector<std::string> tasks;  // job names
};

std::string header(const SubmitOptions& o, const std::string& job_name, const std::string& log, int cpus) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name={}\n", job_name);
  h += fmt::format("#SBATCH --cpus-per-task={}\n", cpus);
  h += "#SBATCH --ntasks=1\n";
  h += fmt::format("#SBATCH --output={}\n", log);
  if (!o.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (!o.time.empty()) h += fmt::format("#SBATCH --time={}\n", o.time);
  if (!o.account.empty()) h += fmt::format("#SBATCH --account={}\n", o.account);
  // Slurm's SIGTERM at the time limit reaches regolith itself (exec below): it checkpoints
  // and exits 3, and the resubmitted task resumes there.
  h += "#SBATCH --signal=B:TERM@60\n";
  return h;
}

std::string arrayScript(const SubmitOptions& o, const std::string& exe, const fs::path& study, const ArrayStage& st,
                        const fs::path& list, const fs::path& logs, const std::string& study_name) {
  std::string s = header(o, fmt::format("regolith-{}-{}", study_name, st.name), (logs / "%x-%A_%a.out").string(),
                         o.cpus_per_run);
  const std::string throttle = o.max_parallel > 0 ? fmt::format("%{}", o.max_parallel) : "";
  s += fmt::format("#SBATCH --array=0-{}{}\n", st.tasks.size() - 1, throttle);
  s += "set -euo pipefail\n";
  s += fmt::format("export OMP_NUM_THREADS={}\n", o.cpus_per_run);
  s += fmt::format("job=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" {})\n", shellQuote(list.string()));
  s += "echo \"regolith: $job on $(hostname) (task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID})\"\n";
  s += fmt::format("exec {} _job {} \"$job\" --threads {}\n", shellQuote(exe), shellQuote(study.string()),
                   o.cpus_per_run);
  return s;
}

std::string summarizeScript(const SubmitOptions& o, const std::string& exe, const fs::path& study,
                            const fs::path& logs, const std::string& study_name) {
  std::string s = header(o, fmt::format("regolith-{}-tables", study_name), (logs / "%x-%j.out").string(), 1);
  s += "set -euo pipefail\n";
  s += fmt::format("exec {} summarize {}\n", shellQuote(exe), shellQuote(study.string()));
  return s;
}

}  // namespace

int submitStudy(const SubmitOptions& o) {
  if (o.cpus_per_run < 1) throw std::runtime_error("--cpus-per-run must be at least 1");
  const fs::path study_dir = fs::absolute(prepareStudyDir(o.manifest, o.out)).lexically_normal();
  const Study s{study_dir};
  const PendingWork work = pendingWork(s);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  const fs::path dir = study_dir / "slurm", logs = dir / "logs";
  fs::create_directories(logs);

  std::vector<ArrayStage> stages = {{"specimens", work.specimens}, {"grounds", work.consolidations}, {"runs", work.runs}};
  std::erase_if(stages, [](const ArrayStage& st) { return st.tasks.empty(); });

  fmt::print("study {} ({}): {} runs, {} to do; {} specimen(s), {} ground(s) to make\n", s.manifest.name,
             s.manifest.scenario, s.runs.size(), work.runs.size(), work.specimens.size(), work.consolidations.size());
  for (const auto& r : s.runs) {
    std::string sweep;
    for (const auto& [k, v] : r.swept) sweep += fmt::format(" {}={}", k, describe(v));
    fmt::print("  {} {}{}\n", r.id, s.runDone(r) ? "done   " : "to do  ", sweep);
  }
  if (stages.empty()) {
    fmt::print("nothing to submit: every run is finished (tables: regolith summarize {})\n", study_dir.string());
    return 0;
  }

  // Scripts and task lists, written whole before anything is submitted.
  std::vector<std::pair<std::string, fs::path>> scripts;  // stage name, script
  for (const auto& st : stages) {
    const fs::path list = dir / (st.name + ".tasks"), script = dir / (st.name + ".sh");
    std::string text;
    for (const auto& t : st.tasks) text += t + "\n";
    tables::writeTextAtomically(list.string(), text);
    tables::writeTextAtomically(script.string(), arrayScript(o, exe, study_dir, st, list, logs, s.manifest.name));
    scripts.emplace_back(st.name, script);
  }
  const fs::path tables = dir / "tables.sh";
  tables::writeTextAtomically(tables.string(), summarizeScript(o, exe, study_dir, logs, s.manifest.name));

  if (o.dry_run) {
    for (const auto& [name, script] : scripts) {
      fmt::print("\n# ---- {} (sbatch{}) ----\n", script.string(), name == stages.front().name ? "" : " --dependency=afterok:<previous>");
      std::ifstream in(script);
      fmt::print("{}", std::string(std::istreambuf_iterator<char>(in), {}));
    }
    fmt::print("\n# ---- {} (sbatch --dependency=afterany:<runs>) ----\n", tables.string());
    std::ifstream in(tables);
    fmt::print("{}", std::string(std::istreambuf_iterator<char>(in), {}));
    fmt::print("\ndry run: nothing submitted\n");
    return 0;
  }

  nlohmann::json record = readJson(dir / "submitted.json");
  if (record.is_null()) record = {{"submissions", nlohmann::json::array()}};
  nlohmann::json sub = {{"jobs", nlohmann::json::array()}};
  std::string previous;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const std::string dep = previous.empty() ? "" : " --dependency=afterok:" + previous;
    const std::string id =
        capture(fmt::format("sbatch --parsable{} {}", dep, shellQuote(scripts[k].second.string())));
    previous = id.substr(0, id.find_first_of(";\n"));
    fmt::print("submitted {}: job array {} ({} task(s))\n", stages[k].name, previous, stages[k].tasks.size());
    for (std::size_t i = 0; i < stages[k].tasks.size(); ++i)
      sub["jobs"].push_back(nlohmann::json{{"name", stages[k].tasks[i]}, {"job", fmt::format("{}_{}", previous, i)}});
  }
  const std::string t = capture(fmt::format("sbatch --parsable --dependency=afterany:{} {}", previous,
                                            shellQuote(tables.string())));
  const std::string tables_id = t.substr(0, t.find_first_of(";\n"));
  fmt::print("submitted the study tables: job {}\n", tables_id);
  sub["tables_job"] = tables_id;
  record["submissions"].push_back(sub);
  writeJson(dir / "submitted.json", record);
  fmt::print("follow with: squeue -u $USER   or   {} status {}\nlogs: {}\n", exe, study_dir.string(), logs.string());
  return 0;
}

std::map<std::string, std::string> slurmTaskStates(const std::string& study_dir) {
  std::map<std::string, std::string> out;
  const auto record = readJson(fs::path(study_dir) / "slurm" / "submitted.json");
  if (record.is_null()) return out;
  std::map<std::string, std::string> task_of;  // the latest submission of each job wins
  std::set<std::string> arrays;
  for (const auto& sub : record["submissions"])
    for (const auto& j : sub["jobs"]) {
      const std::string task = j["job"].get<std::string>();
      task_of[j["name"].get<std::string>()] = task;
      arrays.insert(task.substr(0, task.find('_')));
    }
  std::string ids;
  for (const auto& a : arrays) ids += (ids.empty() ? "" : ",") + a;
  std::map<std::string, std::string> state;  // "123_4" -> PENDING
  try {
    std::stringstream ss(capture(fmt::format("squeue -h -r -t all -o '%i %T' -j {}", ids)));
    std::string task, st;
    while (ss >> task >> st) state[task] = st;
  } catch (const std::exception& e) {
    // squeue refuses ids that have all left the queue; then nothing is queued.
    spdlog::debug("squeue: {}", e.what());
  }
  for (const auto& [name, task] : task_of) {
    const auto it = state.find(task);
    // Ended tasks stay listed (COMPLETED, FAILED, CANCELLED, TIMEOUT) for the controller's
    // MinJobAge; after that Slurm forgets them.
    out[name] = fmt::format("{} {}", it == state.end() ? "ended" : it->second, task);
  }
  return out;
}

}  // namespace regolith::studies

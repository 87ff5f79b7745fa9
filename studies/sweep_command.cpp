#include "studies/sweep_command.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/output_files.h"
#include "studies/shell_quote.h"
#include "studies/sweep_plan.h"

extern char** environ;

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct SweepArguments {
  std::string out, seeds;
  std::vector<std::string> configs{"default"};
  std::vector<std::string> sets;
  int jobs = 1, threads = 1, trials = 0;
  std::string emit = "local";
};

std::string slurpOrEmpty(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs `/bin/sh -c line` and waits; its exit status (128 + signal if killed).
int runShellLine(const std::string& line) {
  const char* argv[] = {"sh", "-c", line.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

std::string slurmScript(const fs::path& out, std::size_t runs, int jobs, int threads) {
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# A Slurm job array of this sweep: task i runs line i + 1 of commands.txt, the line\n"
    << "# `causact sweep --emit local` would run. Submit with: sbatch " << shellQuote((out / "sweep.sbatch").string())
    << "\n#SBATCH --job-name=causact-sweep\n"
    << "#SBATCH --array=0-" << runs - 1 << "%" << jobs << "\n"
    << "#SBATCH --cpus-per-task=" << threads << "\n"
    << "#SBATCH --output=" << (out / "slurm" / "%A_%a.out").string() << "\n"
    << "set -eu\n"
    << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shellQuote((out / "commands.txt").string()) << ")\n"
    << "exec /bin/sh -c \"$line\"\n";
  return s.str();
}

std::string parallelScript(const fs::path& out, int jobs) {
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# GNU parallel running this sweep's commands.txt, " << jobs << " at a time; run it again to\n"
    << "# resume: finished runs are skipped (their lines check), failed ones run again.\n"
    << "exec parallel --will-cite --jobs " << jobs << " --joblog " << shellQuote((out / "parallel.joblog").string())
    << " --resume-failed < " << shellQuote((out / "commands.txt").string()) << "\n";
  return s.str();
}

void runSweep(const SweepArguments& a) {
  SweepRequest r;
  r.out = a.out;
  r.seeds = parseSeedList(a.seeds);
  r.configs = a.configs;
  for (const std::string& s : a.sets) r.parameters.push_back(parseSweptParameter(s));
  r.threads = a.threads;
  r.trials = a.trials;
  std::error_code ec;
  r.binary = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw std::runtime_error("cannot find the causact executable: " + ec.message());
  std::vector<std::pair<std::string, std::string>> configFiles;
  const std::vector<SweepRun> runs = planSweep(r, configFiles);
  const fs::path out = fs::absolute(a.out);
  const std::string table = runsCsv(runs, r.parameters);
  // a directory holding this very sweep is resumed; any other non-empty one is refused
  if (fs::exists(out) && !fs::is_empty(out)) {
    if (!fs::exists(out / "runs.csv"))
      throw BadInput("--out: '" + a.out + "' holds files and is no sweep");
    if (slurpOrEmpty(out / "runs.csv") != table)
      throw BadInput("--out: '" + a.out + "' holds another sweep (its runs.csv differs)");
  }
  std::string commands;
  for (const SweepRun& run : runs) commands += run.command + "\n";
  fs::create_directories(out / "runs");
  for (const auto& [path, text] : configFiles) {
    fs::create_directories(fs::path(path).parent_path());
    writeFileAtomically(path, text);
  }
  writeFileAtomically((out / "runs.csv").string(), table);
  writeFileAtomically((out / "commands.txt").string(), commands);
  json parameters = json::array();
  for (const SweptParameter& p : r.parameters) {
    json values = json::array();
    for (const std::string& v : p.values) values.push_back(json::parse(v));
    parameters.push_back({{"key", p.key}, {"values", values}});
  }
  writeFileAtomically((out / "sweep.json").string(),
                      json{{"version", kVersion},
                           {"seeds", r.seeds},
                           {"configs", r.configs},
                           {"parameters", parameters},
                           {"threads_per_run", r.threads},
                           {"trials_per_cell", r.trials > 0 ? json(r.trials) : json(nullptr)},
                           {"jobs", a.jobs},
                           {"runs", runs.size()}}
                              .dump(2) + "\n");
  if (a.emit == "slurm") {
    fs::create_directories(out / "slurm");
    writeFileAtomically((out / "sweep.sbatch").string(), slurmScript(out, runs.size(), a.jobs, a.threads));
    std::cout << runs.size() << " runs; submit with: sbatch " << (out / "sweep.sbatch").string() << "\n";
    return;
  }
  if (a.emit == "parallel") {
    const fs::path script = out / "sweep.parallel.sh";
    writeFileAtomically(script.string(), parallelScript(out, a.jobs));
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    std::cout << runs.size() << " runs; run with: sh " << script.string() << "\n";
    return;
  }
  // local: --jobs workers take the lines in order; the job log records each
  std::mutex logLock;
  std::ofstream log(out / "joblog.tsv", std::ios::app);
  if (fs::file_size(out / "joblog.tsv") == 0) log << "run\tname\tstart_unix_s\tend_unix_s\twall_s\texit\tresult\n";
  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0};
  auto unix = [] {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  };
  auto work = [&] {
    for (std::size_t i; (i = next++) < runs.size();) {
      const SweepRun& run = runs[i];
      const bool complete = fs::exists(fs::path(run.dir) / "run.json");
      const double start = unix();
      const int code = complete ? 0 : runShellLine(run.command);
      const double end = unix();
      const bool ok = code == 0 && fs::exists(fs::path(run.dir) / "run.json");
      failed += ok ? 0 : 1;
      std::lock_guard<std::mutex> hold(logLock);
      log << run.index << '\t' << run.name << '\t' << std::fixed << std::setprecision(3) << start
          << '\t' << end << '\t' << end - start << '\t' << code << '\t'
          << (complete ? "skipped: complete" : ok ? "done" : "failed") << '\n'
          << std::flush;
      std::cout << "[" << i + 1 << "/" << runs.size() << "] " << run.name << ": "
                << (complete ? "complete already" : ok ? "done" : "FAILED (see " + run.dir + ".log)")
                << std::fixed << std::setprecision(1) << (complete ? "" : ", " + std::to_string(end - start).substr(0, 6) + " s")
                << "\n"
                << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < a.jobs; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed.load()) + " of " + std::to_string(runs.size()) +
                             " runs failed (joblog.tsv); run the same sweep again to redo them");
  std::cout << "all " << runs.size() << " runs complete in " << out.string() << "\n";
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto a = std::make_shared<SweepArguments>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Many curricula (configurations × parameter values × seeds) as one job: here, "
               "or as a Slurm job array or a GNU parallel command");
  cmd->add_option("--out", a->out, "Sweep directory (an existing one of the same sweep is resumed)")
      ->required();
  cmd->add_option("--seeds", a->seeds, "Seeds: A-B and single seeds, comma-separated (e.g. 101-120)")
      ->required();
  cmd->add_option("--config", a->configs, "Preset (default, smoke, paper) or configuration file; repeatable")
      ->capture_default_str();
  cmd->add_option("--set", a->sets, "KEY=V1,V2: a configuration key and its values; repeatable");
  cmd->add_option("--jobs", a->jobs, "Runs at once")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--threads", a->threads, "--threads of each curriculum")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--trials", a->trials,
                  "--trials of each curriculum: evaluation trials per cell (0: its default)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--emit", a->emit,
                  "local: run here; slurm: write sweep.sbatch; parallel: write sweep.parallel.sh")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm", "parallel"}));
  cmd->callback([a] { runSweep(*a); });
}

}  // namespace causact

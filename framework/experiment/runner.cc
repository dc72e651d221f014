#include "framework/experiment/runner.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/logging.h"
#include "framework/core/progress.h"
#include "framework/core/random.h"
#include "framework/core/safe_path.h"
#include "framework/experiment/mpi_transport.h"

namespace rpd::experiment {

namespace fs = std::filesystem;

std::uint64_t TrialSeed(const Experiment& experiment, const Cell& cell, int trial) {
  return core::DeriveSeed(experiment.base.seed, fmt::format("{}/trial/{}", cell.key, trial),
                          "trial");
}

std::string DatabasePath(const RunOptions& options) {
  if (options.shard_count > 1) {
    return core::JoinUnder(
        options.results_dir,
        fmt::format("shard-{}-of-{}.sqlite", options.shard_index, options.shard_count), "shard");
  }
  return core::JoinUnder(options.results_dir, "results.sqlite", "database");
}

namespace {

struct TrialRef {
  int cell;
  int trial;
};

// ---- the test-only trial hook (RPD_TEST_TRIAL_HOOK, see runner.h) ----

struct TrialHook {
  int cell = -1;  // -1: any
  int trial = -1;
  double sleep_seconds = 0.0;
  std::int64_t allocate_mib = 0;
};

std::vector<TrialHook> ReadTrialHooks() {
  const char* text = std::getenv("RPD_TEST_TRIAL_HOOK");
  std::vector<TrialHook> hooks;
  if (!text || !*text) return hooks;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto fail = [&] {
      throw ConfigError(fmt::format(
          "RPD_TEST_TRIAL_HOOK: expected CELL/TRIAL:sleep=SECONDS or CELL/TRIAL:allocate=MIB "
          "(CELL, TRIAL: numbers or *), comma-separated; got '{}'",
          item));
    };
    const auto slash = item.find('/'), colon = item.find(':'), equals = item.find('=');
    if (slash == std::string::npos || colon == std::string::npos || equals == std::string::npos ||
        !(slash < colon && colon < equals)) {
      fail();
    }
    const auto number = [&](const std::string& t) -> int {
      if (t == "*") return -1;
      if (t.empty() ||
          !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
        fail();
      return std::stoi(t);
    };
    TrialHook h;
    h.cell = number(item.substr(0, slash));
    h.trial = number(item.substr(slash + 1, colon - slash - 1));
    const std::string action = item.substr(colon + 1, equals - colon - 1);
    const std::string value = item.substr(equals + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(v >= 0.0) || v > 1e6) fail();
    if (action == "sleep") {
      h.sleep_seconds = v;
    } else if (action == "allocate") {
      h.allocate_mib = static_cast<std::int64_t>(v);
    } else {
      fail();
    }
    hooks.push_back(h);
  }
  return hooks;
}

void ApplyTrialHooks(const std::vector<TrialHook>& hooks, int cell, int trial) {
  for (const TrialHook& h : hooks) {
    if ((h.cell >= 0 && h.cell != cell) || (h.trial >= 0 && h.trial != trial)) continue;
    if (h.sleep_seconds > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(h.sleep_seconds));
    if (h.allocate_mib > 0) {
      // touch every page so that it counts as resident; volatile so that it is not elided
      std::vector<std::unique_ptr<char[]>> blocks;
      constexpr std::size_t kBlock = std::size_t{16} << 20;
      for (std::int64_t done = 0; done < h.allocate_mib; done += 16) {
        blocks.emplace_back(new char[kBlock]);
        volatile char* p = blocks.back().get();
        for (std::size_t i = 0; i < kBlock; i += 4096) p[i] = static_cast<char>(i);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
  }
}

// ---- SIGINT / SIGTERM ----

std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_signals_installed{false};
char g_first_message[2][256];
std::size_t g_first_length[2] = {0, 0};
char g_abandon_message[2][4096];
std::size_t g_abandon_length[2] = {0, 0};

int SignalSlot(int sig) { return sig == SIGINT ? 0 : 1; }

extern "C" void OnStopSignal(int sig) {
  int expected = 0;
  const int slot = SignalSlot(sig);
  if (g_stop_signal.compare_exchange_strong(expected, sig)) {
    [[maybe_unused]] const ssize_t n = ::write(2, g_first_message[slot], g_first_length[slot]);
    return;
  }
  // the second signal: abandon the running trials (each stored trial is its own transaction,
  // so the database stays consistent whatever is being written)
  [[maybe_unused]] const ssize_t n = ::write(2, g_abandon_message[slot], g_abandon_length[slot]);
  ::_exit(128 + sig);
}

void CopyMessage(const std::string& text, char* out, std::size_t capacity, std::size_t* length) {
  *length = std::min(text.size(), capacity - 1);
  std::memcpy(out, text.data(), *length);
  out[*length] = '\0';
}

// installs the handlers for the lifetime of a run (when enabled), restores the old ones after
class StopSignals {
 public:
  StopSignals(bool enabled, const std::string& rerun_command) : enabled_(enabled) {
    g_stop_signal = 0;
    if (!enabled_) return;
    RPD_DEMAND(!g_signals_installed.exchange(true), "one run at a time handles signals");
    const std::string rerun =
        rerun_command.empty() ? "" : fmt::format("rpd run: rerun to finish: {}\n", rerun_command);
    for (int sig : {SIGINT, SIGTERM}) {
      const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
      const int slot = SignalSlot(sig);
      CopyMessage(fmt::format("\nrpd run: {}: no new trials; the running ones finish and are "
                              "stored (signal again to abandon them)\n",
                              name),
                  g_first_message[slot], sizeof g_first_message[slot], &g_first_length[slot]);
      CopyMessage(fmt::format("\nrpd run: {} again: the running trials are abandoned (not "
                              "stored; they run again on resume); every stored trial is kept\n{}",
                              name, rerun),
                  g_abandon_message[slot], sizeof g_abandon_message[slot], &g_abandon_length[slot]);
    }
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    // a signal the caller ignores stays ignored (a shell's background job ignores SIGINT)
    ::sigaction(SIGINT, nullptr, &old_int_);
    ::sigaction(SIGTERM, nullptr, &old_term_);
    if (old_int_.sa_handler != SIG_IGN) ::sigaction(SIGINT, &action, nullptr);
    if (old_term_.sa_handler != SIG_IGN) ::sigaction(SIGTERM, &action, nullptr);
  }
  ~StopSignals() {
    if (!enabled_) return;
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    g_signals_installed = false;
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  bool enabled_;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

bool StopRequested() { return g_stop_signal.load() != 0; }

// ---- running trials ----

TrialResult RunCatching(const TrialFunction& run_trial, const std::vector<TrialHook>& hooks,
                        const Cell& cell, int trial, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  TrialResult result;
  try {
    ApplyTrialHooks(hooks, cell.index, trial);
    result = run_trial(cell, trial, seed);
  } catch (const std::exception& e) {
    result = TrialResult{};
    result.crashed = true;
    result.error = e.what();
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void LogCrash(const Cell& cell, int trial, const TrialResult& result) {
  if (result.crashed) {
    core::Logger().error("cell {} ({}) trial {} crashed: {}", cell.index, cell.key, trial,
                         result.error);
  }
}

using StoreFunction = std::function<void(const TrialRef&, std::uint64_t, const TrialResult&)>;

// runs `todo` on `jobs` threads; `store` is called under a lock as each trial finishes; stops
// taking trials when a stop signal arrived
void RunOnThreads(const Experiment& experiment, const std::vector<TrialRef>& todo,
                  const TrialFunction& run_trial, const std::vector<TrialHook>& hooks, int jobs,
                  const StoreFunction& store, core::Progress* progress) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr store_error;
  const auto worker = [&] {
    for (;;) {
      if (StopRequested()) return;
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      const TrialRef ref = todo[i];
      const Cell& cell = experiment.cells[static_cast<std::size_t>(ref.cell)];
      const std::uint64_t seed = TrialSeed(experiment, cell, ref.trial);
      const TrialResult result = RunCatching(run_trial, hooks, cell, ref.trial, seed);
      LogCrash(cell, ref.trial, result);
      std::lock_guard<std::mutex> lock(mutex);
      if (store_error) return;
      try {
        store(ref, seed, result);
      } catch (...) {
        store_error = std::current_exception();
        next = todo.size();
      }
      if (progress) progress->Advance();
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (store_error) std::rethrow_exception(store_error);
}

// ---- child processes (with limits) ----

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// resident bytes of `pid` (0 when it cannot be read: the process is gone)
std::int64_t ResidentBytes(pid_t pid) {
  std::ifstream in(fmt::format("/proc/{}/statm", pid));
  long long size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return static_cast<std::int64_t>(resident) * ::sysconf(_SC_PAGESIZE);
}

std::string FormatBytes(std::int64_t bytes) {
  if (bytes % (std::int64_t{1} << 30) == 0) return fmt::format("{}G", bytes >> 30);
  if (bytes % (std::int64_t{1} << 20) == 0) return fmt::format("{}M", bytes >> 20);
  return fmt::format("{}", bytes);
}

struct Worker {
  pid_t pid = -1;
  int commands = -1;  // parent -> child: "INDEX\n"
  int results = -1;   // child -> parent: "INDEX LENGTH\n" + JSON
  std::string buffer;
  long job = -1;  // index into todo of the running trial, -1 when idle
  std::chrono::steady_clock::time_point started;
  std::string killed_for;  // the error the parent recorded when it killed the worker
  std::set<int> cells;     // cells it ran (their models are in its cache)
};

// a worker's life: read trial indices, run them, send results; _exit at end of input
[[noreturn]] void WorkerMain(int commands, int results, pid_t parent, const Experiment& experiment,
                             const std::vector<TrialRef>& todo, const TrialFunction& run_trial,
                             const std::vector<TrialHook>& hooks) {
  ::signal(SIGINT, SIG_IGN);  // the parent decides what a signal means
  ::signal(SIGTERM, SIG_IGN);
  ::signal(SIGPIPE, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  std::string line;
  for (;;) {
    char c = 0;
    const ssize_t n = ::read(commands, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(0);
    if (c != '\n') {
      line += c;
      continue;
    }
    const std::size_t index = std::stoul(line);
    line.clear();
    const TrialRef ref = todo.at(index);
    const Cell& cell = experiment.cells[static_cast<std::size_t>(ref.cell)];
    const TrialResult result =
        RunCatching(run_trial, hooks, cell, ref.trial, TrialSeed(experiment, cell, ref.trial));
    const std::string json = TrialResultToJson(result);
    const std::string message = fmt::format("{} {}\n{}", index, json.size(), json);
    if (!WriteAll(results, message.data(), message.size())) ::_exit(1);
  }
}

class ProcessPool {
 public:
  ProcessPool(const Experiment& experiment, const std::vector<TrialRef>& todo,
              const TrialFunction& run_trial, const std::vector<TrialHook>& hooks,
              const RunOptions& options)
      : experiment_(experiment),
        todo_(todo),
        run_trial_(run_trial),
        hooks_(hooks),
        options_(options) {}

  ~ProcessPool() {
    for (Worker& w : workers_) {
      if (w.pid > 0) ::kill(w.pid, SIGKILL);
      Close(w);
      if (w.pid > 0) ::waitpid(w.pid, nullptr, 0);
    }
  }
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  void Run(int jobs, const StoreFunction& store, core::Progress* progress) {
    for (std::size_t i = 0; i < todo_.size(); ++i) {
      queues_[todo_[i].cell].push_back(static_cast<long>(i));
    }
    left_ = todo_.size();
    workers_.resize(
        static_cast<std::size_t>(std::max(1, std::min<int>(jobs, static_cast<int>(todo_.size())))));
    while (true) {
      const bool stop = StopRequested();
      for (Worker& w : workers_) {
        if (w.job >= 0) continue;
        if (!stop && left_ > 0) {
          if (w.pid < 0) Spawn(&w);
          Dispatch(&w);
        } else if (w.pid > 0) {
          Retire(&w);
        }
      }
      const bool busy =
          std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.job >= 0; });
      if (!busy) break;
      Wait(store, progress);
    }
  }

 private:
  void Close(Worker& w) {
    if (w.commands >= 0) ::close(w.commands);
    if (w.results >= 0) ::close(w.results);
    w.commands = w.results = -1;
  }

  void Spawn(Worker* w) {
    int to_child[2], from_child[2];
    if (::pipe(to_child) != 0) throw IoError(fmt::format("pipe: {}", std::strerror(errno)));
    if (::pipe(from_child) != 0) {
      ::close(to_child[0]);
      ::close(to_child[1]);
      throw IoError(fmt::format("pipe: {}", std::strerror(errno)));
    }
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw IoError(fmt::format("fork: {}", std::strerror(errno)));
    if (pid == 0) {
      // the other workers' pipe ends stay with the parent (or their end of input never comes)
      for (Worker& other : workers_) Close(other);
      ::close(to_child[1]);
      ::close(from_child[0]);
      WorkerMain(to_child[0], from_child[1], parent, experiment_, todo_, run_trial_, hooks_);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    w->pid = pid;
    w->commands = to_child[1];
    w->results = from_child[0];
    w->buffer.clear();
    w->cells.clear();
    w->killed_for.clear();
  }

  // the next trial for `w`: one of a cell it already ran, else of a cell no worker ran, else any
  // (each queue in trial order, the earliest first)
  long Next(const Worker& w) {
    int best = -1;
    for (int pass = 0; pass < 3 && best < 0; ++pass) {
      for (const auto& [cell, queue] : queues_) {
        if (queue.empty()) continue;
        bool eligible = true;
        if (pass == 0) eligible = w.cells.count(cell) > 0;
        if (pass == 1) {
          eligible = std::none_of(workers_.begin(), workers_.end(),
                                  [&](const Worker& o) { return o.cells.count(cell) > 0; });
        }
        if (eligible && (best < 0 || queue.front() < queues_[best].front())) best = cell;
      }
    }
    RPD_DEMAND(best >= 0, "a trial is left to dispatch");
    const long job = queues_[best].front();
    queues_[best].pop_front();
    --left_;
    return job;
  }

  void Dispatch(Worker* w) {
    w->job = Next(*w);
    w->cells.insert(todo_[static_cast<std::size_t>(w->job)].cell);
    w->started = std::chrono::steady_clock::now();
    const std::string command = fmt::format("{}\n", w->job);
    // a worker that died idle shows up as a failed write: its death is handled in Wait
    WriteAll(w->commands, command.data(), command.size());
  }

  // closes the input of an idle worker, which then exits
  void Retire(Worker* w) {
    Close(*w);
    ::waitpid(w->pid, nullptr, 0);
    w->pid = -1;
  }

  void Finish(Worker* w, TrialResult result, const StoreFunction& store, core::Progress* progress) {
    const TrialRef ref = todo_[static_cast<std::size_t>(w->job)];
    const Cell& cell = experiment_.cells[static_cast<std::size_t>(ref.cell)];
    w->job = -1;
    LogCrash(cell, ref.trial, result);
    store(ref, TrialSeed(experiment_, cell, ref.trial), result);
    if (progress) progress->Advance();
  }

  // a worker's death (end of its output): its running trial, if any, is recorded as crashed
  void Died(Worker* w, const StoreFunction& store, core::Progress* progress) {
    int status = 0;
    ::waitpid(w->pid, &status, 0);
    Close(*w);
    w->pid = -1;
    if (w->job < 0) return;
    TrialResult result;
    result.crashed = true;
    if (!w->killed_for.empty()) {
      result.error = w->killed_for;
    } else if (WIFSIGNALED(status)) {
      result.error = fmt::format("the trial's process died: {}", ::strsignal(WTERMSIG(status)));
    } else {
      result.error = fmt::format("the trial's process exited with code {} before its result",
                                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w->started).count();
    Finish(w, std::move(result), store, progress);
  }

  // complete messages in w's buffer: "INDEX LENGTH\n" + LENGTH bytes of JSON
  void Parse(Worker* w, const StoreFunction& store, core::Progress* progress) {
    for (;;) {
      const auto newline = w->buffer.find('\n');
      if (newline == std::string::npos) return;
      long index = -1;
      std::size_t length = 0;
      std::istringstream header(w->buffer.substr(0, newline));
      header >> index >> length;
      RPD_DEMAND(header && index == w->job, "a worker answers the trial it was given");
      if (w->buffer.size() < newline + 1 + length) return;
      TrialResult result = TrialResultFromJson(w->buffer.substr(newline + 1, length));
      w->buffer.erase(0, newline + 1 + length);
      Finish(w, std::move(result), store, progress);
    }
  }

  // waits up to 50 ms for results, then enforces the limits
  void Wait(const StoreFunction& store, core::Progress* progress) {
    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    for (Worker& w : workers_) {
      if (w.job < 0) continue;
      fds.push_back({w.results, POLLIN, 0});
      owners.push_back(&w);
    }
    const int ready = ::poll(fds.data(), fds.size(), 50);
    if (ready < 0 && errno != EINTR) throw IoError(fmt::format("poll: {}", std::strerror(errno)));
    for (std::size_t i = 0; ready > 0 && i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker* w = owners[i];
      char chunk[65536];
      const ssize_t n = ::read(w->results, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w->buffer.append(chunk, static_cast<std::size_t>(n));
        Parse(w, store, progress);
      } else {
        Died(w, store, progress);
      }
    }
    const auto now = std::chrono::steady_clock::now();
    for (Worker& w : workers_) {
      if (w.job < 0 || !w.killed_for.empty()) continue;
      const double seconds = std::chrono::duration<double>(now - w.started).count();
      if (options_.max_trial_seconds > 0 && seconds > options_.max_trial_seconds) {
        w.killed_for = fmt::format(
            "{}the trial ran longer than --max-trial-seconds {} and was "
            "stopped",
            kTimeoutError, options_.max_trial_seconds);
      } else if (options_.max_trial_memory > 0 &&
                 ResidentBytes(w.pid) > options_.max_trial_memory) {
        w.killed_for = fmt::format(
            "{}the trial's process grew past --max-trial-memory {} "
            "resident and was stopped",
            kMemoryError, FormatBytes(options_.max_trial_memory));
      }
      if (!w.killed_for.empty()) ::kill(w.pid, SIGKILL);
    }
  }

  const Experiment& experiment_;
  const std::vector<TrialRef>& todo_;
  const TrialFunction& run_trial_;
  const std::vector<TrialHook>& hooks_;
  const RunOptions& options_;
  std::vector<Worker> workers_;
  std::map<int, std::deque<long>> queues_;  // per cell, indices into todo_
  std::size_t left_ = 0;
};

// runs `todo` in `jobs` child processes held to the options' limits
void RunInChildren(const Experiment& experiment, const std::vector<TrialRef>& todo,
                   const TrialFunction& run_trial, const std::vector<TrialHook>& hooks,
                   const RunOptions& options, int jobs, const StoreFunction& store,
                   core::Progress* progress) {
  if (todo.empty()) return;
  // a write to a worker that just died must not end this process
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, &old);
  try {
    ProcessPool pool(experiment, todo, run_trial, hooks, options);
    pool.Run(jobs, store, progress);
  } catch (...) {
    ::sigaction(SIGPIPE, &old, nullptr);
    throw;
  }
  ::sigaction(SIGPIPE, &old, nullptr);
}

}  // namespace

std::int64_t ParseMemorySize(const std::string& text, std::string_view what) {
  const auto fail = [&] {
    throw ConfigError(
        fmt::format("{}: expected a memory size such as 512M, 2G or 1.5GiB (at least 1M); got '{}'",
                    what, text));
  };
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(value > 0) || !std::isfinite(value)) fail();
  std::string suffix(end);
  for (const char* tail : {"iB", "B"}) {
    const std::string t(tail);
    if (suffix.size() >= t.size() && suffix.compare(suffix.size() - t.size(), t.size(), t) == 0) {
      suffix.erase(suffix.size() - t.size());
      break;
    }
  }
  double scale = 1;
  if (suffix == "K" || suffix == "k") {
    scale = 1024.0;
  } else if (suffix == "M" || suffix == "m") {
    scale = 1024.0 * 1024;
  } else if (suffix == "G" || suffix == "g") {
    scale = 1024.0 * 1024 * 1024;
  } else if (suffix == "T" || suffix == "t") {
    scale = 1024.0 * 1024 * 1024 * 1024;
  } else if (!suffix.empty()) {
    fail();
  }
  const double bytes = value * scale;
  if (bytes < 1024.0 * 1024 || bytes > 9e18) fail();
  return static_cast<std::int64_t>(bytes);
}

RunSummary RunExperiment(const Experiment& experiment, const TrialFunction& run_trial,
                         const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw ConfigError(fmt::format("--shard: expected I/N with 0 <= I < N; got {}/{}",
                                  options.shard_index, options.shard_count));
  }
  if (options.max_trial_seconds < 0 || !std::isfinite(options.max_trial_seconds)) {
    throw ConfigError(fmt::format("--max-trial-seconds: expected a number > 0; got {}",
                                  options.max_trial_seconds));
  }
  if (options.max_trial_memory < 0) {
    throw ConfigError(
        fmt::format("--max-trial-memory: expected a size > 0; got {}", options.max_trial_memory));
  }
  const MpiContext mpi = MpiContext::Get();
  if (mpi.size > 1 && options.shard_count > 1) {
    throw ConfigError("--shard: cannot be combined with an MPI run");
  }
  const std::vector<TrialHook> hooks = ReadTrialHooks();
  const bool limited = options.max_trial_seconds > 0 || options.max_trial_memory > 0;
  RunSummary summary;
  summary.database = DatabasePath(options);
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  // this process's share of the global (cell-major) trial order
  std::vector<TrialRef> share;
  int global = 0;
  for (const Cell& cell : experiment.cells) {
    for (int t = 0; t < cell.config.trials; ++t, ++global) {
      const int owner_count = mpi.size > 1 ? mpi.size : options.shard_count;
      const int owner_index = mpi.size > 1 ? mpi.rank : options.shard_index;
      if (global % owner_count == owner_index) share.push_back({cell.index, t});
    }
  }

  std::unique_ptr<ResultsDb> db;
  std::string finished_text;
  if (mpi.rank == 0) {
    // every path is checked before anything is written
    const std::string config_path = core::JoinUnder(options.results_dir, "config.yaml", "config");
    const std::string cells_dir = core::JoinUnder(options.results_dir, "cells", "cells");
    std::vector<std::string> cell_paths;
    for (const Cell& cell : experiment.cells) {
      cell_paths.push_back(
          core::JoinUnder(options.results_dir, fmt::format("cells/{}.yaml", cell.index), "cell"));
    }
    fs::create_directories(options.results_dir);
    if (options.fresh) {
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(summary.database + suffix);
    }
    db = std::make_unique<ResultsDb>(summary.database);
    db->InitializeOrCheck(experiment, options.provenance);
    // the config as given, and each cell's resolved config, beside the results; a resumed run
    // leaves them alone when they did not change (a kill then leaves no temporary beside them)
    core::WriteFileIfChanged(config_path, experiment.text);
    fs::create_directories(cells_dir);
    for (const Cell& cell : experiment.cells) {
      core::WriteFileIfChanged(
          cell_paths[static_cast<std::size_t>(cell.index)],
          fmt::format("# cell {}: {}\n{}", cell.index, cell.key, cell.resolved_yaml));
    }
    for (const auto& [c, t] : db->FinishedTrials()) finished_text += fmt::format("{} {}\n", c, t);
  }
  finished_text = mpi.Broadcast(finished_text);
  std::set<std::pair<int, int>> finished;
  {
    std::istringstream in(finished_text);
    int c = 0, t = 0;
    while (in >> c >> t) finished.emplace(c, t);
  }

  std::vector<TrialRef> todo;
  for (const TrialRef& r : share) {
    if (finished.count({r.cell, r.trial})) {
      ++summary.skipped;
    } else {
      todo.push_back(r);
    }
  }
  summary.total = static_cast<int>(share.size());
  // trial-major order: concurrent workers start different cells, whose segmenter models (trained
  // once per cell and shared by its trials through the pipeline cache) then train in parallel;
  // cell-major order made the second worker wait for the first's training (segmenters.yaml ran
  // slower with 2 jobs than with 1). Results do not depend on the order (per-trial seeds).
  std::stable_sort(todo.begin(), todo.end(), [](const TrialRef& a, const TrialRef& b) {
    return std::make_pair(a.trial, a.cell) < std::make_pair(b.trial, b.cell);
  });

  std::unique_ptr<core::Progress> progress;
  if (options.progress && mpi.rank == 0) {
    progress = std::make_unique<core::Progress>(static_cast<std::int64_t>(todo.size()),
                                                experiment.base.name);
  }
  const auto count = [&](const TrialResult& result) {
    if (!result.crashed) return;
    ++summary.crashed;
    if (result.error.rfind(kTimeoutError, 0) == 0) ++summary.timed_out;
    if (result.error.rfind(kMemoryError, 0) == 0) ++summary.out_of_memory;
  };
  const auto store = [&](const TrialRef& ref, std::uint64_t seed, const TrialResult& result) {
    ++summary.ran;
    count(result);
    if (db) {
      db->StoreTrial(ref.cell, ref.trial, seed, result);
    } else {
      mpi.SendResult(ref.cell, ref.trial, seed, TrialResultToJson(result));
    }
  };
  const auto run_share = [&](const StoreFunction& store_one) {
    if (limited) {
      RunInChildren(experiment, todo, run_trial, hooks, options, jobs, store_one, progress.get());
    } else {
      RunOnThreads(experiment, todo, run_trial, hooks, jobs, store_one, progress.get());
    }
  };
  // mpirun owns the signals of its ranks
  const StopSignals signals(options.handle_signals && mpi.size == 1, options.rerun_command);

  if (mpi.size > 1 && mpi.rank == 0) {
    // rank 0 runs its own share on worker threads while its main thread receives the others'
    int expected_remote = 0;
    {
      int g = 0;
      for (const Cell& cell : experiment.cells) {
        for (int t = 0; t < cell.config.trials; ++t, ++g) {
          if (g % mpi.size != 0 && !finished.count({cell.index, t})) ++expected_remote;
        }
      }
    }
    std::mutex db_mutex;
    std::exception_ptr local_error;
    std::thread local([&] {
      try {
        run_share([&](const TrialRef& r, std::uint64_t s, const TrialResult& res) {
          std::lock_guard<std::mutex> lock(db_mutex);
          store(r, s, res);
        });
      } catch (...) {
        local_error = std::current_exception();
      }
    });
    for (int i = 0; i < expected_remote; ++i) {
      const MpiContext::Received msg = mpi.ReceiveResult();
      const TrialResult result = TrialResultFromJson(msg.json);
      std::lock_guard<std::mutex> lock(db_mutex);
      db->StoreTrial(msg.cell, msg.trial, msg.seed, result);
      count(result);
    }
    local.join();
    if (local_error) std::rethrow_exception(local_error);
  } else {
    run_share(store);
  }
  if (progress) progress->Finish();
  summary.stopped_by = g_stop_signal.load();
  summary.not_run = static_cast<int>(todo.size()) - summary.ran;
  mpi.Barrier();
  return summary;
}

int MergeShards(const std::string& results_dir) {
  // shard-I-of-N.sqlite (parsed by hand: GCC 12 warns falsely inside std::regex under ASan)
  const auto shard_count_of = [](const std::string& name) -> int {
    const std::string prefix = "shard-", middle = "-of-", suffix = ".sqlite";
    if (name.rfind(prefix, 0) != 0 || name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      return -1;
    }
    const std::string core =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    const auto at = core.find(middle);
    if (at == std::string::npos || at == 0) return -1;
    const std::string index = core.substr(0, at), count = core.substr(at + middle.size());
    const auto digits = [](const std::string& t) {
      return !t.empty() &&
             std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    return digits(index) && digits(count) ? std::stoi(count) : -1;
  };
  std::vector<std::string> shards;
  int count = -1;
  if (fs::is_directory(results_dir)) {
    for (const auto& entry : fs::directory_iterator(results_dir)) {
      const int n = shard_count_of(entry.path().filename().string());
      if (n < 0) continue;
      if (count >= 0 && n != count) {
        throw DataError(
            fmt::format("{}: shard files of different counts ({} and {})", results_dir, count, n));
      }
      count = n;
      shards.push_back(entry.path().string());
    }
  }
  if (shards.empty()) {
    throw IoError(fmt::format("{}: no shard-I-of-N.sqlite files to merge", results_dir));
  }
  std::sort(shards.begin(), shards.end());
  const std::string target = core::JoinUnder(results_dir, "results.sqlite", "merged database");
  ResultsDb out(target);
  int copied = 0;
  for (const std::string& shard : shards) {
    const ResultsDb in(shard, true);
    out.InitializeFrom(in);
    copied += out.MergeFrom(in);
  }
  return copied;
}

bool UnderMpi() { return MpiContext::Get().size > 1; }

}  // namespace rpd::experiment

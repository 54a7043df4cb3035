// The worker pool of the --batch modes (pamor retarget --batch, pamor check --batch): a list of
// jobs, N worker threads, and every job's result or error, in job order.
//
// The rules, the same for every command that uses it:
//  - Jobs are taken in order by `threads` workers (at most one per job); the calling thread is one
//    of them. Results come back in job order whatever the number of workers.
//  - A worker's state (e.g. a MuJoCo model, which is per thread) is made by make_state(k) on the
//    calling thread, one worker after another, before any job runs; if that throws, nothing runs
//    and the exception propagates.
//  - A job that throws a std::exception fails alone: its message is recorded as its error (and,
//    with a progress label, printed on stderr), and the other jobs go on. Anything else thrown
//    stops the batch: no new job starts, and it is rethrown on the calling thread once all workers
//    have stopped.
//  - Exit status: BatchResult::exit_status() is 0 when every job succeeded and 1 when any failed.
//    A command that treats some bad inputs as an outcome rather than a failure (pamor check records
//    an unreadable clip as dropped) returns that outcome from its job instead of throwing.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace pamor::cli {

struct BatchOptions {
  std::size_t threads = 1;  ///< workers asked for (>= 1); fewer when there are fewer jobs
  std::string progress;     ///< e.g. "pamor retarget": progress and job errors on stderr; empty: silent
  std::string unit = "jobs";  ///< what a job is, in the progress line ("clips")
};

template <class Result> struct JobOutcome {
  std::optional<Result> result;  ///< set when the job succeeded
  std::string error;             ///< why it failed, otherwise
  bool ok() const { return result.has_value(); }
};

template <class Result> struct BatchResult {
  std::vector<JobOutcome<Result>> jobs;  ///< in job order
  std::size_t threads = 0;               ///< workers that ran
  std::size_t failed = 0;                ///< jobs without a result
  double wall_s = 0.0;                   ///< from the first job's start to the last one's end
  int exit_status() const { return failed == 0 ? 0 : 1; }
};

/// Runs run(i, state) for i in [0, jobs) on workers, each with the state make_state(k) made for it.
template <class Result, class MakeState, class Run>
BatchResult<Result> run_jobs_with_state(std::size_t jobs, const BatchOptions& opt, MakeState&& make_state, Run&& run) {
  BatchResult<Result> out;
  out.jobs.resize(jobs);
  out.threads = std::max<std::size_t>(1, std::min(opt.threads, jobs));
  using State = decltype(make_state(std::size_t(0)));
  std::vector<State> states;
  states.reserve(out.threads);
  for (std::size_t k = 0; k < out.threads; ++k) states.push_back(make_state(k));

  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards finished, fatal and stderr
  std::size_t finished = 0;
  std::exception_ptr fatal;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&](State& state) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs) return;
      JobOutcome<Result>& o = out.jobs[i];
      try {
        o.result.emplace(run(i, state));
      } catch (const std::exception& e) {
        o.error = e.what();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!fatal) fatal = std::current_exception();
        next = jobs;  // no new job starts
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (opt.progress.empty()) continue;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = double(finished) / std::max(s, 1e-9);
      std::fprintf(stderr, "\r%s: %zu/%zu %s, %.1f %s/s, ETA %.0f s   ", opt.progress.c_str(), finished, jobs, opt.unit.c_str(), rate,
                   opt.unit.c_str(), double(jobs - finished) / rate);
      if (!o.ok()) std::fprintf(stderr, "\n%s: %s\n", opt.progress.c_str(), o.error.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < out.threads; ++k) pool.emplace_back(worker, std::ref(states[k]));
  worker(states[0]);
  for (std::thread& t : pool) t.join();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!opt.progress.empty() && jobs > 0) std::fprintf(stderr, "\n");
  if (fatal) std::rethrow_exception(fatal);
  for (const JobOutcome<Result>& o : out.jobs) out.failed += o.ok() ? 0 : 1;
  return out;
}

/// The same for jobs that need no per-worker state: run(i).
template <class Result, class Run> BatchResult<Result> run_jobs(std::size_t jobs, const BatchOptions& opt, Run&& run) {
  struct NoState {};
  return run_jobs_with_state<Result>(jobs, opt, [](std::size_t) { return NoState{}; },
                                      [&](std::size_t i, NoState&) { return run(i); });
}

}  // namespace pamor::cli

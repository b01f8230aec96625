// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/nlp/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace mcdpr::nlp {
namespace {

// How long a worker spins for the next evaluation before it sleeps.
constexpr std::chrono::microseconds kSpin(2000);

inline void Pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// One evaluation at a time: Run hands its blocks to the workers and takes blocks itself. The
// generation is odd while Run sets a job up and even while the job is live. A worker touches a
// job only between its busy_ increment and decrement, and only after it has seen the job's even
// generation again past that increment; Run sets a job up only after making the generation odd
// and seeing busy_ at zero. (Both sides write one atomic and then read the other, sequentially
// consistent: at least one of them sees the other's write.)
class Workers {
 public:
  // As many of `workers` as the system lets the process start: a thread that cannot be created
  // (an address-space or process limit) leaves the work to the others. The numbers do not depend
  // on the count, so fewer workers change only the time. They start in the body, once every
  // member they read is made.
  explicit Workers(int workers) {
    threads_ = StartThreads(workers, [this] { Work(); });
  }
  ~Workers() {
    {
      std::lock_guard lock(sleep_mutex_);
      stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  int size() const { return static_cast<int>(threads_.size()); }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  void Run(int count, const std::function<void(int)>& body) {
    std::lock_guard turn(run_mutex_);
    generation_.fetch_add(1);  // odd: no worker enters
    while (busy_.load() != 0) Pause();
    body_ = &body;
    count_ = count;
    error_ = nullptr;
    error_block_ = std::numeric_limits<int>::max();
    done_.store(0);
    next_.store(0);
    generation_.fetch_add(1);  // even: the job is live
    {
      std::lock_guard lock(sleep_mutex_);
      if (sleepers_ > 0) wake_.notify_all();
    }
    Take();
    while (done_.load() != count) Pause();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void Take() {
    for (int b; (b = next_.fetch_add(1)) < count_;) {
      try {
        (*body_)(b);
      } catch (...) {
        // The lowest block's error, whichever thread met it first.
        std::lock_guard lock(error_mutex_);
        if (b < error_block_) error_ = std::current_exception(), error_block_ = b;
      }
      done_.fetch_add(1);
    }
  }

  void Work() {
    std::uint64_t seen = generation_.load();
    const auto live = [&] {
      const std::uint64_t g = generation_.load();
      return g != seen && g % 2 == 0;
    };
    for (;;) {
      const auto until = std::chrono::steady_clock::now() + kSpin;
      for (int spins = 1; !live(); ++spins) {
        if (stop_.load()) return;
        Pause();
        if (spins % 256 == 0 && std::chrono::steady_clock::now() > until) {
          std::unique_lock lock(sleep_mutex_);
          ++sleepers_;
          wake_.wait(lock, [&] { return stop_.load() || live(); });
          --sleepers_;
          if (stop_.load()) return;
        }
      }
      seen = generation_.load();
      busy_.fetch_add(1);
      if (generation_.load() == seen && seen % 2 == 0) Take();
      busy_.fetch_sub(1);
    }
  }

  std::vector<std::thread> threads_;
  std::mutex run_mutex_;  // one Run at a time
  // The job: valid while its generation is current and Run has not returned.
  const std::function<void(int)>* body_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0}, done_{0}, busy_{0};
  std::atomic<std::uint64_t> generation_{0};
  std::mutex error_mutex_;
  std::exception_ptr error_;
  int error_block_ = 0;
  // Sleeping workers wait on wake_ for a new generation or the end.
  std::mutex sleep_mutex_;
  std::condition_variable wake_;
  int sleepers_ = 0;
  std::atomic<bool> stop_{false};  // set under sleep_mutex_, read while spinning too
};

}  // namespace

std::vector<std::thread> StartThreads(int count, const std::function<void()>& body) {
  std::vector<std::thread> threads;
  threads.reserve(std::max(0, count));
  try {
    for (int t = 0; t < count; ++t) threads.emplace_back(body);
  } catch (const std::system_error&) {
    // Not rethrown: the threads already started serve.
  }
  return threads;
}

int ThreadsOrCores(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

BlockRunner ThreadedBlockRunner(int threads) {
  if (threads <= 1) return {};
  auto workers = std::make_shared<Workers>(threads - 1);
  if (workers->size() == 0) return {};
  return [workers](int count, const std::function<void(int)>& body) { workers->Run(count, body); };
}

}  // namespace mcdpr::nlp

#pragma once
// Persistent worker threads for stepping N independent environments (private to the env module).
//
// Why not `omp parallel for`: every VecEnv::step is one short parallel region (0.1–1 ms), and
// with dynamic scheduling an environment's world moves between cores from step to step, so its
// Bullet state (tens of kB) is re-fetched from the other core's cache. Here thread k owns the
// fixed shard [k·n/T, (k+1)·n/T) and steps it first, front to back; a thread that is done takes
// the remaining items of another shard from its back end, so one slow world (contacts, a reset)
// does not leave the other core idle. Which thread runs item i never changes what item i
// computes, so results do not depend on the thread count or on the timing.
// Waiting threads spin briefly (a step follows within microseconds during data collection) and
// then sleep on a condition variable (PPO updates, evaluation), so idle pools cost no CPU.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace selfmodel {

class ShardPool {
 public:
  /// `threads` ≥ 1 threads in total (the caller of run() is thread 0), for items [0, n).
  ShardPool(int threads, int n) : n_(n), threads_(std::max(1, std::min(threads, n))) {
    shards_ = std::vector<Shard>(static_cast<std::size_t>(threads_));
    errors_.resize(static_cast<std::size_t>(threads_));
    workers_.reserve(static_cast<std::size_t>(threads_ - 1));
    for (int k = 1; k < threads_; ++k) workers_.emplace_back([this, k] { worker_loop(k); });
  }
  ShardPool(const ShardPool&) = delete;
  ShardPool& operator=(const ShardPool&) = delete;
  ~ShardPool() {
    stop_ = true;
    publish();
    for (auto& t : workers_) t.join();
  }

  int threads() const { return threads_; }
  /// First item of thread k's shard (k in [0, threads]; shard k is [begin(k), begin(k+1))).
  int begin(int k) const {
    return static_cast<int>(static_cast<std::int64_t>(k) * n_ / threads_);
  }

  /// Calls fn(i) once for every item i in [0, n), in parallel; returns when all are done. `fn`
  /// may also take (i, k), k in [0, threads) the thread that runs item i (for per-thread scratch:
  /// which k runs an item depends on timing, so an item's result must not depend on k).
  /// `steal = false` runs every item on its owner thread (used when an item's memory should be
  /// allocated by its owner). Rethrows the first exception an item threw (the others still run).
  /// `fn` is called through a plain function pointer: no allocation per round.
  template <class F>
  void run(const F& fn, bool steal = true) {
    ctx_ = &fn;
    if constexpr (std::is_invocable_v<const F&, int, int>)
      call_ = [](const void* f, int i, int k) { (*static_cast<const F*>(f))(i, k); };
    else
      call_ = [](const void* f, int i, int) { (*static_cast<const F*>(f))(i); };
    steal_ = steal;
    for (int k = 0; k < threads_; ++k) shards_[static_cast<std::size_t>(k)].range.store(pack(begin(k), begin(k + 1)), std::memory_order_relaxed);
    pending_.store(threads_ - 1, std::memory_order_relaxed);
    publish();
    work(0);
    // Wait for the workers: spin (they are usually about to finish), then sleep.
    if (!spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; })) {
      std::unique_lock<std::mutex> lk(mutex_);
      main_waiting_ = true;
      done_cv_.wait(lk, [&] { return pending_.load(std::memory_order_acquire) == 0; });
      main_waiting_ = false;
    }
    ctx_ = nullptr;
    for (auto& e : errors_) {
      if (e) {
        std::exception_ptr first = e;
        for (auto& x : errors_) x = nullptr;
        std::rethrow_exception(first);
      }
    }
  }

 private:
  // [front, back) of a shard's unclaimed items, packed so that owner (front) and thief (back)
  // claim with one compare-and-swap. Each shard on its own cache line.
  struct alignas(64) Shard {
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(int front, int back) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(front)) << 32) |
           static_cast<std::uint32_t>(back);
  }
  // Claims the front (owner) or back (thief) item of shard s; -1 when it is empty.
  int claim(Shard& s, bool front) {
    std::uint64_t r = s.range.load(std::memory_order_relaxed);
    for (;;) {
      const int f = static_cast<int>(r >> 32), b = static_cast<int>(r & 0xffffffffu);
      if (f >= b) return -1;
      const std::uint64_t next = front ? pack(f + 1, b) : pack(f, b - 1);
      if (s.range.compare_exchange_weak(r, next, std::memory_order_acq_rel, std::memory_order_relaxed))
        return front ? f : b - 1;
    }
  }

  void work(int k) {
    auto run_item = [&](int i) {
      try {
        call_(ctx_, i, k);
      } catch (...) {
        if (!errors_[static_cast<std::size_t>(k)]) errors_[static_cast<std::size_t>(k)] = std::current_exception();
      }
    };
    for (int i; (i = claim(shards_[static_cast<std::size_t>(k)], true)) >= 0;) run_item(i);
    if (!steal_) return;
    for (int d = 1; d < threads_; ++d) {
      Shard& other = shards_[static_cast<std::size_t>((k + d) % threads_)];
      for (int i; (i = claim(other, false)) >= 0;) run_item(i);
    }
  }

  // Starts a new round (or the stop) for the workers.
  void publish() {
    generation_.fetch_add(1, std::memory_order_seq_cst);
    if (sleepers_.load(std::memory_order_seq_cst) > 0) {
      std::lock_guard<std::mutex> lk(mutex_);
      work_cv_.notify_all();
    }
  }

  void worker_loop(int k) {
    // Generation 0 is the constructor's: a worker that starts late must still see round 1.
    std::uint64_t seen = 0;
    for (;;) {
      auto fresh = [&] { return generation_.load(std::memory_order_acquire) != seen; };
      if (!spin_until(fresh)) {
        std::unique_lock<std::mutex> lk(mutex_);
        sleepers_.fetch_add(1, std::memory_order_seq_cst);
        work_cv_.wait(lk, fresh);
        sleepers_.fetch_sub(1, std::memory_order_relaxed);
      }
      seen = generation_.load(std::memory_order_acquire);
      if (stop_) return;
      work(k);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lk(mutex_);
        if (main_waiting_) done_cv_.notify_one();
      }
    }
  }

  // Spins up to ~100 µs (pause, later yield so a descheduled partner can run); true if `ready`.
  template <class F>
  static bool spin_until(F ready) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    for (;;) {
      for (int j = 0; j < 32; ++j) {
        if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      }
      const auto waited = Clock::now() - start;
      if (waited > std::chrono::microseconds(100)) return ready();
      if (waited > std::chrono::microseconds(50)) std::this_thread::yield();
    }
  }

  const int n_;
  const int threads_;
  std::vector<Shard> shards_;
  std::vector<std::exception_ptr> errors_;  // per thread; read by the caller after the round
  const void* ctx_ = nullptr;                     // the current round's callable
  void (*call_)(const void*, int, int) = nullptr;  // calls it (item, thread)
  bool steal_ = true;
  std::atomic<bool> stop_{false};
  alignas(64) std::atomic<std::uint64_t> generation_{0};
  alignas(64) std::atomic<int> pending_{0};
  alignas(64) std::atomic<int> sleepers_{0};
  std::mutex mutex_;
  std::condition_variable work_cv_, done_cv_;
  bool main_waiting_ = false;  // guarded by mutex_
  std::vector<std::thread> workers_;
};

}  // namespace selfmodel

#pragma once
// A small persistent pool of threads that run one job split into a fixed number of parts.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace dojo::nn {

/// `threads` parts of work, part 0 on the calling thread and one persistent worker per other part.
/// run() hands every part the same callable and returns when all parts are done; it allocates
/// nothing, so layers can split a minibatch per call. One run at a time: concurrent callers wait.
/// Which part gets which share is fixed by the part count, so results are deterministic for a
/// given thread count.
class WorkerPool {
 public:
  /// Starts threads − 1 workers; threads < 1 counts as 1 (no workers, run() calls inline).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Number of parts a run is split into (≥ 1).
  int size() const { return m_size; }

  /// Calls fn(part) for every part in [0, size()), part 0 on this thread; returns when all returned.
  template <class Fn>
  void run(Fn&& fn) {
    if (m_size == 1) {
      fn(0);
      return;
    }
    using Callable = std::remove_reference_t<Fn>;
    dispatch([](void* context, int part) { (*static_cast<Callable*>(context))(part); }, &fn);
  }

 private:
  using Trampoline = void (*)(void*, int);
  void dispatch(Trampoline call, void* context);
  void workerLoop(int part);

  int m_size = 1;
  std::vector<std::thread> m_threads;
  std::mutex m_runMutex;  // one run at a time
  std::mutex m_mutex;     // guards the job fields below
  std::condition_variable m_wake, m_finished;
  Trampoline m_call = nullptr;
  void* m_context = nullptr;
  std::uint64_t m_generation = 0;
  int m_pending = 0;
  bool m_stop = false;
};

/// The half-open range [begin, end) of `total` items that part `part` of `parts` handles: contiguous,
/// in order, sizes differing by at most one.
inline std::pair<Eigen::Index, Eigen::Index> shareOf(Eigen::Index total, int parts, int part) {
  const Eigen::Index base = total / parts, extra = total % parts;
  const Eigen::Index begin = part * base + std::min<Eigen::Index>(part, extra);
  return {begin, begin + base + (part < extra ? 1 : 0)};
}

/// A pool shared by the networks of one learner (copies of a network share it).
using SharedWorkerPool = std::shared_ptr<WorkerPool>;

}  // namespace dojo::nn

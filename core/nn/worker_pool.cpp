// Persistent worker threads with a generation counter:
//   1. dispatch() publishes (call, context), bumps the generation and wakes the workers, runs part 0
//      itself, then waits until every worker has reported its part done.
//   2. A worker sleeps until the generation changes (or the pool stops), runs its part, and counts down.
//   3. Nothing is allocated per run: the callable lives on the caller's stack for the whole run.
#include "core/nn/worker_pool.h"

namespace dojo::nn {

WorkerPool::WorkerPool(int threads) : m_size(threads < 1 ? 1 : threads) {
  m_threads.reserve(static_cast<std::size_t>(m_size - 1));
  for (int part = 1; part < m_size; ++part) m_threads.emplace_back([this, part] { workerLoop(part); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  for (auto& thread : m_threads) thread.join();
}

void WorkerPool::dispatch(Trampoline call, void* context) {
  std::lock_guard runLock(m_runMutex);
  {
    std::lock_guard lock(m_mutex);
    m_call = call;
    m_context = context;
    m_pending = m_size - 1;
    ++m_generation;
  }
  m_wake.notify_all();
  call(context, 0);
  std::unique_lock lock(m_mutex);
  m_finished.wait(lock, [this] { return m_pending == 0; });
}

void WorkerPool::workerLoop(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    Trampoline call = nullptr;
    void* context = nullptr;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
      if (m_stop) return;
      seen = m_generation;
      call = m_call;
      context = m_context;
    }
    call(context, part);
    bool last = false;
    {
      std::lock_guard lock(m_mutex);
      last = --m_pending == 0;
    }
    if (last) m_finished.notify_one();
  }
}

}  // namespace dojo::nn

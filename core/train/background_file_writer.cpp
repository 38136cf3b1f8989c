// BackgroundFileWriter: one FIFO of file operations drained by one thread.
#include "core/train/background_file_writer.h"

#include <stdexcept>

namespace dojo::core {

BackgroundFileWriter::BackgroundFileWriter(std::size_t maxPendingBytes)
    : m_maxPendingBytes(std::max<std::size_t>(1, maxPendingBytes)) {}

BackgroundFileWriter::~BackgroundFileWriter() {
  {
    std::lock_guard lock(m_mutex);
    m_stopping = true;
    m_changed.notify_all();
  }
  if (m_thread.joinable()) m_thread.join();
}

void BackgroundFileWriter::writeFile(const std::filesystem::path& path, std::string bytes) {
  submit({Kind::Write, path, std::move(bytes)});
}

void BackgroundFileWriter::removeFile(const std::filesystem::path& path) { submit({Kind::Remove, path, {}}); }

void BackgroundFileWriter::appendLine(const std::filesystem::path& path, std::string line) {
  submit({Kind::Append, path, std::move(line)});
}

void BackgroundFileWriter::submit(Task task) {
  // Start the thread at the first task; wait while too many bytes are queued.
  std::unique_lock lock(m_mutex);
  if (!m_error.empty()) throwIfFailed();
  if (!m_thread.joinable()) m_thread = std::thread([this] { run(); });
  m_changed.wait(lock, [&] { return m_pendingBytes < m_maxPendingBytes || !m_error.empty(); });
  if (!m_error.empty()) throwIfFailed();
  m_pendingBytes += task.data.size();
  m_tasks.push_back(std::move(task));
  m_changed.notify_all();
}

void BackgroundFileWriter::drain() {
  std::unique_lock lock(m_mutex);
  m_changed.wait(lock, [&] { return (m_tasks.empty() && !m_busy) || !m_error.empty(); });
  if (!m_error.empty()) throwIfFailed();
}

void BackgroundFileWriter::throwIfFailed() {
  // Called under the lock; the error is reported once.
  const std::string error = m_error;
  m_error.clear();
  throw std::runtime_error(error);
}

void BackgroundFileWriter::run() {
  for (;;) {
    // Take the oldest task (or stop once the queue is empty and stopping).
    Task task;
    {
      std::unique_lock lock(m_mutex);
      m_changed.wait(lock, [&] { return !m_tasks.empty() || m_stopping; });
      if (m_tasks.empty()) return;
      task = std::move(m_tasks.front());
      m_tasks.pop_front();
      m_busy = true;
    }
    // Do it outside the lock; keep the first failure for the owner.
    std::string error;
    try {
      switch (task.kind) {
        case Kind::Write:
          writeFileAtomically(task.path, task.data);
          break;
        case Kind::Remove: {
          std::error_code ignored;
          std::filesystem::remove(task.path, ignored);
          break;
        }
        case Kind::Append:
          if (!m_log.isOpen() || m_log.path() != task.path) m_log = LineAppender(task.path);
          m_log.appendLine(task.data);
          break;
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::lock_guard lock(m_mutex);
    m_pendingBytes -= task.kind == Kind::Remove ? 0 : task.data.size();
    m_busy = false;
    if (!error.empty() && m_error.empty()) m_error = error;
    m_changed.notify_all();
  }
}

}  // namespace dojo::core

// SPDX-License-Identifier: AGPL-3.0-or-later
// Newest-request-wins background jobs on the global thread pool, results applied on the GUI thread.
#include "splinewave/ui/latest_job.hpp"

#include <atomic>

#include <QCoreApplication>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

#include <exception>
#include <new>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace splinewave::ui {

namespace {

std::atomic<bool> g_lowerPriority{true};

/// Lowers the calling pool thread's scheduling priority once (Linux: nice +10 for this thread
/// only, inherited by threads it starts), so that on a busy machine the GUI thread and the
/// renderer's threads get the cores first. QThread::setPriority has no effect under Linux's
/// default scheduler.
void lowerWorkerPriority() {
  if (!g_lowerPriority.load()) return;
#ifdef __linux__
  thread_local bool lowered = false;
  if (lowered) return;
  lowered = true;
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  ::setpriority(PRIO_PROCESS, tid, std::min(19, ::getpriority(PRIO_PROCESS, tid) + 10));
#endif
}

} // namespace

void LatestJob::setLowerPriority(bool lower) { g_lowerPriority = lower; }

LatestJob::LatestJob(QObject* parent) : QObject(parent) {
  connect(&m_watcher, &QFutureWatcher<Apply>::finished, this, &LatestJob::finished);
}

LatestJob::~LatestJob() {
  m_queued.reset();
  m_watcher.waitForFinished(); // the job captures data the owner may free next
}

void LatestJob::submit(Work work, ErrorHandler onError, bool applyIfSuperseded) {
  const bool wasBusy = busy();
  Pending pending{std::move(work), std::move(onError), ++m_generation, applyIfSuperseded};
  if (m_running) {
    m_queued = std::move(pending);
  } else {
    start(std::move(pending));
  }
  if (!wasBusy) emit busyChanged(true);
}

void LatestJob::cancel() {
  const bool wasBusy = busy();
  m_queued.reset();
  m_cancelledUpTo = m_generation;
  if (wasBusy && !busy()) emit busyChanged(false);
}

void LatestJob::start(Pending pending) {
  m_running = true;
  m_runningGeneration = pending.generation;
  m_runningKeep = pending.applyIfSuperseded;
  m_runningOnError = pending.onError;
  Work work = std::move(pending.work);
  m_watcher.setFuture(QtConcurrent::run([work = std::move(work)]() -> Apply {
    lowerWorkerPriority();
    try {
      return work();
    } catch (const std::bad_alloc&) {
      return [] { throw std::runtime_error("not enough memory"); };
    } catch (const std::exception& e) {
      const std::string message = e.what();
      return [message] { throw std::runtime_error(message); };
    }
  }));
}

void LatestJob::finished() {
  m_running = false;
  Apply apply = m_watcher.result();
  ErrorHandler onError = std::move(m_runningOnError);
  const bool current =
      (m_runningGeneration == m_generation || m_runningKeep) && m_runningGeneration > m_cancelledUpTo;
  if (m_queued) {
    Pending next = std::move(*m_queued);
    m_queued.reset();
    start(std::move(next));
  }
  if (current && apply) {
    try {
      apply();
    } catch (const std::exception& e) {
      if (onError) onError(QString::fromStdString(e.what()));
    }
    emit applied();
  } else {
    emit discarded();
  }
  if (!busy()) emit busyChanged(false);
}

void LatestJob::waitForIdle() {
  // Spin the event loop rather than QFuture::waitForFinished, which may run a job that has not
  // started yet on this (the GUI) thread.
  while (busy()) QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
}

} // namespace splinewave::ui

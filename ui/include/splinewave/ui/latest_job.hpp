// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Background work where only the newest request matters (recompress after every edit of the
/// ellipse, reconstruct after every arriving channel). One job runs at a time on Qt's global
/// thread pool; a request made while one runs waits, and a later request replaces the waiting
/// one. The core calls cannot be interrupted, so cancel() and superseding work by a generation
/// counter: a job that finishes after it was superseded or cancelled is discarded, its result
/// never reaches the GUI.
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>

namespace splinewave::ui {

/// Runs the newest of the submitted jobs in the background, applies its result on the GUI thread.
class LatestJob : public QObject {
  Q_OBJECT

public:
  /// What the GUI thread does with a finished job's result.
  using Apply = std::function<void()>;
  /// The background part; it returns the GUI part. Exceptions become onError calls.
  using Work = std::function<Apply()>;
  using ErrorHandler = std::function<void(const QString&)>;

  explicit LatestJob(QObject* parent = nullptr);
  /// Whether jobs run at a lower priority (nice +10, the default: an interactive GUI gets the
  /// cores first). A headless run (--screenshot) has no GUI to keep responsive and turns it off.
  static void setLowerPriority(bool lower);
  ~LatestJob() override;

  /// Queues \p work, replacing any queued job; starts it now if nothing runs. \p onError (GUI
  /// thread) receives the message of an exception thrown by \p work.
  /// \p applyIfSuperseded: the result is still applied when a later request supersedes the job
  /// while it runs (not when it is cancelled) — for progress that only grows, such as the
  /// channels of a stream arriving faster than they are reconstructed.
  void submit(Work work, ErrorHandler onError = {}, bool applyIfSuperseded = false);
  /// Drops the queued job and discards the running one's result when it finishes.
  void cancel();
  /// True while a job runs or waits.
  bool busy() const { return m_running || m_queued.has_value(); }
  /// Number of submit() calls so far; a result is applied only if its job was the last submitted.
  quint64 generation() const { return m_generation; }
  /// Blocks until nothing runs (tests, shutdown); pending results are applied as usual.
  void waitForIdle();

signals:
  /// busy() changed.
  void busyChanged(bool busy);
  /// A finished job's result was applied.
  void applied();
  /// A finished job's result was thrown away (superseded or cancelled).
  void discarded();

private:
  struct Pending {
    Work work;
    ErrorHandler onError;
    quint64 generation;
    bool applyIfSuperseded = false;
  };
  void start(Pending pending);
  void finished();

  QFutureWatcher<Apply> m_watcher;
  bool m_running = false;
  quint64 m_runningGeneration = 0;
  bool m_runningKeep = false;
  ErrorHandler m_runningOnError;
  std::optional<Pending> m_queued;
  quint64 m_generation = 0;
  quint64 m_cancelledUpTo = 0;
};

} // namespace splinewave::ui

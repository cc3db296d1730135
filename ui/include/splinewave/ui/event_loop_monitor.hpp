// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Test hook for "the GUI never blocks the event loop for more than 100 ms": a QTimer heartbeat
/// on the GUI thread that records the largest gap between two of its ticks beyond the period.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace splinewave::ui {

/// Measures how long the event loop of the thread it lives in was blocked.
class EventLoopMonitor : public QObject {
  Q_OBJECT

public:
  explicit EventLoopMonitor(QObject* parent = nullptr);
  /// Starts (or restarts) measuring with a heartbeat every \p periodMs milliseconds.
  void start(int periodMs = 5);
  /// Stops measuring; the results stay.
  void stop();
  /// Largest time between two heartbeats minus the period, ms (0 before two beats).
  double maxGapMs() const { return m_maxGapMs; }
  /// Number of heartbeats seen.
  long beats() const { return m_beats; }

private:
  void beat();

  QTimer m_timer;
  QElapsedTimer m_clock;
  qint64 m_lastNs = -1;
  double m_maxGapMs = 0;
  long m_beats = 0;
};

} // namespace splinewave::ui

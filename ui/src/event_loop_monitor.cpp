// SPDX-License-Identifier: AGPL-3.0-or-later
// Heartbeat measurement of event-loop stalls.
#include "splinewave/ui/event_loop_monitor.hpp"

#include <algorithm>

namespace splinewave::ui {

EventLoopMonitor::EventLoopMonitor(QObject* parent) : QObject(parent) {
  m_timer.setTimerType(Qt::PreciseTimer);
  connect(&m_timer, &QTimer::timeout, this, &EventLoopMonitor::beat);
}

void EventLoopMonitor::start(int periodMs) {
  m_maxGapMs = 0;
  m_beats = 0;
  m_lastNs = -1;
  m_clock.start();
  m_timer.start(std::max(1, periodMs));
}

void EventLoopMonitor::stop() { m_timer.stop(); }

void EventLoopMonitor::beat() {
  const qint64 now = m_clock.nsecsElapsed();
  if (m_lastNs >= 0)
    m_maxGapMs = std::max(m_maxGapMs, double(now - m_lastNs) / 1e6 - m_timer.interval());
  m_lastNs = now;
  ++m_beats;
}

} // namespace splinewave::ui

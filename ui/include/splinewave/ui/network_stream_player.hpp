// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The real-network counterpart of StreamPlayer (issue 11): a .swv stream read by URL with
/// net::RemoteStream on a worker thread, the bytes copied into a buffer of the object's size as
/// they arrive, each completed channel announced on the GUI thread — so the studio refines as
/// the channels really arrive, at the link's real speed.
#include <QObject>
#include <QString>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace splinewave::ui {

class NetworkStreamPlayer : public QObject {
  Q_OBJECT

public:
  explicit NetworkStreamPlayer(QObject* parent = nullptr);
  /// Cancels the read and waits for the worker.
  ~NetworkStreamPlayer() override;

  /// Starts reading \p url (http:// or https://); any previous read is cancelled first.
  void start(const QString& url);
  /// Cancels the read (the bytes received stay).
  void cancel();

  const QString& url() const { return m_url; }
  /// The object's bytes: sized once the header arrived; bytes ≥ bytesReceived() are not there
  /// yet (and are written only by the worker, never read by the GUI until announced).
  const std::shared_ptr<const std::vector<std::uint8_t>>& buffer() const { return m_buffer; }
  std::uint64_t bytesReceived() const { return m_received; }
  std::uint64_t totalBytes() const { return m_total; }
  int channelsDecoded() const { return m_channels; }
  int channelCount() const { return m_channelCount; }
  /// Mean receive rate since the read started (bytes per second).
  double bytesPerSecond() const { return m_rate; }
  bool running() const { return m_running; }

signals:
  /// The header and index arrived: the buffer now has the object's size.
  void opened(quint64 totalBytes, int channelCount);
  /// Bytes arrived (at most every 50 ms).
  void progressed(quint64 bytesReceived, quint64 totalBytes, double bytesPerSecond);
  /// The first \p channels channels are complete and CRC-checked in buffer()[0, bytes).
  void channelDecoded(int channels, quint64 bytesReceived);
  /// Every byte arrived.
  void finished();
  /// The read failed (the message names the URL and byte offset).
  void failed(const QString& message);

private:
  void run(QString url, std::shared_ptr<std::atomic<bool>> cancel);

  QString m_url;
  std::shared_ptr<const std::vector<std::uint8_t>> m_buffer;
  std::uint64_t m_received = 0, m_total = 0;
  int m_channels = 0, m_channelCount = 0;
  double m_rate = 0;
  bool m_running = false;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::thread m_worker;
};

} // namespace splinewave::ui

// SPDX-License-Identifier: AGPL-3.0-or-later
// A .swv stream read by URL on a worker thread and announced channel by channel (issue 11).
#include "splinewave/ui/network_stream_player.hpp"

#include "splinewave/net/remote_stream.hpp"

#include <QMetaObject>

#include <chrono>
#include <cstring>

namespace splinewave::ui {

NetworkStreamPlayer::NetworkStreamPlayer(QObject* parent) : QObject(parent) {}

NetworkStreamPlayer::~NetworkStreamPlayer() {
  cancel();
  if (m_worker.joinable()) m_worker.join();
}

void NetworkStreamPlayer::cancel() {
  if (m_cancel) *m_cancel = true;
}

void NetworkStreamPlayer::start(const QString& url) {
  cancel();
  if (m_worker.joinable()) m_worker.join();
  m_url = url;
  m_buffer.reset();
  m_received = m_total = 0;
  m_channels = m_channelCount = 0;
  m_rate = 0;
  m_running = true;
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  m_worker = std::thread([this, url, cancel = m_cancel] { run(url, cancel); });
}

void NetworkStreamPlayer::run(QString url, std::shared_ptr<std::atomic<bool>> cancel) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // Everything the GUI sees goes through queued calls: the buffer is published with its size
  // before any byte is announced, and a byte is announced only after it was written.
  auto post = [this, cancel](auto f) {
    QMetaObject::invokeMethod(this, [this, cancel, f] {
      if (!*cancel) f();
    }, Qt::QueuedConnection);
  };
  try {
    net::RemoteOptions options;
    options.cancel = cancel.get();
    net::RemoteStream remote;
    remote.open(url.toStdString(), options);
    const std::uint64_t total = remote.header().streamSize();
    auto buffer = std::make_shared<std::vector<std::uint8_t>>(std::size_t(total));
    std::uint64_t copied = 0;
    auto copy = [&] {
      const auto& b = remote.bytes();
      const std::uint64_t n = std::min<std::uint64_t>(b.size(), total);
      if (n > copied) std::memcpy(buffer->data() + copied, b.data() + copied, std::size_t(n - copied));
      copied = std::max(copied, n);
    };
    copy();
    const int count = int(remote.header().channels.size());
    post([this, buffer, total, count] {
      m_buffer = buffer;
      m_total = total;
      m_channelCount = count;
      emit opened(total, count);
    });
    int announced = 0;
    auto lastProgress = Clock::now() - std::chrono::seconds(1);
    auto report = [&](bool force) {
      copy();
      const int channels = int(remote.decoder().channelsDecoded());
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      const double rate = seconds > 0 ? double(remote.stats().bytesReceived) / seconds : 0.0;
      const std::uint64_t bytes = copied;
      if (force || Clock::now() - lastProgress > std::chrono::milliseconds(50)) {
        lastProgress = Clock::now();
        post([this, bytes, rate] {
          m_received = bytes;
          m_rate = rate;
          emit progressed(bytes, m_total, rate);
        });
      }
      if (channels > announced) {
        announced = channels;
        const auto& h = remote.header();
        const std::uint64_t end = h.channels[std::size_t(channels - 1)].offset + h.channels[std::size_t(channels - 1)].length;
        post([this, channels, end, bytes, rate] {
          m_channels = channels;
          m_received = std::max(m_received, bytes);
          m_rate = rate;
          emit channelDecoded(channels, end);
        });
      }
    };
    report(true);
    remote.fetch(0, [&](const net::FetchProgress&) { report(false); });
    report(true);
    post([this] {
      m_running = false;
      emit finished();
    });
  } catch (const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    QMetaObject::invokeMethod(this, [this, message, cancel] {
      m_running = false;
      if (!*cancel) emit failed(message);
    }, Qt::QueuedConnection);
  }
}

} // namespace splinewave::ui

// SPDX-License-Identifier: AGPL-3.0-or-later
// Simulated-bandwidth playback into the core's progressive decoder (paper §3.2, §4.2).
#include "splinewave/ui/stream_player.hpp"

#include <algorithm>
#include <span>

namespace splinewave::ui {

StreamPlayer::StreamPlayer(QObject* parent) : QObject(parent) {
  m_timer.setInterval(40);
  connect(&m_timer, &QTimer::timeout, this, &StreamPlayer::tick);
}

StreamPlayer::~StreamPlayer() = default;

void StreamPlayer::setStream(std::shared_ptr<const std::vector<std::uint8_t>> bytes) {
  m_bytes = std::move(bytes);
  reset();
}

void StreamPlayer::setBandwidth(double kBps) {
  if (kBps > 0) m_kBps = kBps;
}

void StreamPlayer::setTickInterval(int ms) { m_timer.setInterval(std::max(1, ms)); }

std::size_t StreamPlayer::channelCount() const {
  return m_decoder && m_decoder->headerReady() ? m_decoder->header().channels.size() : 0;
}

std::size_t StreamPlayer::channelsDecoded() const {
  if (!m_decoder) return 0;
  if (!m_indexOnly || !m_decoder->headerReady()) return m_decoder->channelsDecoded();
  std::size_t arrived = 0; // the channels whose last byte arrived
  for (const stream::Section& s : m_decoder->header().channels) {
    if (s.offset + s.length > m_received) break;
    ++arrived;
  }
  return arrived;
}

void StreamPlayer::play() {
  if (!m_bytes || atEnd() || playing()) return;
  m_timer.start();
  emit playingChanged(true);
}

void StreamPlayer::pause() {
  if (!playing()) return;
  m_timer.stop();
  emit playingChanged(false);
}

void StreamPlayer::reset() {
  pause();
  m_decoder = std::make_unique<stream::StreamDecoder>();
  m_received = 0;
  m_carry = 0;
  emit progressed(0, totalBytes(), 0);
}

void StreamPlayer::tick() {
  if (!m_bytes) return pause();
  const double bytes = m_kBps * 1000.0 * m_timer.interval() / 1000.0 + m_carry;
  const auto whole = std::uint64_t(std::max(1.0, bytes));
  m_carry = std::max(0.0, bytes - double(whole));
  feedTo(m_received + whole);
  if (atEnd()) pause();
}

void StreamPlayer::stepChannel() {
  if (!m_bytes || atEnd()) return;
  const std::size_t before = channelsDecoded();
  // Until the header is parsed, feed it (its size is known after 10 bytes).
  if (!m_decoder->headerReady()) {
    feedTo(std::max<std::uint64_t>(m_received, 10));
    if (!m_decoder->status().ok) return;
    const std::uint32_t headerSize = stream::peekHeaderSize(std::span(*m_bytes).first(
        std::size_t(std::min<std::uint64_t>(m_bytes->size(), m_received))));
    feedTo(std::max<std::uint64_t>(m_received, headerSize));
  }
  if (!m_decoder->headerReady() || !m_decoder->status().ok) return;
  const auto& channels = m_decoder->header().channels;
  if (before < channels.size()) {
    const stream::Section& s = channels[before];
    feedTo(s.offset + s.length);
  } else {
    feedTo(m_bytes->size()); // constraints and the rest
  }
  if (atEnd()) pause();
}

void StreamPlayer::feedAll() {
  if (m_bytes) feedTo(m_bytes->size());
  pause();
}

void StreamPlayer::feedTo(std::uint64_t end) {
  end = std::min<std::uint64_t>(end, totalBytes());
  if (end <= m_received || !m_decoder) return;
  const std::size_t before = channelsDecoded();
  // Index only: the decoder gets the header's bytes, no channel's.
  std::uint64_t feedEnd = end;
  if (m_indexOnly) {
    const std::uint32_t header = stream::peekHeaderSize(std::span(*m_bytes).first(std::size_t(end)));
    feedEnd = m_decoder->headerReady() ? m_received : header > 0 ? std::min<std::uint64_t>(end, header) : end;
  }
  bool ok = true;
  if (feedEnd > m_received)
    ok = m_decoder->feed(std::span(*m_bytes).subspan(std::size_t(m_received), std::size_t(feedEnd - m_received)));
  m_received = end;
  emit progressed(m_received, totalBytes(), int(channelsDecoded()));
  if (!ok) {
    pause();
    emit failed(QString::fromStdString(m_decoder->status().message) +
                QString(" (byte %1)").arg(m_decoder->status().byteOffset));
    return;
  }
  for (std::size_t c = before + 1; c <= channelsDecoded(); ++c) emit channelDecoded(int(c), m_received);
}

} // namespace splinewave::ui

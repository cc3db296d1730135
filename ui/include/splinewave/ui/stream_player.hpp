// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Simulated network playback of a .swv stream (issue 5, "channels arriving"): a QTimer feeds
/// the bytes to the core's stream::StreamDecoder in chunks sized by the chosen bandwidth — the
/// same decoder a network client would use. Each completed channel is announced.
#include "splinewave/stream/stream_decoder.hpp"

#include <QObject>
#include <QTimer>

#include <cstdint>
#include <memory>
#include <vector>

namespace splinewave::ui {

/// Plays a stream into a StreamDecoder at a simulated bandwidth.
class StreamPlayer : public QObject {
  Q_OBJECT

public:
  explicit StreamPlayer(QObject* parent = nullptr);
  ~StreamPlayer() override;

  /// Replaces the stream and resets (nothing received, paused).
  void setStream(std::shared_ptr<const std::vector<std::uint8_t>> bytes);
  /// The whole stream (null if none).
  const std::shared_ptr<const std::vector<std::uint8_t>>& stream() const { return m_bytes; }
  /// Simulated bandwidth in kB/s (1 kB = 1000 bytes); values ≤ 0 are ignored.
  void setBandwidth(double kBps);
  double bandwidth() const { return m_kBps; }
  /// Timer period in ms (default 40).
  void setTickInterval(int ms);
  /// Index only (a stream viewed at screen resolution, stream_view.hpp): the decoder here parses
  /// the header only and a channel counts as arrived when its last byte did (its section's end
  /// in the index); decoding it is the background job's (ViewDecoder), so the GUI thread never
  /// entropy-decodes a large channel. Takes effect at the next setStream() / reset().
  void setIndexOnly(bool on) { m_indexOnly = on; }

  /// Starts feeding (from where it stopped); at the end it pauses by itself.
  void play();
  /// Stops feeding.
  void pause();
  /// Feeds exactly up to the end of the next channel (the header first if needed).
  void stepChannel();
  /// Forgets everything received (a fresh decoder), paused.
  void reset();
  /// Feeds everything at once.
  void feedAll();

  bool playing() const { return m_timer.isActive(); }
  std::uint64_t bytesReceived() const { return m_received; }
  std::uint64_t totalBytes() const { return m_bytes ? m_bytes->size() : 0; }
  std::size_t channelsDecoded() const;
  /// Channels in the stream (0 until the header arrived).
  std::size_t channelCount() const;
  /// True once every byte was fed.
  bool atEnd() const { return m_bytes && m_received >= m_bytes->size(); }
  /// The decoder (valid after setStream).
  const stream::StreamDecoder* decoder() const { return m_decoder.get(); }

signals:
  /// Bytes were fed.
  void progressed(quint64 bytesReceived, quint64 totalBytes, int channelsDecoded);
  /// The first \p channels channels are decoded now (once per new channel).
  void channelDecoded(int channels, quint64 bytesReceived);
  /// playing() changed.
  void playingChanged(bool playing);
  /// The stream is bad; \p message names where.
  void failed(const QString& message);

private:
  void tick();
  void feedTo(std::uint64_t end);

  std::shared_ptr<const std::vector<std::uint8_t>> m_bytes;
  std::unique_ptr<stream::StreamDecoder> m_decoder;
  std::uint64_t m_received = 0;
  bool m_indexOnly = false;
  double m_kBps = 8.0;
  double m_carry = 0.0; ///< fractional bytes owed by earlier ticks
  QTimer m_timer;
};

} // namespace splinewave::ui

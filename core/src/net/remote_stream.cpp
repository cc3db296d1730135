// SPDX-License-Identifier: AGPL-3.0-or-later
// Range reading of .swv streams over HTTP with libcurl's multi interface (paper §1 Fig. 2, the
// client of a client/server system; §3.2 channel-by-channel progression). Invariant: every
// object byte below `scheduledEnd` is in `data` (fed to the decoder, contiguous from 0), or
// buffered by a transfer, or owned by a live or waiting transfer; each response is judged
// (status, Content-Range, validator) before any of its body is used, so bytes of two versions
// of an object are never mixed.
#include "splinewave/net/remote_stream.hpp"

#include "splinewave/net/channel_cache.hpp"
#include "splinewave/net/response_check.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

namespace splinewave::net {

namespace {

using Clock = std::chrono::steady_clock;

void globalInit() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace

bool isUrl(std::string_view path) {
  auto starts = [&](std::string_view p) { return path.size() > p.size() && equalsIgnoreCase(path.substr(0, p.size()), p); };
  return starts("http://") || starts("https://");
}

struct Transfer;

struct RemoteStream::Impl {
  std::string url;
  RemoteOptions opt;
  CURLM* multi = nullptr;
  std::vector<std::unique_ptr<Transfer>> live, waiting;
  std::vector<std::unique_ptr<Transfer>> parked; ///< finished, holding bytes ahead of the prefix
  std::unique_ptr<stream::StreamDecoder> decoder = std::make_unique<stream::StreamDecoder>();
  std::vector<std::uint8_t> data;
  std::uint64_t size = 0; ///< 0 = not known yet
  Validator validator;
  bool rangesIgnored = false;
  bool confirmed = true;  ///< false while cached bytes wait for the server's confirmation
  std::uint64_t scheduledEnd = 0;
  RemoteStats stats;
  Clock::time_point t0 = Clock::now();
  int retriesLeft = 0;
  bool opening = true;
  std::size_t wantChannels = 0;
  const std::function<void(const FetchProgress&)>* onBytes = nullptr;
  std::size_t cachedLength = 0;
  std::optional<std::string> changed; ///< set by a verdict, handled by the driver

  ~Impl();
  void reset();
  std::uint64_t target() const;
  bool done() const;
  void drive();
  void schedule();
  void start(std::unique_ptr<Transfer> t);
  void processDone();
  void retryOrFail(std::unique_ptr<Transfer> t, const std::string& why);
  void handleDecoderFailure();
  void handleChanged();
  void removeAll();
  bool judge(Transfer& t);
  void deliver(Transfer& t, const std::uint8_t* p, std::size_t n);
  void append(const std::uint8_t* p, std::size_t n);
  void flushPending();
  std::uint64_t groupEnd(std::uint64_t first, std::uint64_t end) const;
  void storeCache();
  [[noreturn]] void fail(const std::string& problem) const { throw NetError(url, problem); }
};

struct Transfer {
  RemoteStream::Impl* owner = nullptr;
  CURL* easy = nullptr;
  curl_slist* headers = nullptr;
  std::uint64_t first = 0, last = 0; ///< asked (inclusive)
  bool lastIsCap = false;
  std::uint64_t cursor = 0;          ///< object offset of the next body byte
  ResponseHead head;
  bool checked = false, whole = false;
  ResponseVerdict verdict;
  std::vector<std::uint8_t> pending; ///< body bytes ahead of the contiguous prefix
  std::uint64_t pendingStart = 0;
  enum class Stop { None, Done, Verdict, Cancel } stop = Stop::None;
  Clock::time_point notBefore{};
  int attempt = 0;
  char error[CURL_ERROR_SIZE] = {};

  ~Transfer() { release(); }
  void release() {
    if (easy) {
      if (owner && owner->multi) curl_multi_remove_handle(owner->multi, easy);
      curl_easy_cleanup(easy);
      easy = nullptr;
    }
    if (headers) curl_slist_free_all(headers);
    headers = nullptr;
  }
  std::string rangeText() const { return "bytes " + std::to_string(first) + "-" + std::to_string(last); }

  static std::size_t onHeader(char* p, std::size_t size, std::size_t n, void* self) {
    static_cast<Transfer*>(self)->head.addLine(std::string_view(p, size * n));
    return size * n;
  }
  static std::size_t onBody(char* p, std::size_t size, std::size_t n, void* self) {
    auto* t = static_cast<Transfer*>(self);
    auto* o = t->owner;
    const std::size_t bytes = size * n;
    if (o->opt.cancel && o->opt.cancel->load()) {
      t->stop = Stop::Cancel;
      return 0;
    }
    if (t->stop != Stop::None) return 0;
    if (!t->checked && !o->judge(*t)) return 0;
    if (o->rangesIgnored && !t->whole) { // another response showed Range is ignored: it brings all
      t->stop = Stop::Done;
      return 0;
    }
    o->stats.bytesReceived += bytes;
    o->deliver(*t, reinterpret_cast<const std::uint8_t*>(p), bytes);
    if (!o->decoder->status().ok) {
      t->stop = Stop::Done;
      return 0;
    }
    return bytes;
  }
};

RemoteStream::Impl::~Impl() {
  removeAll();
  if (multi) curl_multi_cleanup(multi);
}

void RemoteStream::Impl::removeAll() {
  live.clear();
  waiting.clear();
  parked.clear();
}

void RemoteStream::Impl::reset() {
  removeAll();
  decoder = std::make_unique<stream::StreamDecoder>();
  data.clear();
  size = 0;
  validator = Validator{};
  rangesIgnored = false;
  confirmed = true;
  scheduledEnd = 0;
  cachedLength = 0;
  changed.reset();
  stats.channelArrivalMs.clear();
}

std::uint64_t RemoteStream::Impl::target() const {
  if (!decoder->headerReady()) {
    const std::uint32_t hs = stream::peekHeaderSize(data);
    if (hs) return hs;
    const std::uint64_t spec = std::max<std::uint64_t>(opt.speculativeBytes, 64);
    return size ? std::min(spec, size) : spec;
  }
  const stream::StreamHeader& h = decoder->header();
  if (opening) return h.headerSize;
  if (wantChannels == 0) return h.streamSize();
  const std::size_t k = std::min(wantChannels, h.channels.size());
  return h.channels[k - 1].offset + h.channels[k - 1].length;
}

bool RemoteStream::Impl::done() const {
  return confirmed && decoder->headerReady() && decoder->status().ok && data.size() >= target();
}

std::uint64_t RemoteStream::Impl::groupEnd(std::uint64_t first, std::uint64_t end) const {
  // Adjacent channels merged: at least minRequestBytes, and about an equal share of what is left
  // for each request slot; always ends on a section boundary (or at the target).
  const std::uint64_t remaining = end - first;
  const std::uint64_t slots = std::uint64_t(std::max(1, opt.maxInFlight));
  const std::uint64_t cap = std::max<std::uint64_t>(1, opt.maxRequestBytes);
  const std::uint64_t chunk = std::min(cap, std::max<std::uint64_t>(opt.minRequestBytes, (remaining + slots - 1) / slots));
  if (first + chunk >= end) return end;
  const stream::StreamHeader& h = decoder->header();
  std::vector<std::uint64_t> ends{h.mask.offset + h.mask.length};
  for (const auto& c : h.channels) ends.push_back(c.offset + c.length);
  ends.push_back(h.constraints.offset + h.constraints.length);
  for (std::uint64_t e : ends)
    if (e >= first + chunk) return std::min({e, end, first + cap});
  return std::min(end, first + cap);
}

void RemoteStream::Impl::start(std::unique_ptr<Transfer> t) {
  globalInit();
  t->owner = this;
  t->release();
  t->head = ResponseHead{};
  t->checked = t->whole = false;
  t->verdict = ResponseVerdict{};
  t->stop = Transfer::Stop::None;
  t->error[0] = 0;
  t->cursor = t->first;
  CURL* e = curl_easy_init();
  if (!e) fail("curl_easy_init failed");
  t->easy = e;
  const std::string range = std::to_string(t->first) + "-" + std::to_string(t->last);
  curl_easy_setopt(e, CURLOPT_URL, url.c_str());
  curl_easy_setopt(e, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(e, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(e, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(e, CURLOPT_MAXREDIRS, 5L);
  curl_easy_setopt(e, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(e, CURLOPT_CONNECTTIMEOUT_MS, opt.connectTimeoutMs);
  curl_easy_setopt(e, CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(e, CURLOPT_LOW_SPEED_TIME, std::max(1L, (opt.stallTimeoutMs + 999) / 1000));
  curl_easy_setopt(e, CURLOPT_USERAGENT, "splinewave/0.1");
  curl_easy_setopt(e, CURLOPT_RANGE, range.c_str());
  curl_easy_setopt(e, CURLOPT_HEADERFUNCTION, &Transfer::onHeader);
  curl_easy_setopt(e, CURLOPT_HEADERDATA, t.get());
  curl_easy_setopt(e, CURLOPT_WRITEFUNCTION, &Transfer::onBody);
  curl_easy_setopt(e, CURLOPT_WRITEDATA, t.get());
  curl_easy_setopt(e, CURLOPT_ERRORBUFFER, t->error);
  curl_easy_setopt(e, CURLOPT_SSL_VERIFYPEER, opt.verifyTls ? 1L : 0L);
  curl_easy_setopt(e, CURLOPT_SSL_VERIFYHOST, opt.verifyTls ? 2L : 0L);
  t->headers = curl_slist_append(nullptr, "Accept-Encoding: identity");
  if (!validator.empty()) t->headers = curl_slist_append(t->headers, ("If-Range: " + validator.value).c_str());
  curl_easy_setopt(e, CURLOPT_HTTPHEADER, t->headers);
  if (curl_multi_add_handle(multi, e) != CURLM_OK) fail("curl_multi_add_handle failed");
  ++stats.requests;
  ++t->attempt;
  live.push_back(std::move(t));
}

bool RemoteStream::Impl::judge(Transfer& t) {
  t.checked = true;
  t.verdict = checkResponse(t.head, RangeAsk{t.first, t.last, t.lastIsCap}, validator, size);
  const ResponseAction a = t.verdict.action;
  if (a != ResponseAction::Partial && a != ResponseAction::Whole) {
    t.stop = Transfer::Stop::Verdict;
    if (a == ResponseAction::Changed && !changed) changed = t.verdict.message;
    return false;
  }
  if (validator.empty()) validator = t.verdict.validator;
  if (!size && t.verdict.objectSize) size = *t.verdict.objectSize;
  if (!confirmed) confirmed = true; // the cached validator matched (If-Range) — or the object is new but the same
  t.cursor = t.verdict.bodyOffset;
  if (a == ResponseAction::Whole) {
    t.whole = true;
    rangesIgnored = stats.rangesIgnored = true;
  }
  return true;
}

void RemoteStream::Impl::append(const std::uint8_t* p, std::size_t n) {
  if (n == 0) return;
  data.insert(data.end(), p, p + n);
  decoder->feed(std::span<const std::uint8_t>(p, n));
  const double now = msSince(t0);
  if (decoder->headerReady() && stats.headerMs == 0) stats.headerMs = now;
  while (stats.channelArrivalMs.size() < decoder->channelsDecoded()) stats.channelArrivalMs.push_back(now);
  if (onBytes && *onBytes && decoder->headerReady()) {
    FetchProgress pr;
    pr.bytesReceived = data.size();
    pr.bytesWanted = target();
    pr.channelsDecoded = decoder->channelsDecoded();
    pr.channelsWanted = wantChannels == 0 ? decoder->header().channels.size() : std::min(wantChannels, decoder->header().channels.size());
    (*onBytes)(pr);
  }
}

void RemoteStream::Impl::flushPending() {
  for (bool progress = true; progress;) {
    progress = false;
    for (auto* list : {&live, &waiting, &parked})
      for (auto& t : *list) {
        if (t->pending.empty() || t->pendingStart > data.size()) continue;
        const std::uint64_t end = t->pendingStart + t->pending.size();
        if (end > data.size()) {
          const std::size_t skip = std::size_t(data.size() - t->pendingStart);
          append(t->pending.data() + skip, t->pending.size() - skip);
        }
        t->pending.clear();
        progress = true;
      }
  }
}

void RemoteStream::Impl::deliver(Transfer& t, const std::uint8_t* p, std::size_t n) {
  const std::uint64_t off = t.cursor;
  t.cursor += n;
  if (!t.pending.empty()) {
    t.pending.insert(t.pending.end(), p, p + n);
    return;
  }
  if (off + n <= data.size()) return; // already held (a 200's head, a resumed overlap)
  if (off <= data.size()) {
    const std::size_t skip = std::size_t(data.size() - off);
    append(p + skip, n - skip);
    flushPending();
    return;
  }
  t.pendingStart = off;
  t.pending.assign(p, p + n);
}

void RemoteStream::Impl::schedule() {
  const auto now = Clock::now();
  for (auto it = waiting.begin(); it != waiting.end() && int(live.size()) < opt.maxInFlight;) {
    if ((*it)->notBefore <= now) {
      auto t = std::move(*it);
      it = waiting.erase(it);
      start(std::move(t));
    } else {
      ++it;
    }
  }
  const std::uint64_t end = target();
  const std::uint64_t spec = std::max<std::uint64_t>(opt.speculativeBytes, 64);
  if (!confirmed) { // revalidate the cached prefix: overlap its last byte, ask for the next ones (If-Range)
    if (live.empty() && waiting.empty()) {
      auto t = std::make_unique<Transfer>();
      t->first = data.size() - 1;
      t->last = std::min(size - 1, t->first + spec - 1);
      scheduledEnd = std::max(scheduledEnd, t->last + 1);
      start(std::move(t));
    }
    return;
  }
  if (rangesIgnored) { // the whole response (or its retry) brings every byte; one request at a time
    if (live.empty() && waiting.empty() && data.size() < end) {
      auto t = std::make_unique<Transfer>();
      t->first = data.size();
      t->last = size ? size - 1 : data.size() + spec - 1;
      t->lastIsCap = !size;
      scheduledEnd = std::max(scheduledEnd, t->last + 1);
      start(std::move(t));
    }
    return;
  }
  while (int(live.size() + waiting.size()) < opt.maxInFlight && scheduledEnd < end) {
    auto t = std::make_unique<Transfer>();
    t->first = scheduledEnd;
    if (!decoder->headerReady()) {
      if (t->first == 0) {
        t->last = spec - 1;
        t->lastIsCap = true;
        if (size) t->last = std::min(t->last, size - 1);
      } else {
        const std::uint32_t hs = stream::peekHeaderSize(data);
        if (hs == 0 || hs <= t->first) break; // wait for the first response
        t->last = hs - 1;                     // the one more request for a long index
      }
    } else {
      t->last = groupEnd(t->first, end) - 1;
    }
    scheduledEnd = std::max(scheduledEnd, t->last + 1);
    start(std::move(t));
  }
}

void RemoteStream::Impl::retryOrFail(std::unique_ptr<Transfer> t, const std::string& why) {
  const std::uint64_t at = std::max<std::uint64_t>(t->checked ? t->cursor : t->first, t->whole ? data.size() : 0);
  if (retriesLeft <= 0)
    fail(why + " (request " + t->rangeText() + ", byte offset " + std::to_string(at) + ") after " +
         std::to_string(opt.maxRetries) + " retries");
  --retriesLeft;
  ++stats.retries;
  std::uint64_t resume = at;
  if (t->pending.empty()) resume = std::max<std::uint64_t>(resume, data.size());
  if (t->whole) {
    t->last = size ? size - 1 : t->last;
    t->lastIsCap = !size;
  }
  t->release();
  if (resume > t->last) return; // nothing of its range is missing
  t->first = resume;
  const int backoff = std::min(2000, opt.retryDelayMs << std::min(stats.retries - 1, std::size_t(5)));
  t->notBefore = Clock::now() + std::chrono::milliseconds(backoff);
  waiting.push_back(std::move(t));
}

void RemoteStream::Impl::processDone() {
  int left = 0;
  while (CURLMsg* msg = curl_multi_info_read(multi, &left)) {
    if (msg->msg != CURLMSG_DONE) continue;
    auto it = std::find_if(live.begin(), live.end(), [&](const auto& t) { return t->easy == msg->easy_handle; });
    if (it == live.end()) continue;
    const CURLcode rc = msg->data.result;
    std::unique_ptr<Transfer> t = std::move(*it);
    live.erase(it);
    curl_multi_remove_handle(multi, t->easy);
    if (!t->checked && rc == CURLE_OK && !judge(*t) && t->stop != Transfer::Stop::Verdict) t->stop = Transfer::Stop::Verdict;
    switch (t->stop) {
    case Transfer::Stop::Cancel: throw Cancelled(url, "cancelled at byte offset " + std::to_string(data.size()));
    case Transfer::Stop::Done: continue;
    case Transfer::Stop::Verdict:
      if (t->verdict.action == ResponseAction::Changed) continue; // `changed` is set: the driver restarts or stops
      if (t->verdict.action == ResponseAction::Retry) {
        retryOrFail(std::move(t), t->verdict.message);
        continue;
      }
      fail(t->verdict.message + " (request " + t->rangeText() + ", byte offset " + std::to_string(t->first) + ")");
    case Transfer::Stop::None: break;
    }
    if (rc != CURLE_OK) {
      std::string why = curl_easy_strerror(rc);
      if (t->error[0]) why += std::string(": ") + t->error;
      retryOrFail(std::move(t), why);
      continue;
    }
    std::uint64_t expected = t->last + 1;
    if (t->whole) {
      if (!size) size = t->cursor;
      expected = size;
    } else if (size) {
      expected = std::min(expected, size);
    }
    if (t->cursor < expected) {
      retryOrFail(std::move(t), "short body: the response ended at byte offset " + std::to_string(t->cursor) + ", expected " +
                                    std::to_string(expected));
      continue;
    }
    if (!t->pending.empty()) parked.push_back(std::move(t)); // its bytes wait for the gap before them
  }
  parked.erase(std::remove_if(parked.begin(), parked.end(), [](const auto& t) { return t->pending.empty(); }), parked.end());
}

void RemoteStream::Impl::handleDecoderFailure() {
  const codec::Status& st = decoder->status();
  if (st.ok) return;
  const std::string what = st.message + " (byte offset " + std::to_string(st.byteOffset) + ")";
  if (!decoder->headerReady()) fail("not a valid .swv stream: " + what);
  const stream::StreamHeader& h = decoder->header();
  std::uint64_t restartAt = h.headerSize;
  for (const stream::Section* s : {&h.mask, &h.constraints})
    if (s->offset <= st.byteOffset && s->offset > restartAt) restartAt = s->offset;
  for (const auto& c : h.channels)
    if (c.offset <= st.byteOffset && c.offset > restartAt) restartAt = c.offset;
  if (retriesLeft <= 0) fail(what + "; still wrong after " + std::to_string(opt.maxRetries) + " retries");
  --retriesLeft;
  ++stats.retries;
  // Fetch again from the start of the bad section (the last complete one stays).
  removeAll();
  std::vector<std::uint8_t> keep(data.begin(), data.begin() + std::ptrdiff_t(std::min<std::uint64_t>(restartAt, data.size())));
  data.clear();
  decoder = std::make_unique<stream::StreamDecoder>();
  stats.channelArrivalMs.clear();
  const auto* saved = onBytes;
  onBytes = nullptr;
  append(keep.data(), keep.size());
  onBytes = saved;
  rangesIgnored = false;
  scheduledEnd = data.size();
}

void RemoteStream::Impl::handleChanged() {
  const std::string why = *changed;
  changed.reset();
  if (opt.onChange == ChangePolicy::Stop)
    fail(why + " at byte offset " + std::to_string(data.size()) + "; stopped (bytes of two versions are never mixed)");
  if (int(stats.restarts) >= opt.maxRestarts)
    fail(why + " at byte offset " + std::to_string(data.size()) + "; stopped after " + std::to_string(stats.restarts) +
         " restart(s) from the header");
  ++stats.restarts;
  reset();
}

void RemoteStream::Impl::drive() {
  if (!multi) {
    globalInit();
    multi = curl_multi_init();
    if (!multi) fail("curl_multi_init failed");
    curl_multi_setopt(multi, CURLMOPT_MAX_HOST_CONNECTIONS, long(std::max(1, opt.maxInFlight)));
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(opt.totalTimeoutMs);
  for (;;) {
    if (opt.cancel && opt.cancel->load()) throw Cancelled(url, "cancelled at byte offset " + std::to_string(data.size()));
    if (changed) handleChanged();
    handleDecoderFailure();
    if (rangesIgnored) {
      live.erase(std::remove_if(live.begin(), live.end(), [](const auto& t) { return !t->whole; }), live.end());
      waiting.erase(std::remove_if(waiting.begin(), waiting.end(), [](const auto& t) { return !t->whole; }), waiting.end());
    }
    const std::uint64_t end = target();
    if (size && end > size)
      fail("the object has " + std::to_string(size) + " bytes, the stream needs " + std::to_string(end) + " (byte offset " +
           std::to_string(size) + ")");
    if (done()) return;
    schedule();
    if (live.empty()) {
      if (waiting.empty())
        fail("nothing more to fetch, the stream is incomplete at byte offset " + std::to_string(data.size()));
      std::this_thread::sleep_for(std::chrono::milliseconds(10)); // back-off of a retry
      continue;
    }
    int running = 0;
    curl_multi_perform(multi, &running);
    processDone();
    if (changed || done()) continue;
    if (opt.totalTimeoutMs > 0 && Clock::now() > deadline)
      fail("timed out after " + std::to_string(opt.totalTimeoutMs) + " ms at byte offset " + std::to_string(data.size()));
    curl_multi_poll(multi, nullptr, 0, 50, nullptr);
  }
}

void RemoteStream::Impl::storeCache() {
  if (opt.cacheDir.empty() || validator.empty() || !decoder->headerReady()) return;
  const stream::StreamHeader& h = decoder->header();
  std::uint64_t end = h.mask.offset + h.mask.length;
  if (decoder->channelsDecoded() > 0) {
    const auto& c = h.channels[decoder->channelsDecoded() - 1];
    end = c.offset + c.length;
  }
  if (decoder->complete()) end = h.streamSize();
  end = std::min<std::uint64_t>(end, data.size());
  if (end <= cachedLength) return;
  CachedPrefix p;
  p.validator = validator.value;
  p.objectSize = size;
  p.bytes.assign(data.begin(), data.begin() + std::ptrdiff_t(end));
  if (storeCachedPrefix(opt.cacheDir, url, p)) cachedLength = std::size_t(end);
}

RemoteStream::RemoteStream() : m_impl(std::make_unique<Impl>()) {}
RemoteStream::~RemoteStream() = default;

void RemoteStream::open(const std::string& url, const RemoteOptions& options) {
  Impl& m = *m_impl;
  if (!isUrl(url)) throw NetError(url, "not an http:// or https:// URL");
  m.url = url;
  m.opt = options;
  m.opt.maxInFlight = std::max(1, m.opt.maxInFlight);
  m.reset();
  m.stats = RemoteStats{};
  m.t0 = Clock::now();
  m.opening = true;
  m.retriesLeft = m.opt.maxRetries;
  if (!m.opt.cacheDir.empty()) {
    if (auto cached = loadCachedPrefix(m.opt.cacheDir, url)) {
      m.validator = Validator{cached->validator, cached->validator.front() == '"'};
      m.size = cached->objectSize;
      m.append(cached->bytes.data(), cached->bytes.size());
      if (m.decoder->status().ok) {
        m.stats.bytesFromCache = cached->bytes.size();
        m.cachedLength = cached->bytes.size();
        m.confirmed = false;
        m.scheduledEnd = m.data.size();
      } else {
        m.reset(); // a damaged entry is ignored
      }
    }
  }
  m.drive();
}

const stream::StreamHeader& RemoteStream::header() const { return m_impl->decoder->header(); }
const stream::StreamDecoder& RemoteStream::decoder() const { return *m_impl->decoder; }
std::uint64_t RemoteStream::objectSize() const { return m_impl->size; }
const std::vector<std::uint8_t>& RemoteStream::bytes() const { return m_impl->data; }
const RemoteStats& RemoteStream::stats() const { return m_impl->stats; }
const std::string& RemoteStream::url() const { return m_impl->url; }

void RemoteStream::fetch(std::size_t channels, const std::function<void(const FetchProgress&)>& onBytes) {
  Impl& m = *m_impl;
  if (!m.decoder->headerReady()) throw NetError(m.url, "fetch() before a successful open()");
  m.opening = false;
  m.wantChannels = channels;
  m.onBytes = &onBytes;
  m.retriesLeft = m.opt.maxRetries;
  try {
    m.drive();
  } catch (...) {
    m.onBytes = nullptr;
    throw;
  }
  m.onBytes = nullptr;
  // Requests still running fetch beyond what was asked: stop them.
  m.removeAll();
  m.scheduledEnd = m.data.size();
  m.storeCache();
}

std::vector<std::uint8_t> readStream(const std::string& url, std::size_t channels, const RemoteOptions& options) {
  RemoteStream s;
  s.open(url, options);
  s.fetch(channels);
  return s.bytes();
}

} // namespace splinewave::net

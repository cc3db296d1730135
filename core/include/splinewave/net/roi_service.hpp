// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Server-side regions of interest (paper §2.3, the oracles set per client, §1 Fig. 2): a grid
/// of the served folder compressed with the local oracle for one client's region, stored under a
/// content address — SHA-256 of the source's validator and the canonical query — so a repeated
/// request is a file lookup. Identical concurrent requests share one compression; at most
/// maxJobs different compressions wait or run at a time (more: Busy → 429).
#include "splinewave/net/content_etag.hpp"
#include "splinewave/net/roi_query.hpp"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace splinewave::net {

struct RoiResult {
  enum class Kind { Ready, Busy, BadRequest, NotFound, Failed } kind = Kind::Failed;
  std::string file;    ///< Ready: file name inside the cache folder
  std::string message; ///< otherwise: why
};

class RoiService {
public:
  /// \p root: the served folder; \p cacheDir: where results are stored (created on demand);
  /// \p workers threads compress; \p maxJobs bounds distinct compressions queued or running.
  RoiService(std::filesystem::path root, std::filesystem::path cacheDir, std::size_t maxJobs, int workers, ContentEtags& etags);
  ~RoiService();
  RoiService(const RoiService&) = delete;
  RoiService& operator=(const RoiService&) = delete;

  /// The ROI stream of \p name (a relative path already checked by safeRelativePath: a grid
  /// file, or a .swv whose sibling grid — same stem, .tif/.tiff/.nii.gz/.nii/.raw/.asc — is used,
  /// else the stream's own decode) for \p query; blocks until it is stored. Never throws.
  RoiResult request(const std::string& name, const RoiQuery& query);

  const std::filesystem::path& cacheDir() const { return m_cacheDir; }
  /// Distinct compressions queued or running now.
  std::size_t jobs() const;
  /// Compressions run since construction (a stored result or a shared job is not one).
  std::size_t compressions() const { return m_compressions; }

private:
  void work();

  std::filesystem::path m_root, m_cacheDir;
  std::size_t m_maxJobs;
  ContentEtags& m_etags;
  mutable std::mutex m_mutex;
  std::atomic<std::size_t> m_compressions{0};
  std::condition_variable m_wake;
  bool m_stop = false;
  std::deque<std::function<void()>> m_queue;
  std::map<std::string, std::shared_future<RoiResult>> m_inFlight;
  std::vector<std::thread> m_workers;
};

} // namespace splinewave::net

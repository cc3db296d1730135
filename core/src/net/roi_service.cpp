// SPDX-License-Identifier: AGPL-3.0-or-later
// Content-addressed region-of-interest compression for `splinewave serve` (local oracle §2.3).
#include "splinewave/net/roi_service.hpp"

#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/net/content_hash.hpp"
#include "splinewave/net/request_path.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

namespace splinewave::net {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string validatorOfFile(const std::filesystem::path& p, ContentEtags& etags) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(p.string(), "cannot open");
  try {
    const FileVersion v = etags.of(fd);
    ::close(fd);
    return v.etag;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

std::vector<std::uint8_t> readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw FileError(p.string(), "cannot open");
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

struct Source {
  std::filesystem::path grid;   ///< a grid file, or empty (decode the stream)
  std::filesystem::path stream; ///< the .swv of the same stem, or empty
  std::string stem;
};

} // namespace

RoiService::RoiService(std::filesystem::path root, std::filesystem::path cacheDir, std::size_t maxJobs, int workers,
                       ContentEtags& etags)
    : m_root(std::move(root)), m_cacheDir(std::move(cacheDir)), m_maxJobs(std::max<std::size_t>(1, maxJobs)), m_etags(etags) {
  for (int i = 0; i < std::max(1, workers); ++i) m_workers.emplace_back([this] { work(); });
}

RoiService::~RoiService() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  for (auto& t : m_workers) t.join();
}

void RoiService::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [&] { return m_stop || !m_queue.empty(); });
      if (m_queue.empty()) return;
      job = std::move(m_queue.front());
      m_queue.pop_front();
    }
    job();
  }
}

std::size_t RoiService::jobs() const {
  std::lock_guard lock(m_mutex);
  return m_inFlight.size();
}

RoiResult RoiService::request(const std::string& name, const RoiQuery& query) {
  using Kind = RoiResult::Kind;
  try {
    Source src;
    const auto found = resolveInside(m_root, name);
    if (!found) return {Kind::NotFound, "", name + ": no such file in the served folder"};
    static const char* gridExts[] = {".tif", ".tiff", ".nii.gz", ".nii", ".raw", ".asc"};
    if (endsWith(name, ".swv")) {
      src.stream = *found;
      src.stem = found->filename().string();
      src.stem.resize(src.stem.size() - 4);
      for (const char* ext : gridExts)
        if (auto g = resolveInside(m_root, name.substr(0, name.size() - 4) + ext)) {
          src.grid = *g;
          break;
        }
    } else {
      bool isGrid = false;
      for (const char* ext : gridExts)
        if (endsWith(name, ext)) {
          isGrid = true;
          src.stem = found->filename().string();
          src.stem.resize(src.stem.size() - std::string(ext).size());
        }
      if (!isGrid) return {Kind::BadRequest, "", name + ": not a grid (.tif, .nii, .nii.gz, .raw, .asc) or .swv stream"};
      src.grid = *found;
      if (auto s = resolveInside(m_root, name.substr(0, name.size() - (found->filename().string().size() - src.stem.size())) + ".swv"))
        src.stream = *s;
    }
    const std::filesystem::path input = src.grid.empty() ? src.stream : src.grid;
    const std::string key = sha256Hex(name + "\n" + validatorOfFile(input, m_etags) + "\n" + canonicalRoiQuery(query)).substr(0, 24);
    const std::string file = src.stem + ".roi-" + key + ".swv";
    std::error_code ec;
    if (std::filesystem::is_regular_file(m_cacheDir / file, ec)) return {Kind::Ready, file, ""};

    std::shared_future<RoiResult> future;
    {
      std::lock_guard lock(m_mutex);
      if (auto it = m_inFlight.find(key); it != m_inFlight.end()) {
        future = it->second; // the same request is being compressed: share it
      } else {
        if (m_inFlight.size() >= m_maxJobs)
          return {Kind::Busy, "", std::to_string(m_inFlight.size()) + " region-of-interest compressions are queued or running; retry later"};
        auto promise = std::make_shared<std::promise<RoiResult>>();
        future = promise->get_future().share();
        m_inFlight[key] = future;
        m_queue.push_back([this, promise, src, input, query, key, file] {
          RoiResult r{Kind::Ready, file, ""};
          try {
            const grid::Grid g = src.grid.empty() ? stream::decodeGrid(readAll(src.stream), src.stream.string()) : io::readGrid(src.grid.string());
            std::size_t rank = 0, count = 1;
            for (auto d : g.dims) {
              rank += d > 1 ? 1 : 0;
              count *= d;
            }
            compress::CompressSettings s;
            s.regions.push_back(roiRegion(query, rank));
            s.quantBits = 0;
            if (query.psnr) {
              s.target = compress::TargetKind::Psnr;
              s.targetValue = *query.psnr;
            } else {
              // Default rate: the served stream's own (same bytes, better where the client looks).
              double bpp = 2.0;
              std::error_code e;
              if (query.bpp) bpp = *query.bpp;
              else if (!src.stream.empty() && count > 0) bpp = 8.0 * double(std::filesystem::file_size(src.stream, e)) / double(count);
              s.target = compress::TargetKind::Bpp;
              s.targetValue = std::clamp(bpp, 0.05, 64.0);
            }
            ++m_compressions;
            const std::vector<std::uint8_t> bytes = compress::compressGrid(g, s);
            std::filesystem::create_directories(m_cacheDir);
            util::AtomicFile out((m_cacheDir / file).string());
            {
              std::ofstream f(out.tempPath(), std::ios::binary);
              f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
              if (!f.flush()) throw FileError(out.targetPath(), "cannot write");
            }
            out.commit();
          } catch (const InvalidArgument& e) {
            r = {Kind::BadRequest, "", e.what()};
          } catch (const std::exception& e) {
            r = {Kind::Failed, "", e.what()};
          }
          promise->set_value(r);
          std::lock_guard lock(m_mutex);
          m_inFlight.erase(key);
        });
      }
    }
    m_wake.notify_one();
    return future.get();
  } catch (const InvalidArgument& e) {
    return {Kind::BadRequest, "", e.what()};
  } catch (const std::exception& e) {
    return {Kind::Failed, "", e.what()};
  }
}

} // namespace splinewave::net

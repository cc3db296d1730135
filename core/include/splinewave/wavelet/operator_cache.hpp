// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A thread-safe, process-lifetime cache of operators keyed by (order, intervals): every banded
/// operator of the transform is built once per size and shared.
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace splinewave::wavelet {

template <class T> class OperatorCache {
public:
  /// The cached operator for (order, intervals), built by \p build() on first use. Building
  /// happens outside the lock; if two threads race, the first stored result wins.
  template <class Build> std::shared_ptr<const T> get(int order, std::size_t intervals, Build&& build) {
    const auto key = std::make_pair(order, intervals);
    {
      std::lock_guard lock(m_mutex);
      auto it = m_entries.find(key);
      if (it != m_entries.end()) return it->second;
    }
    auto value = std::make_shared<const T>(build());
    std::lock_guard lock(m_mutex);
    return m_entries.emplace(key, std::move(value)).first->second;
  }

private:
  std::mutex m_mutex;
  std::map<std::pair<int, std::size_t>, std::shared_ptr<const T>> m_entries;
};

} // namespace splinewave::wavelet

// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target for the client's reading of range responses: header lines as libcurl hands
// them over (ResponseHead::addLine), Content-Range, validators and checkResponse's verdict.
// Input: 8 bytes choosing the range asked and the size known, then header lines.
#include "splinewave/net/response_check.hpp"

#include <cstdlib>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace splinewave::net;
  if (size < 8) return 0;
  std::uint16_t a, b, c;
  std::memcpy(&a, data, 2);
  std::memcpy(&b, data + 2, 2);
  std::memcpy(&c, data + 4, 2);
  const bool cap = data[6] & 1, knownEtag = data[6] & 2;
  std::string_view text(reinterpret_cast<const char*>(data + 8), size - 8);
  ResponseHead head;
  while (!text.empty()) {
    const auto e = text.find('\n');
    head.addLine(text.substr(0, e == std::string_view::npos ? text.size() : e + 1));
    if (e == std::string_view::npos) break;
    text.remove_prefix(e + 1);
  }
  if (auto cr = parseContentRange(head.contentRange); cr && !cr->unsatisfied) {
    if (cr->first > cr->last || (cr->total && cr->last >= *cr->total)) std::abort();
  }
  const RangeAsk ask{std::min(a, b), std::max(a, b), cap};
  const Validator known = knownEtag ? Validator{"\"v\"", true} : Validator{};
  const ResponseVerdict v = checkResponse(head, ask, known, c);
  if (v.action == ResponseAction::Partial && (v.bodyOffset != ask.first || head.status != 206)) std::abort();
  if (v.action == ResponseAction::Whole && (v.bodyOffset != 0 || head.status != 200)) std::abort();
  if ((v.action == ResponseAction::Partial || v.action == ResponseAction::Whole) && !known.empty() && !v.validator.empty() &&
      !(v.validator == known))
    std::abort(); // never accept another version's bytes
  return 0;
}

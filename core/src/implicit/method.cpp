// SPDX-License-Identifier: AGPL-3.0-or-later
// Names of the crossing methods of paper §5 (B-spline search) and its baselines (§5.2, Figs. 19, 20).
#include "splinewave/implicit/method.hpp"

#include "splinewave/error.hpp"

namespace splinewave::implicit {

Method parseMethod(std::string_view name) {
  if (name == "bspline") return Method::BSpline;
  if (name == "linear") return Method::Linear;
  if (name == "mc") return Method::MarchingCubes;
  if (name == "bspline-mc") return Method::BSplineCubes;
  throw InvalidSetting("method", "crossing method must be one of bspline, linear, mc, bspline-mc, not \"" + std::string(name) + "\"");
}

std::string methodName(Method method) {
  switch (method) {
  case Method::BSpline: return "bspline";
  case Method::Linear: return "linear";
  case Method::MarchingCubes: return "mc";
  case Method::BSplineCubes: return "bspline-mc";
  }
  return "bspline";
}

} // namespace splinewave::implicit

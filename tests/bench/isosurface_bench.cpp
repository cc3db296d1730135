// SPDX-License-Identifier: AGPL-3.0-or-later
// Full-resolution isosurface of a volume (paper §5.2, Figs. 19, 20): the B-spline marching
// tetrahedra and marching cubes, linear marching tetrahedra and marching cubes, on T threads (default 1), best of R
// runs; prints one JSON object. Called by scripts/bench_isosurface.py, which adds VTK's extractors.
// Run: build/bin/isosurface_bench [VOLUME [TAU [REPEATS [THREADS [METHOD]]]]]   (default: the sample MRI, 40, 3, 1,
// every method; METHOD one name of parseMethod, e.g. bspline-mc, to time (and profile) that one alone)
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/interpolating_field.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/util/allocator_tuning.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace splinewave;

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char** argv) {
  util::tuneAllocator(argv);
  const std::string path = argc > 1 ? argv[1] : std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/volume/colin27_t1_1mm.nii.gz";
  const double tau = argc > 2 ? std::stod(argv[2]) : 40.0;
  const int repeats = argc > 3 ? std::max(1, std::stoi(argv[3])) : 3;
  const unsigned threads = argc > 4 ? unsigned(std::max(1, std::stoi(argv[4]))) : 1u;

  auto start = std::chrono::steady_clock::now();
  const grid::Grid grid = io::readGrid(path);
  const double readMs = msSince(start);
  grid::NdArray samples(grid.dims);
  samples.data = grid.values;

  start = std::chrono::steady_clock::now();
  const wavelet::BSplineField field = implicit::interpolatingField(samples);
  const double interpolateMs = msSince(start);

  std::printf("{\"volume\": \"%s\", \"dims\": [%zu, %zu, %zu], \"tau\": %g, \"repeats\": %d, \"threads\": %u, \"read_ms\": %.1f, "
              "\"interpolation_ms\": %.1f, \"methods\": {",
              path.c_str(), grid.dims[0], grid.dims[1], grid.dims[2], tau, repeats, threads, readMs, interpolateMs);
  std::vector<implicit::Method> methods = {implicit::Method::BSpline, implicit::Method::BSplineCubes,
                                          implicit::Method::Linear, implicit::Method::MarchingCubes};
  if (argc > 5) methods = {implicit::parseMethod(argv[5])};
  for (std::size_t m = 0; m < methods.size(); ++m) {
    double best = 1e300;
    implicit::IndexedSurface surface;
    for (int r = 0; r < repeats; ++r) {
      surface = {};
      start = std::chrono::steady_clock::now();
      surface = implicit::gridIsosurface(samples, &field, tau, methods[m], threads);
      best = std::min(best, msSince(start));
    }
    start = std::chrono::steady_clock::now();
    const mesh::TriMesh trimesh = implicit::toTriMesh(surface, tau);
    const double trimeshMs = msSince(start);
    std::printf("%s\"%s\": {\"extract_ms\": %.1f, \"triangles\": %zu, \"vertices\": %zu, \"to_trimesh_ms\": %.1f}",
                m ? ", " : "", implicit::methodName(methods[m]).c_str(), best, surface.triangles.size(),
                surface.points.size(), trimeshMs);
  }
  std::printf("}}\n");
  return 0;
}

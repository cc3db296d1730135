// SPDX-License-Identifier: AGPL-3.0-or-later
// Writes a few small valid .swv streams (1-, 2-, 3-D, no-data, constraints, all three coders, a bit-plane stream cut inside a pass) as the seed
// corpus of the decoder fuzzer. Usage: make_seeds OUTPUT_DIR
#include "splinewave/compress/compressor.hpp"

#include <cmath>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  using namespace splinewave;
  if (argc != 2) return 2;
  int index = 0;
  for (auto dims : {std::vector<std::size_t>{40}, std::vector<std::size_t>{13, 11}, std::vector<std::size_t>{7, 6, 5}}) {
    for (int variant = 0; variant < 6; ++variant) {
      grid::Grid g = grid::Grid::filled(dims, 0.0);
      for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = std::sin(0.3 * double(i)) * 50.0 + double(i % 7);
      compress::CompressSettings s;
      s.quantBits = 6 + 3 * (variant % 4);
      if (variant == 3) s.coder = stream::Coder::Context;
      if (variant >= 4) s.coder = stream::Coder::Bitplane; // 4: every pass, 5: cut for a rate (a partial pass)
      if (variant == 5) {
        // Just under the whole stream: the cut ends inside a pass.
        const double all = double(compress::compressGrid(g, s).size());
        s.quantBits = 0;
        s.target = compress::TargetKind::Bpp;
        s.targetValue = 8.0 * (all - 3.0) / double(g.size());
      }
      if (variant == 1) {
        g.noData.assign(g.size(), 0);
        g.noData[g.size() / 2] = 1;
        s.target = compress::TargetKind::KeepFraction;
        s.targetValue = 0.3;
      }
      if (variant == 2 && dims.size() >= 2) {
        constraint::Polyline p;
        p.rank = dims.size();
        p.coords.assign(p.rank * 2, 1.0);
        p.coords[p.rank] = 3.0;
        p.values = {1.0, 2.0};
        s.constraints = {p};
      }
      const auto bytes = compress::compressGrid(g, s);
      std::ofstream out(std::string(argv[1]) + "/seed" + std::to_string(index++) + ".swv", std::ios::binary);
      out.put(char(bytes.size() / 3)); // the harness's split byte
      out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
  }
  return 0;
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/sample_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace splinewave;
using grid::ValueType;

TEST(SampleCodec, StorableValueRoundsToNearestAndClamps) {
  EXPECT_EQ(io::storableValue(2.5, ValueType::Int16), 2.0); // ties to even
  EXPECT_EQ(io::storableValue(-2.6, ValueType::Int16), -3.0);
  EXPECT_EQ(io::storableValue(1e10, ValueType::Int32), 2147483647.0);
  EXPECT_EQ(io::storableValue(-1.0, ValueType::UInt32), 0.0);
  EXPECT_EQ(io::storableValue(-200.0, ValueType::Int8), -128.0);
  EXPECT_EQ(io::storableValue(std::nan(""), ValueType::UInt8), 0.0);
  EXPECT_EQ(io::storableValue(0.1, ValueType::Float32), double(0.1f));
  EXPECT_EQ(io::storableValue(1e300, ValueType::Float32), double(std::numeric_limits<float>::max()));
}

TEST(SampleCodec, EncodeDecodeRoundTripsInBothByteOrders) {
  const std::vector<double> in = {-5, 0, 7, 300};
  for (ValueType t : {ValueType::Int16, ValueType::Int32, ValueType::Float32, ValueType::Float64}) {
    for (bool swap : {false, true}) {
      std::vector<unsigned char> bytes(in.size() * grid::valueTypeSize(t));
      io::encodeSamples(in.data(), in.size(), t, swap, bytes.data());
      std::vector<double> out(in.size());
      io::decodeSamples(bytes.data(), in.size(), t, swap, out.data());
      EXPECT_EQ(out, in) << grid::valueTypeName(t) << swap;
    }
  }
}

TEST(SampleCodec, SwappedInt16IsBigEndian) {
  const double v = 258;
  unsigned char b[2];
  io::encodeSamples(&v, 1, ValueType::Int16, io::hostIsLittleEndian(), b);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[1], 2);
}

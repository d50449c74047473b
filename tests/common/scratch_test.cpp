// Scratch frames: nesting, zeroing, and arrays that stay put while the arena grows.

#include <gtest/gtest.h>

#include "core/common/scratch.hpp"

namespace gaitopt {
namespace {

TEST(Scratch, FramesNestAndReuseMemory) {
  double* first = nullptr;
  {
    Scratch<double> outer;
    first = outer.take(10);
    first[3] = 7.0;
    {
      Scratch<double> inner;
      double* b = inner.take(5);
      EXPECT_EQ(b, first + 10) << "inner frame continues after the outer one";
      b[0] = 1.0;
    }
    EXPECT_EQ(first[3], 7.0);
  }
  Scratch<double> again;
  double* reused = again.take(10);
  EXPECT_EQ(reused, first) << "released memory is reused, not reallocated";
  for (int i = 0; i < 10; ++i) EXPECT_EQ(reused[i], 0.0) << "taken arrays are zeroed";
}

TEST(Scratch, ArraysDoNotMoveWhenTheArenaGrows) {
  Scratch<double> frame;
  double* small = frame.take(100);
  small[99] = 42.0;
  double* big = frame.take(100000);  // larger than a block: a new block, `small` stays valid
  big[99999] = 1.0;
  EXPECT_EQ(small[99], 42.0);
  EXPECT_NE(big, small + 100);
}

}  // namespace
}  // namespace gaitopt

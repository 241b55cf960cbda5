// Path series semantics of OpenSees 3.8 (zero at and after the last uniform sample).
#include <gtest/gtest.h>

#include "wrisees/TimeSeries.h"

using namespace wrisees;

TEST(PathSeriesUniform, InterpolatesAndIsZeroAtTheLastSample) {
  PathSeriesUniform p(1, 0.5, {0.0, 1.0, 3.0}, 2.0, false, 0.0);
  EXPECT_DOUBLE_EQ(p.factor(-0.1), 0.0);
  EXPECT_DOUBLE_EQ(p.factor(0.25), 1.0);
  EXPECT_DOUBLE_EQ(p.factor(0.75), 4.0);
  EXPECT_DOUBLE_EQ(p.factor(1.0), 0.0);  // OpenSees: k+1 == N -> 0
  PathSeriesUniform last(1, 0.5, {0.0, 1.0, 3.0}, 2.0, true, 0.0);
  EXPECT_DOUBLE_EQ(last.factor(5.0), 6.0);
}

TEST(PathSeriesTimed, ExactAtSamplesZeroOutside) {
  PathSeriesTimed p(1, {1.0, 2.0, 4.0}, {0.0, 1.0, 0.0}, 1.0, false);
  EXPECT_DOUBLE_EQ(p.factor(0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.factor(2.0), 1.0);
  EXPECT_DOUBLE_EQ(p.factor(3.0), 0.5);
  EXPECT_DOUBLE_EQ(p.factor(4.0), 0.0);
  EXPECT_DOUBLE_EQ(p.factor(1.5), 0.5);  // search backwards from the hint
  EXPECT_DOUBLE_EQ(p.factor(4.5), 0.0);
}

// BPTS sample files: what is written is read back bit for bit; bad files are refused.
#include <gtest/gtest.h>

#include <fstream>

#include "SampleFile.h"

using namespace wri;

TEST(SampleFile, RoundTripAndErrors) {
  const std::string path = ::testing::TempDir() + "/samples.bin";
  std::vector<Sample> written;
  {
    SampleWriter w(path, TangentMode::CTS, -1);
    for (int n = 0; n < 5; ++n) {
      Sample s;
      s.time = 0.001 * n;
      s.xi = 0.1 * n;
      s.segment = n;
      s.u = Vec18::Random();
      s.v = Vec18::Random();
      s.dRw_du = Mat6x18::Random();
      s.dRr_du = Mat6x18::Random();
      s.dRw_dv = Mat6x18::Random();
      s.dRr_dv = Mat6x18::Random();
      w.write(s);
      written.push_back(s);
    }
  }
  SampleHeader h;
  auto r = readSamples(path, &h);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(h.count, 5u);
  EXPECT_EQ(h.side, 2u);
  EXPECT_EQ(h.tangentMode, 0u);
  for (int n = 0; n < 5; ++n) {
    EXPECT_EQ(r[n].segment, n);
    EXPECT_EQ(r[n].time, written[n].time);
    EXPECT_TRUE(r[n].u == written[n].u);
    EXPECT_TRUE(r[n].v == written[n].v);
    EXPECT_TRUE(r[n].dRr_du == written[n].dRr_du);
    EXPECT_TRUE(r[n].dRw_dv == written[n].dRw_dv);
  }
  {
    std::ofstream f(path, std::ios::binary);
    f << "not a sample file at all";
  }
  EXPECT_THROW(readSamples(path), std::runtime_error);
  EXPECT_THROW(readSamples("/no/such/file"), std::runtime_error);
}

// The progress line: a staged run has no planned total, and its step count must read as
// it is (it once printed "step 39040" for step 3904, which read as a step ten times
// shorter than the run's).
#include <gtest/gtest.h>

#include <sstream>

#include "progress.h"

namespace voidspan::cli {
namespace {

TEST(Progress, WithoutTotalPrintsTheStepAlone) {
  std::ostringstream os;
  Progress p(os, true, 0);  // a terminal draws at the first due call
  p.update(3904, 0.1719);
  EXPECT_NE(os.str().find("step 3904  t = 0.1719 s"), std::string::npos) << os.str();
  EXPECT_EQ(os.str().find("39040"), std::string::npos) << os.str();
}

TEST(Progress, WithTotalPrintsStepOfTotal) {
  std::ostringstream os;
  Progress p(os, true, 10000);
  p.update(3904, 0.1719);
  EXPECT_NE(os.str().find("step 3904/10000  t = 0.1719 s"), std::string::npos) << os.str();
}

}  // namespace
}  // namespace voidspan::cli

// Whole numbers beyond what their C++ type holds are refused, never converted (issue 15:
// 1e300 steps reached static_cast<std::int64_t>, undefined behaviour, and main's
// NumberRule::count has no upper bound, so calibrate's options or a sheet's fibre count
// of 1e12 reached static_cast<int>).
#include <gtest/gtest.h>

#include "config_reader.h"

namespace voidspan::cli {
namespace {

struct Read {
  Json doc;
  ConfigErrors errors;
  Json resolved;
  ObjectReader r{&doc, "", errors, resolved};
  explicit Read(const char* text) : doc(Json::parse(text)) {}
  std::string message() const { return errors.empty() ? "" : errors.all().front().pointer + ": " + errors.all().front().message; }
};

TEST(WholeNumber, BeyondTwoToThe53IsRefused) {
  Read in(R"({"steps": 1e300, "ok": 9007199254740992})");
  EXPECT_EQ(in.r.integer("ok", NumberRule::count(0)), 9007199254740992LL);
  EXPECT_TRUE(in.errors.empty()) << in.message();
  EXPECT_EQ(in.r.integer("steps", NumberRule::count(0)), 0);
  EXPECT_EQ(in.message(), "/steps: must be a whole number >= 0 and at most 9007199254740992 = 2^53 (beyond, a JSON "
                          "number no longer holds every whole number) in magnitude, got 1e+300");
}

TEST(WholeNumber, AnIntFieldBeyondTheIntRangeIsRefused) {
  Read in(R"({"budget_runs": 1e12, "workers": 2147483647})");
  EXPECT_EQ(in.r.integer32("workers", NumberRule::count(1), 1), 2147483647);
  EXPECT_TRUE(in.errors.empty()) << in.message();
  EXPECT_EQ(in.r.integer32("budget_runs", NumberRule::count(1), 100), 100);  // the default, and reported
  EXPECT_NE(in.message().find("/budget_runs: must be a whole number >= 1 and at most 2147483647"), std::string::npos)
      << in.message();
  EXPECT_EQ(in.r.integer32("absent", NumberRule::count(1), 7), 7);
}

}  // namespace
}  // namespace voidspan::cli

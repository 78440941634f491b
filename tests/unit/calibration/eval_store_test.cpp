// Evaluation store: exact round trip, keys, and survival of a kill mid-write.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "calibration/eval_codec.h"
#include "calibration/eval_store.h"
#include "calibration/param_space.h"

namespace voidspan::calib {
namespace {

namespace fs = std::filesystem;

/// A store file in a fresh directory, removed with the directory at scope end.
class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : dir_(fs::temp_directory_path() / ("voidspan_store_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  fs::path file() const { return dir_ / kStoreFileName; }

 private:
  fs::path dir_;
};

StoreRecord sample(std::uint64_t seed, double u) {
  StoreRecord r;
  r.protocol = "0123456789abcdef";
  r.seed = seed;
  r.names = {"k_n", "kt_over_kn", "mu"};
  r.theta = {1e5 * (1 + u), 0.3, 0.1 + 0.2};  // 0.1 + 0.2 is not 0.3: tests the digits
  r.fitted = {"k_n", "mu"};
  r.unit = {u, 1.0 / 3.0};
  r.key = evaluation_key(r.protocol, r.unit, seed);
  r.outcome.ok = true;
  r.outcome.outputs = {{"phi_peak", 0.7853981633974483 + u}, {"E50", 1.2345678901234567e7}, {"tiny", 1e-300}};
  r.outcome.wall_s = 12.5;
  r.version = library_version();
  return r;
}

TEST(EvalStore, RecordsRoundTripBitwise) {
  const Scratch scratch("roundtrip");
  const fs::path p = scratch.file();
  {
    EvalStore s(p.string(), StoreMode::overwrite);
    for (int k = 0; k < 3; ++k) s.append(sample(100 + k, 0.1 * k));
    StoreRecord failed = sample(7, 0.9);
    failed.outcome = EvalOutcome{{}, false, "porosity \"0.35\" not reached", 3.0};
    s.append(failed);
  }
  EvalStore s(p.string(), StoreMode::resume);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_TRUE(s.warnings().empty());
  const StoreRecord want = sample(101, 0.1);
  const StoreRecord* got = s.find(want.key);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->outcome.outputs, want.outcome.outputs);  // bitwise double equality
  EXPECT_EQ(got->theta, want.theta);
  EXPECT_EQ(got->unit, want.unit);
  EXPECT_EQ(got->names, want.names);
  EXPECT_EQ(got->seed, 101u);
  const StoreRecord* f = s.find(sample(7, 0.9).key);
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(f->outcome.ok);
  EXPECT_EQ(f->outcome.error, "porosity \"0.35\" not reached");
}

TEST(EvalStore, TruncatedLastLineIsIgnoredWithAWarningAndCutOff) {
  const Scratch scratch("truncated");
  const fs::path p = scratch.file();
  {
    EvalStore s(p.string(), StoreMode::overwrite);
    s.append(sample(1, 0.1));
    s.append(sample(2, 0.2));
  }
  {  // a kill in the middle of the third write
    const std::string line = encode_record(sample(3, 0.3));
    std::ofstream(p, std::ios::app) << line.substr(0, line.size() / 2);
  }
  {
    EvalStore s(p.string(), StoreMode::resume);
    EXPECT_EQ(s.size(), 2u);
    ASSERT_EQ(s.warnings().size(), 1u);
    EXPECT_NE(s.warnings()[0].find(":3: incomplete last record"), std::string::npos) << s.warnings()[0];
    EXPECT_EQ(s.find(sample(3, 0.3).key), nullptr);
    s.append(sample(3, 0.3));  // the interrupted run, run again
  }
  EvalStore s(p.string(), StoreMode::resume);
  EXPECT_EQ(s.size(), 3u);
  EXPECT_TRUE(s.warnings().empty());
  EXPECT_NE(s.find(sample(3, 0.3).key), nullptr);
}

TEST(EvalStore, DamageBeforeTheLastLineIsAnError) {
  const Scratch scratch("damaged");
  const fs::path p = scratch.file();
  std::ofstream(p) << encode_record(sample(1, 0.1)) << "\n{\"key\": oops\n" << encode_record(sample(2, 0.2)) << "\n";
  EXPECT_THROW(EvalStore(p.string(), StoreMode::resume), std::runtime_error);
  EvalStore fresh(p.string(), StoreMode::overwrite);
  EXPECT_EQ(fresh.size(), 0u);
  EXPECT_EQ(fs::file_size(p), 0u);
}

TEST(EvalStore, InMemoryStoreKeepsRecordsWithoutAFile) {
  EvalStore s;
  s.append(sample(5, 0.5));
  EXPECT_EQ(s.size(), 1u);
  EXPECT_NE(s.find(sample(5, 0.5).key), nullptr);
  EXPECT_EQ(s.count_other_protocol("0123456789abcdef"), 0u);
  EXPECT_EQ(s.count_other_protocol("ffffffffffffffff"), 1u);
}

TEST(EvalStore, KeyRoundsTheUnitPointTo1e9) {
  const std::string h = "00000000000000aa";
  EXPECT_EQ(evaluation_key(h, {0.25, 0.5}, 3), evaluation_key(h, {0.25 + 1e-11, 0.5}, 3));
  EXPECT_NE(evaluation_key(h, {0.25, 0.5}, 3), evaluation_key(h, {0.25 + 2e-9, 0.5}, 3));
  EXPECT_NE(evaluation_key(h, {0.25, 0.5}, 3), evaluation_key(h, {0.25, 0.5}, 4));
}

TEST(EvalStore, ProtocolHashCoversSetupAndBounds) {
  auto defs = default_dem_params(0.01, 10e3);
  const ParamSpace a(defs);
  defs[2].upper = 0.9;
  const ParamSpace b(defs);
  EXPECT_EQ(protocol_hash("triaxial n=0.342", a), protocol_hash("triaxial n=0.342", a));
  EXPECT_NE(protocol_hash("triaxial n=0.342", a), protocol_hash("triaxial n=0.350", a));
  EXPECT_NE(protocol_hash("triaxial n=0.342", a), protocol_hash("triaxial n=0.342", b));
}

TEST(EvalCodec, RequestsAndOutcomesRoundTrip) {
  const EvalRequest r{{1.0 / 3.0, 2e-17, 123456.789}, 0xfffffffffffffff1ULL};
  const auto [index, back] = decode_request(encode_request(42, r));
  EXPECT_EQ(index, 42u);
  EXPECT_EQ(back.theta_physical, r.theta_physical);
  EXPECT_EQ(back.seed, r.seed);
  WireOutcome w;
  w.index = 7;
  w.outcome.outputs["nu"] = 0.2;
  w.outcome.ok = true;
  w.abort = "rank 2: bad_alloc";
  const WireOutcome wb = decode_outcome(encode_outcome(w));
  EXPECT_EQ(wb.index, 7u);
  EXPECT_EQ(wb.outcome.outputs, w.outcome.outputs);
  EXPECT_EQ(wb.abort, w.abort);
  EXPECT_THROW(decode_outcome("{\"index\": 1"), std::runtime_error);
}

}  // namespace
}  // namespace voidspan::calib

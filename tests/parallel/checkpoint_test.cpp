// parallel/checkpoint: records survive reopening, a torn or corrupt tail is dropped (and not
// glued to the next record), another run's file is refused; parallel::distribute runs each job
// once, skips known ones and returns results in index order whatever the hand-out order;
// from_root gives one process its bytes and errors; fixed-size matrices round-trip bit for bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "geometry/errors.hpp"
#include "parallel/bytes.hpp"
#include "parallel/checkpoint.hpp"
#include "parallel/jobs.hpp"

namespace {

namespace fs = std::filesystem;
using asmplan::parallel::Checkpoint;

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    file_ = fs::temp_directory_path() / ("asmplan-checkpoint-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove(file_);
  }
  void TearDown() override { fs::remove(file_); }
  std::string text() const {
    std::ifstream in(file_, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path file_;
};

TEST_F(CheckpointFile, RecordsComeBackAfterReopening) {
  {
    Checkpoint c(file_, "tool", 42, 4);
    EXPECT_EQ(c.recorded(), 0U);
    const auto r = c.records();
    r.on_result(2, std::string("two\n\0bytes", 10));
    r.on_result(0, "");
  }
  Checkpoint c(file_, "tool", 42, 4);
  EXPECT_EQ(c.recorded(), 2U);
  const auto known = c.records().known;
  ASSERT_EQ(known.size(), 4U);
  EXPECT_EQ(known[0], std::string());
  EXPECT_FALSE(known[1]);
  EXPECT_EQ(known[2], std::string("two\n\0bytes", 10));
  EXPECT_FALSE(known[3]);
  // The header line is JSON with format and version (docs/formats.md).
  EXPECT_THAT(text(), ::testing::StartsWith("{\"asmplan\":"));
  EXPECT_THAT(text(), ::testing::HasSubstr("\"format\":\"asmplan.checkpoint\""));
}

TEST_F(CheckpointFile, TornLastLineIsDroppedAndTheNextRecordStartsOnItsOwnLine) {
  {
    Checkpoint c(file_, "tool", 7, 3);
    c.records().on_result(0, "first");
    c.records().on_result(1, "second");
  }
  const std::string whole = text();
  fs::resize_file(file_, whole.size() - 5);  // a kill in the middle of writing record 1
  {
    Checkpoint c(file_, "tool", 7, 3);
    EXPECT_EQ(c.recorded(), 1U);
    c.records().on_result(2, "third");
  }
  Checkpoint c(file_, "tool", 7, 3);
  EXPECT_EQ(c.recorded(), 2U);
  EXPECT_EQ(c.records().known[0], "first");
  EXPECT_FALSE(c.records().known[1]);
  EXPECT_EQ(c.records().known[2], "third");
}

TEST_F(CheckpointFile, CorruptRecordIsNotBelieved) {
  {
    Checkpoint c(file_, "tool", 7, 2);
    c.records().on_result(0, "abc");  // 616263 in hex
  }
  std::string t = text();
  const std::size_t at = t.find("616263");
  ASSERT_NE(at, std::string::npos);
  t[at] = '7';  // a flipped digit: the checksum no longer matches
  std::ofstream(file_, std::ios::binary | std::ios::trunc) << t;
  Checkpoint c(file_, "tool", 7, 2);
  EXPECT_EQ(c.recorded(), 0U);
}

TEST_F(CheckpointFile, AnotherRunsFileIsRefusedWithOneLine) {
  { Checkpoint c(file_, "tool", 7, 2); }
  for (auto [key, jobs] : {std::pair<std::uint64_t, std::size_t>{8, 2}, {7, 3}}) {
    try {
      Checkpoint c(file_, "tool", key, jobs);
      ADD_FAILURE() << "accepted key " << key << " jobs " << jobs;
    } catch (const asmplan::InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("was written by another run"));
      EXPECT_THAT(std::string(e.what()), ::testing::Not(::testing::HasSubstr("\n")));
    }
  }
  std::ofstream(file_, std::ios::binary | std::ios::trunc) << "{\"format\":\"something else\"}\n";
  EXPECT_THROW(Checkpoint(file_, "tool", 7, 2), asmplan::InputError);
}

TEST(RunKey, DependsOnEveryOptionAndItsOrder) {
  using asmplan::parallel::RunKey;
  const auto a = RunKey().option("seed", "1").option("trials", "10").value();
  EXPECT_EQ(a, RunKey().option("seed", "1").option("trials", "10").value());
  EXPECT_NE(a, RunKey().option("seed", "2").option("trials", "10").value());
  EXPECT_NE(a, RunKey().option("seed", "1").option("trials", "11").value());
  EXPECT_NE(a, RunKey().option("seed", "1trials=10").value());
}

TEST(Distribute, EachPendingJobOnceResultsInIndexOrder) {
  constexpr std::size_t n = 50;
  std::vector<std::atomic<int>> runs(n);
  asmplan::parallel::Jobs jobs;
  jobs.count = n;
  for (std::size_t i = 0; i < n; ++i) jobs.cost.push_back(static_cast<double>(i % 7));  // not index order
  jobs.threads = 3;
  jobs.run = [&](std::size_t i) {
    ++runs[i];
    asmplan::parallel::ByteWriter w;
    w.u64(i * i);
    return std::move(w).bytes();
  };
  asmplan::parallel::Records records;
  records.known.resize(n);
  records.known[5] = "known";
  std::vector<std::size_t> reported;
  records.on_result = [&](std::size_t i, const std::string&) { reported.push_back(i); };
  const std::vector<std::string> results = asmplan::parallel::distribute(jobs, records);
  ASSERT_EQ(results.size(), n);
  EXPECT_EQ(results[5], "known");
  EXPECT_EQ(runs[5], 0);
  EXPECT_EQ(reported.size(), n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 5) continue;
    EXPECT_EQ(runs[i], 1) << i;
    asmplan::parallel::ByteReader r(results[i]);
    EXPECT_EQ(r.u64(), i * i);
  }
}

TEST(Bytes, DoublesRoundTripBitForBit) {
  asmplan::parallel::ByteWriter w;
  const std::vector<double> values = {0.1, -0.0, 1e-310, 3.0 / 7.0};
  w.f64s(values);
  w.ints(std::vector<int>{-3, 0, 2147483647});
  const std::string bytes = std::move(w).bytes();
  asmplan::parallel::ByteReader r(bytes);
  const std::vector<double> back = r.f64s();
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(std::memcmp(&back[i], &values[i], sizeof(double)), 0);
  EXPECT_EQ(r.ints<int>(), (std::vector<int>{-3, 0, 2147483647}));
  EXPECT_TRUE(r.done());
  EXPECT_THROW(r.u64(), std::runtime_error);
}

TEST(Bytes, FixedSizeMatricesRoundTripInStorageOrder) {
  asmplan::parallel::ByteWriter w;
  const std::array<double, 4> m = {1.5, -0.0, 1e-310, 3.0 / 7.0};
  w.dense(m);
  const std::string bytes = std::move(w).bytes();
  ASSERT_EQ(bytes.size(), 32U);  // no length: the reader knows the size
  asmplan::parallel::ByteReader first(bytes);
  EXPECT_EQ(first.f64(), 1.5);  // entry 0 first
  asmplan::parallel::ByteReader r(bytes);
  std::array<double, 4> back{};
  r.dense(back);
  EXPECT_EQ(std::memcmp(back.data(), m.data(), sizeof m), 0);
  EXPECT_TRUE(r.done());
}

TEST(FromRoot, OneProcessGetsTheBytesAndTheInputError) {
  int reads = 0;
  EXPECT_EQ(asmplan::parallel::from_root([&] {
              ++reads;
              return std::string("loaded\0bytes", 12);
            }),
            std::string("loaded\0bytes", 12));
  EXPECT_EQ(reads, 1);
  try {
    (void)asmplan::parallel::from_root([]() -> std::string { throw asmplan::InputError("cell.json: no such file"); });
    FAIL() << "no InputError";
  } catch (const asmplan::InputError& e) {
    EXPECT_STREQ(e.what(), "cell.json: no such file");
  }
  asmplan::parallel::on_root([&] { ++reads; });
  EXPECT_EQ(reads, 2);
}

}  // namespace

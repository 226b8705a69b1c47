// core/parallel.hpp's loop and clip/batch.hpp's batch calls: the outcome is
// that of the plain loop in input order, whatever the number of threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "clipkit/clip/batch.hpp"

using namespace clipkit;

TEST(ParallelFor, EveryIndexOnceAndResultsInOrder) {
  for (unsigned jobs : {1u, 2u, 3u, 8u, 0u}) {
    std::vector<int> hits(1000, 0);
    std::vector<std::uint64_t> out(1000);
    parallel_for(hits.size(), jobs, [&](std::size_t i) {
      ++hits[i];
      out[i] = i * i;
    });
    for (std::size_t i = 0; i < hits.size(); ++i) {
      ASSERT_EQ(hits[i], 1) << "jobs " << jobs << " index " << i;
      ASSERT_EQ(out[i], i * i);
    }
  }
  parallel_for(0, 4, [](std::size_t) { FAIL() << "no index in an empty range"; });
}

TEST(ParallelFor, TheSmallestFailingIndexWinsAndEverythingBelowItRan) {
  for (unsigned jobs : {1u, 2u, 4u, 16u}) {
    std::vector<std::atomic<int>> ran(2000);
    try {
      parallel_for(ran.size(), jobs, [&](std::size_t i) {
        ran[i] = 1;
        if (i == 1500 || i == 37 || i == 38) throw std::runtime_error("index " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "index 37") << "jobs " << jobs;
    }
    for (std::size_t i = 0; i < 37; ++i) ASSERT_EQ(ran[i], 1) << "jobs " << jobs << " index " << i;
    if (jobs == 1) {
      for (std::size_t i = 38; i < ran.size(); ++i) ASSERT_EQ(ran[i], 0) << "sequential: stops";
    }
  }
}

TEST(ParallelFor, ResolveJobs) {
  EXPECT_EQ(resolve_jobs(3), 3u);
  EXPECT_GE(resolve_jobs(0), 1u);
  EXPECT_EQ(resolve_jobs(100000), kMaxJobs);
}

namespace {
// Random rings of n vertices in [0, 100)^2 (self-intersecting).
MultiPolygon<double> random_polygon(std::mt19937_64& rng, std::size_t n) {
  std::uniform_int_distribution<int> v(0, 99);
  Ring<double> r;
  for (std::size_t i = 0; i < n; ++i) r.push_back({double(v(rng)), double(v(rng))});
  return {Polygon<double>(r)};
}
}  // namespace

TEST(BooleanBatch, EqualsTheOneByOneCallsForAnyNumberOfThreads) {
  std::mt19937_64 rng(7);
  std::vector<BooleanCase<double>> cases;
  for (int k = 0; k < 40; ++k) cases.push_back({random_polygon(rng, 20), random_polygon(rng, 20)});
  BooleanOptions o;
  o.fill = FillRule::nonzero;
  std::vector<MultiPolygon<double>> expected;
  for (const auto& c : cases)
    expected.push_back(boolean_op<FloatKernel>(BooleanOp::xor_, c.a, c.b, o).polygons);
  for (unsigned jobs : {1u, 2u, 5u}) {
    const auto got = boolean_batch<FloatKernel>(BooleanOp::xor_, cases, o, jobs);
    ASSERT_EQ(got.size(), cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i)
      ASSERT_EQ(got[i].polygons, expected[i]) << "jobs " << jobs << " case " << i;
  }
}

TEST(BooleanBatch, TheFirstBadCaseIsTheErrorNamingItsIndex) {
  std::vector<BooleanCase<double>> cases(6);
  const Polygon<double> sq(Ring<double>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  for (auto& c : cases) c = {{sq}, {sq}};
  cases[4].a = {Polygon<double>(Ring<double>{{0, 0}, {1e300, 0}, {0, 1}})};
  cases[2].b = {Polygon<double>(Ring<double>{{0, 0}, {0x1p-1000, 0}, {0, 1}})};
  for (unsigned jobs : {1u, 3u}) {
    try {
      boolean_batch<FloatKernel>(BooleanOp::union_, cases, {}, jobs);
      FAIL() << "no error";
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind("case 2: ", 0), 0u) << e.what();
    }
  }
}

TEST(ClipBatch, EqualsTheOneByOneCalls) {
  std::mt19937_64 rng(11);
  std::vector<Polygon<std::int32_t>> polys;
  std::uniform_int_distribution<int> v(-50, 150);
  for (int k = 0; k < 60; ++k) {
    Ring<std::int32_t> r;
    for (int i = 0; i < 12; ++i) r.push_back({v(rng), v(rng)});
    polys.emplace_back(r);
  }
  const Box2<std::int32_t> w{0, 0, 100, 100};
  for (unsigned jobs : {1u, 2u, 7u}) {
    const auto got = clip_batch<FixedKernel>(polys, w, {}, jobs);
    ASSERT_EQ(got.size(), polys.size());
    for (std::size_t i = 0; i < polys.size(); ++i)
      ASSERT_EQ(got[i], clip_polygon<FixedKernel>(polys[i], w)) << "jobs " << jobs << " " << i;
  }
}

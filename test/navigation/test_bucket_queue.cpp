#include "proxnav/navigation/bucket_queue.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using proxnav::navigation::BucketQueue;

TEST(BucketQueue, PopsSmallestKeyFirstAndTheLastPushedAmongEqualKeys) {
  BucketQueue q;
  q.reset(100);
  q.push(10, 1);
  q.push(12, 2);
  q.push(10, 3);
  q.push(11, 4);
  q.push(10, 5);
  EXPECT_EQ(q.size(), 5u);
  std::vector<std::pair<std::uint64_t, int>> got;
  while (!q.empty()) {
    const std::uint64_t k = q.top_key();
    got.emplace_back(k, q.pop());
  }
  const std::vector<std::pair<std::uint64_t, int>> want{{10, 5}, {10, 3}, {10, 1}, {11, 4}, {12, 2}};
  EXPECT_EQ(got, want);
}

// A Dijkstra-like workload: every push lies within `span` above the last popped key, many keys
// repeat, and the keys run far past the number of buckets (the circular array wraps many times).
TEST(BucketQueue, InterleavedPushesMatchAReferenceAcrossManyWraps) {
  constexpr std::uint64_t kSpan = 300;  // 512 buckets
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> step(0, kSpan);
  std::uniform_int_distribution<int> pushes(0, 2);
  BucketQueue q;
  q.reset(kSpan);
  std::map<std::uint64_t, std::vector<int>> ref;  // key -> indices in push order (pop from back)
  std::uint64_t last = 0;
  int next = 0, popped = 0;
  q.push(0, next);
  ref[0].push_back(next++);
  while (!ref.empty() && popped < 30000) {
    const auto first = ref.begin();
    const int want = first->second.back();
    ASSERT_EQ(q.top_key(), first->first) << "pop " << popped;
    ASSERT_EQ(q.pop(), want) << "pop " << popped;
    last = first->first;
    first->second.pop_back();
    if (first->second.empty()) ref.erase(first);
    ++popped;
    for (int i = q.size() < 2 ? 2 : pushes(rng); i > 0 && next < 40000; --i) {
      const std::uint64_t key = last + step(rng) / (i == 1 ? 1 : 50);  // some land on `last`
      q.push(key, next);
      ref[key].push_back(next++);
    }
    ASSERT_EQ(q.size(), [&] {
      std::size_t n = 0;
      for (const auto& [k, v] : ref) n += v.size();
      return n;
    }());
  }
  EXPECT_GT(last, 20 * 512u);  // wrapped the array many times
  EXPECT_GT(popped, 20000);
}

TEST(BucketQueue, ResetForgetsLeftoversAndTheLastKey) {
  BucketQueue q;
  q.reset(10);
  q.push(5, 1);
  q.push(7, 2);
  q.push(9, 3);
  EXPECT_EQ(q.pop(), 1);  // last popped key 5; 7 and 9 left over
  q.reset(10);
  EXPECT_TRUE(q.empty());
  q.push(1000, 4);  // far from the old keys: the window starts at the first push
  q.push(1003, 5);
  EXPECT_EQ(q.pop(), 4);
  EXPECT_EQ(q.pop(), 5);
  EXPECT_TRUE(q.empty());
}

TEST(BucketQueue, RefusesKeysOutsideTheWindow) {
  BucketQueue q;
  q.reset(100);  // 128 buckets
  q.push(50, 1);
  EXPECT_EQ(q.pop(), 1);
  EXPECT_THROW(q.push(49, 2), std::logic_error);       // below the last popped key
  EXPECT_THROW(q.push(50 + 128, 3), std::logic_error);  // would share a bucket with key 50
  q.push(50 + 127, 4);
  EXPECT_EQ(q.top_key(), 177u);
}

}  // namespace

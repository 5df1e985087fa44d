#include "proxnav/navigation/radix_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <random>
#include <utility>
#include <vector>

using proxnav::navigation::RadixHeap;

namespace {
std::vector<std::pair<double, int>> drain(RadixHeap& h) {
  std::vector<std::pair<double, int>> out;
  while (!h.empty()) {
    const auto e = h.pop();
    out.emplace_back(e.key, e.index);
  }
  return out;
}
}  // namespace

TEST(RadixHeap, PopsInKeyThenIndexOrder) {
  RadixHeap h;
  h.push(2.5, 7);
  h.push(0.125, 3);
  h.push(2.5, 1);
  h.push(1e-300, 9);
  h.push(0.0, 4);
  h.push(1e10, 2);
  h.push(0.125, 0);
  EXPECT_EQ(h.size(), 7u);
  const std::vector<std::pair<double, int>> want = {{0.0, 4},   {1e-300, 9}, {0.125, 0}, {0.125, 3},
                                                    {2.5, 1},   {2.5, 7},    {1e10, 2}};
  EXPECT_EQ(drain(h), want);
  EXPECT_TRUE(h.empty());
}

// A Dijkstra-like use: keys pushed after a pop are at least the popped key, except for keys an
// ulp below it (rounding), which must still come out in (key, index) order.
TEST(RadixHeap, InterleavedPushesMatchASortedReference) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> step(0.0, 0.3);
  std::uniform_int_distribution<int> index(0, 50);
  std::uniform_int_distribution<int> kind(0, 9);
  RadixHeap h;
  // The reference: a binary heap on (key, index), smallest first.
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                      std::greater<>>
      ref;
  double last = 0.0;
  auto push = [&](double k, int i) {
    h.push(k, i);
    ref.emplace(k, i);
  };
  push(0.0, 0);
  long pops = 0, below_last = 0, ties = 0;
  while (!ref.empty()) {
    const auto want = ref.top();
    ref.pop();
    const auto got = h.pop();
    ASSERT_EQ(got.key, want.first) << "pop " << pops;
    ASSERT_EQ(got.index, want.second) << "pop " << pops;
    last = got.key;
    ++pops;
    const int n = pops < 15000 ? 2 : 0;  // grow, then drain
    for (int j = 0; j < n; ++j) {
      const int k = kind(rng);
      if (k == 0) {
        push(std::nextafter(last, 0.0), index(rng));  // one ulp below the last pop
        ++below_last;
      } else if (k == 1) {
        push(last, index(rng));  // an exact tie with the last pop
        ++ties;
      } else {
        push(last + step(rng), index(rng));
      }
    }
  }
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(pops, 1 + 2 * 14999);
  EXPECT_GT(below_last, 1000);
  EXPECT_GT(ties, 1000);
}

TEST(RadixHeap, ClearForgetsEntriesAndTheLastKey) {
  RadixHeap h;
  h.push(5.0, 1);
  h.push(9.0, 2);
  EXPECT_EQ(h.pop().index, 1);
  h.clear();
  EXPECT_TRUE(h.empty());
  // Keys below the previous run's last pop are ordinary keys again.
  h.push(3.0, 8);
  h.push(1.0, 6);
  h.push(2.0, 5);
  const std::vector<std::pair<double, int>> want = {{1.0, 6}, {2.0, 5}, {3.0, 8}};
  EXPECT_EQ(drain(h), want);
}

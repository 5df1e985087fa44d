// RadixHeap: a monotone priority queue of (key >= 0, cell index) pairs for grid searches.
// Pops in (key, index) order; pushing costs a few instructions, popping is amortised cheap.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace proxnav::navigation {

/// A radix heap (Ahuja, Mehlhorn, Orlin, Tarjan 1990) on the bit patterns of non-negative
/// doubles, whose integer order is their numeric order. Keys must be >= 0 and not NaN.
///
/// It serves searches whose popped keys never decrease (Dijkstra, A* with a consistent
/// heuristic). A key pushed below the last popped one (rounding can do that by an ulp) is still
/// popped in the right place: it goes to bucket 0, which is ordered exactly. Entries are never
/// updated in place: a search pushes a node again when its key improves and skips the stale
/// entry later, so the order in which a search meets its *current* entries is exactly the
/// (key, index) order of an indexed heap with decrease-key.
class RadixHeap {
 public:
  struct Entry {
    double key;
    std::int32_t index;
  };

  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    mask_ = 0;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  void push(double key, std::int32_t index) {
    const std::uint64_t k = std::bit_cast<std::uint64_t>(key);
    place({k, index});
    ++size_;
  }

  /// Removes and returns the entry with the smallest (key, index). The heap must not be empty.
  Entry pop() {
    auto& zero = buckets_[0];
    if (zero.empty()) refill();
    std::pop_heap(zero.begin(), zero.end(), after);
    const Item top = zero.back();
    zero.pop_back();
    --size_;
    return {std::bit_cast<double>(top.key), top.index};
  }

 private:
  struct Item {
    std::uint64_t key;
    std::int32_t index;
  };
  // Heap order for bucket 0 (std heaps put the largest first): "a after b".
  static bool after(const Item& a, const Item& b) {
    return a.key > b.key || (a.key == b.key && a.index > b.index);
  }
  // Bucket 0 holds keys <= last_ (a binary heap, usually of one or two entries); bucket i >= 1
  // holds keys whose highest bit differing from last_ is bit i - 1.
  void place(const Item& it) {
    if (it.key <= last_) {
      buckets_[0].push_back(it);
      std::push_heap(buckets_[0].begin(), buckets_[0].end(), after);
      return;
    }
    const int b = 64 - std::countl_zero(it.key ^ last_);
    buckets_[b].push_back(it);
    mask_ |= std::uint64_t{1} << (b - 1);
  }
  // Bucket 0 is empty: the lowest non-empty bucket holds the minimum; make it last_ and spread
  // that bucket over the lower ones (each entry moves down at least one bucket).
  void refill() {
    const int b = std::countr_zero(mask_) + 1;
    auto& src = buckets_[b];
    std::uint64_t m = src.front().key;
    for (const Item& it : src) m = it.key < m ? it.key : m;
    last_ = m;
    mask_ &= ~(std::uint64_t{1} << (b - 1));
    for (const Item& it : src) place(it);
    src.clear();
  }

  std::array<std::vector<Item>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::uint64_t mask_ = 0;  // bit i - 1 set when bucket i is non-empty
  std::size_t size_ = 0;
};

}  // namespace proxnav::navigation

// BucketQueue: a monotone priority queue of (integer key, cell index) for grid searches (Dial).
// O(1) push, pop scans a bitmap of a circular bucket array; last in, first out among equal keys.
// Each bucket is a singly linked stack of entries in one shared pool (popped entries are reused),
// so a push or pop touches one small head array and a pool the size of the queue, not one heap
// block per bucket.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace proxnav::navigation {

/// Dial's bucket queue on a circular array of buckets, one per key value. It serves searches
/// whose popped keys never decrease and whose queued keys never lie more than `span` above the
/// last popped key (A* with integer edge costs and a consistent integer heuristic: span = twice
/// the largest edge cost). Among entries of equal key the last pushed leaves first, which sends
/// A* straight along a corridor of equal f instead of widening it.
class BucketQueue {
 public:
  /// Empties the queue and makes room for keys up to `span` above the smallest queued key.
  void reset(std::uint64_t span) {
    const std::size_t want = std::bit_ceil(std::max<std::uint64_t>(64, span + 1));
    if (head_.size() != want) {
      head_.assign(want, kNone);
      bits_.assign(want / 64, 0);
    } else if (size_ != 0) {  // empty the buckets left over, found through the bitmap
      for (std::size_t w = 0; w < bits_.size(); ++w) {
        for (std::uint64_t word = bits_[w]; word != 0; word &= word - 1)
          head_[w * 64 + static_cast<std::size_t>(std::countr_zero(word))] = kNone;
        bits_[w] = 0;
      }
    }
    pool_.clear();
    free_ = kNone;
    mask_ = want - 1;
    cur_ = 0;
    size_ = 0;
    started_ = false;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  /// Queues `index` under `key`; key must be >= the last popped key and within the span of it.
  void push(std::uint64_t key, std::int32_t index) {
    if (!started_) {
      cur_ = key;
      started_ = true;
    }
    if (key < cur_ || key - cur_ > mask_)
      throw std::logic_error("BucketQueue: key outside the window of the last popped key");
    const auto b = static_cast<std::size_t>(key & mask_);
    std::int32_t e = free_;
    if (e != kNone) {
      free_ = pool_[static_cast<std::size_t>(e)].next;
    } else {
      e = static_cast<std::int32_t>(pool_.size());
      pool_.emplace_back();
    }
    pool_[static_cast<std::size_t>(e)] = {index, head_[b]};
    head_[b] = e;
    bits_[b >> 6] |= std::uint64_t{1} << (b & 63);
    ++size_;
  }

  /// The smallest key queued. The queue must not be empty.
  std::uint64_t top_key() {
    advance();
    return cur_;
  }

  /// Removes and returns the most recently pushed entry of the smallest key (not empty).
  std::int32_t pop() {
    advance();
    const auto slot = static_cast<std::size_t>(cur_ & mask_);
    const std::int32_t e = head_[slot];
    Entry& entry = pool_[static_cast<std::size_t>(e)];
    const std::int32_t index = entry.index;
    head_[slot] = entry.next;
    if (entry.next == kNone) bits_[slot >> 6] &= ~(std::uint64_t{1} << (slot & 63));
    entry.next = free_;
    free_ = e;
    --size_;
    return index;
  }

 private:
  // Moves cur_ forward to the next non-empty bucket (there is one: the queue is not empty).
  void advance() {
    const auto pos = static_cast<std::size_t>(cur_ & mask_);
    std::size_t w = pos >> 6;
    std::uint64_t word = bits_[w] & (~std::uint64_t{0} << (pos & 63));
    const std::size_t words = bits_.size();
    while (word == 0) {
      w = (w + 1 == words) ? 0 : w + 1;
      word = bits_[w];
    }
    const std::size_t found = w * 64 + static_cast<std::size_t>(std::countr_zero(word));
    cur_ += (found - pos) & mask_;
  }

  static constexpr std::int32_t kNone = -1;
  struct Entry {
    std::int32_t index;
    std::int32_t next;  // the entry pushed before it in its bucket, or the next free entry
  };
  std::vector<std::int32_t> head_;  // per bucket: its most recent entry in pool_, or kNone
  std::vector<Entry> pool_;
  std::int32_t free_ = kNone;  // popped entries, reused by the next pushes
  std::vector<std::uint64_t> bits_;  // bit b set when bucket b is non-empty
  std::uint64_t mask_ = 0;
  std::uint64_t cur_ = 0;           // the last popped key (the smallest queued after advance)
  std::size_t size_ = 0;
  bool started_ = false;
};

}  // namespace proxnav::navigation

// A radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, "Faster algorithms for
// the shortest path problem", J. ACM 37(2), 1990): a priority queue for
// integer keys that never go below the last key taken, as in Dijkstra's
// algorithm and in A* with a consistent heuristic. Key k sits in the bucket
// of the highest bit where it differs from the last key taken; taking from
// an empty bucket 0 redistributes the first non-empty bucket, each entry
// moving to a lower bucket, so an entry moves at most 32 times. Host only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace safepath::posix {

class RadixHeap {
 public:
  struct Entry {
    std::uint32_t key;
    std::uint32_t value;
  };

  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  // key >= the last key popped (the caller's monotonicity).
  void push(std::uint32_t key, std::uint32_t value) {
    buckets_[bucket_of(key)].push_back(Entry{key, value});
    ++size_;
  }

  // The entry with the smallest key (one of them when several share it).
  Entry pop() {
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;  // size_ > 0: some bucket holds an entry
      std::uint32_t smallest = buckets_[i][0].key;
      for (const Entry& e : buckets_[i]) smallest = e.key < smallest ? e.key : smallest;
      last_ = smallest;
      for (const Entry& e : buckets_[i]) buckets_[bucket_of(e.key)].push_back(e);
      buckets_[i].clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

 private:
  std::size_t bucket_of(std::uint32_t key) const {
    const std::uint32_t diff = key ^ last_;
    return diff == 0 ? 0 : 32 - static_cast<std::size_t>(__builtin_clz(diff));
  }

  std::vector<Entry> buckets_[33];
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace safepath::posix

// Dial's bucketed priority queue ("Shortest-path forest with topological
// ordering", CACM 12(11), 1969) for Dijkstra's algorithm on integer step
// costs of at most max_step: the keys waiting are always within max_step of
// the smallest, so a ring of max_step + 1 buckets (rounded up to a power of
// two) holds one key each, and a bitmap of the non-empty buckets finds the
// next one with a few word scans. Entries carry only the cell; the caller
// keeps each cell's key and skips entries whose cell has a smaller one now
// (a stale entry). Host only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace safepath::posix {

class BucketQueue {
 public:
  // Empty, for keys from first_key on, each push within max_step of the
  // last key taken (or of first_key before any).
  void reset(std::uint32_t max_step, std::uint32_t first_key = 0) {
    std::size_t n = 64;
    while (n < static_cast<std::size_t>(max_step) + 1) n *= 2;
    if (buckets_.size() != n) {
      buckets_.assign(n, {});
      occupied_.assign(n / 64, 0);
    } else {
      for (auto& b : buckets_) b.clear();
      for (auto& w : occupied_) w = 0;
    }
    mask_ = n - 1;
    current_ = first_key;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }

  // last key taken <= key <= last key taken + max_step.
  void push(std::uint32_t key, std::uint32_t cell) {
    const std::size_t b = key & mask_;
    buckets_[b].push_back(cell);
    occupied_[b / 64] |= std::uint64_t{1} << (b % 64);
    ++size_;
  }

  // A cell of the smallest key, which `key` receives.
  std::uint32_t pop(std::uint32_t& key) {
    std::size_t b = current_ & mask_;
    if (buckets_[b].empty()) {
      // The next non-empty bucket on the ring, a word at a time.
      const std::size_t words = occupied_.size();
      std::size_t w = b / 64;
      std::uint64_t bits = occupied_[w] & (~std::uint64_t{0} << (b % 64));
      std::size_t scanned = 0;
      while (bits == 0 && scanned <= words) {
        w = (w + 1) % words;
        bits = occupied_[w];
        ++scanned;
      }
      const std::size_t next = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
      current_ += static_cast<std::uint32_t>((next - b) & mask_);
      b = next;
    }
    std::vector<std::uint32_t>& bucket = buckets_[b];
    const std::uint32_t cell = bucket.back();
    bucket.pop_back();
    if (bucket.empty()) occupied_[b / 64] &= ~(std::uint64_t{1} << (b % 64));
    --size_;
    key = current_;
    return cell;
  }

 private:
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<std::uint64_t> occupied_;
  std::size_t mask_ = 0;
  std::uint32_t current_ = 0;
  std::size_t size_ = 0;
};

}  // namespace safepath::posix

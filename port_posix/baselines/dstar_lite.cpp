#include "port_posix/baselines/dstar_lite.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safepath::posix {
namespace {
using Cost = std::int64_t;
constexpr Cost kInfinity = std::numeric_limits<Cost>::max() / 4;  // sums of two stay representable
constexpr Cost kStraight = 1 << 20;
constexpr Cost kDiagonal = 1482910;  // sqrt(2) * kStraight, rounded (relative error 2e-7)
// A sum with an infinite term stays infinite.
Cost add(Cost a, Cost b) { return (a >= kInfinity || b >= kInfinity) ? kInfinity : a + b; }
// The direction from a neighbour back to the cell (see kDirectionDx/Dy).
constexpr int kReverse[kNeighbourCount] = {1, 0, 3, 2, 7, 6, 5, 4};
}  // namespace

void DStarLite::reset(int width, int height, Cell start, Cell goal) {
  width_ = width;
  height_ = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  blocked_.assign(n, 0);
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  heap_key_.assign(n, Key{kInfinity, kInfinity});
  heap_pos_.assign(n, -1);
  heap_.clear();
  changed_.clear();
  start_ = last_start_ = start;
  goal_ = goal;
  km_ = 0;
  rhs_[index(goal)] = 0;
  heap_push(index(goal), key(index(goal)));
}

bool DStarLite::set_obstacle(Cell c, bool obstacle) {
  std::uint8_t& b = blocked_[index(c)];
  if ((b != 0) == obstacle) return false;
  b = obstacle ? 1 : 0;
  changed_.push_back(index(c));
  return true;
}

void DStarLite::move_start(Cell start) { start_ = start; }

bool DStarLite::free_at(int x, int y) const {
  return x >= 0 && y >= 0 && x < width_ && y < height_ && !blocked_[static_cast<std::size_t>(y) * width_ + x];
}

double DStarLite::start_cost() const {
  const Cost g = g_[index(start_)];
  return g >= kInfinity ? std::numeric_limits<double>::infinity() : static_cast<double>(g) / kStraight;
}

DStarLite::Cost DStarLite::cost(int from, int direction) const {
  const int x = from % width_;
  const int y = from / width_;
  const int dx = kDirectionDx[direction];
  const int dy = kDirectionDy[direction];
  if (!free_at(x, y) || !free_at(x + dx, y + dy)) return kInfinity;
  if (dx != 0 && dy != 0) {
    if (!free_at(x + dx, y) || !free_at(x, y + dy)) return kInfinity;
    return kDiagonal;
  }
  return kStraight;
}

DStarLite::Cost DStarLite::heuristic(int a, int b) const {
  const Cost dx = std::abs(a % width_ - b % width_);
  const Cost dy = std::abs(a / width_ - b / width_);
  return std::max(dx, dy) * kStraight + std::min(dx, dy) * (kDiagonal - kStraight);
}

DStarLite::Key DStarLite::key(int s) const {
  const Cost m = std::min(g_[s], rhs_[s]);
  return {add(add(m, heuristic(index(start_), s)), km_), m};
}

// rhs(s) = min over successors s' of c(s, s') + g(s'); the graph is
// symmetric, so successors and predecessors are the same neighbours.
void DStarLite::recompute_rhs(int s) {
  if (s == index(goal_)) return;
  Cost best = kInfinity;
  const int x = s % width_;
  const int y = s / width_;
  for (int k = 0; k < kNeighbourCount; ++k) {
    const Cost c = cost(s, k);
    if (c == kInfinity) continue;
    const int t = (y + kDirectionDy[k]) * width_ + (x + kDirectionDx[k]);
    best = std::min(best, add(c, g_[t]));
  }
  rhs_[s] = best;
}

void DStarLite::update_vertex(int s) {
  const bool inconsistent = g_[s] != rhs_[s];
  if (inconsistent && in_heap(s))
    heap_update(s, key(s));
  else if (inconsistent)
    heap_push(s, key(s));
  else if (in_heap(s))
    heap_remove(s);
}

void DStarLite::compute_shortest_path() {
  const int start = index(start_);
  // Until the start is consistent and nothing queued can improve it (the
  // termination test of the basic version: afterwards g(start) is exact).
  while (!heap_.empty() && (heap_key_[heap_[0]] < key(start) || rhs_[start] != g_[start])) {
    const int u = heap_[0];
    const Key k_old = heap_key_[u];
    const Key k_new = key(u);
    const int x = u % width_;
    const int y = u / width_;
    if (k_old < k_new) {
      heap_update(u, k_new);
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      heap_remove(u);
      for (int k = 0; k < kNeighbourCount; ++k) {
        const int nx = x + kDirectionDx[k];
        const int ny = y + kDirectionDy[k];
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const int s = ny * width_ + nx;
        const Cost c = cost(s, kReverse[k]);
        if (s != index(goal_) && c != kInfinity) rhs_[s] = std::min(rhs_[s], add(c, g_[u]));
        update_vertex(s);
      }
    } else {
      const Cost g_old = g_[u];
      g_[u] = kInfinity;
      for (int k = -1; k < kNeighbourCount; ++k) {
        const int s = k < 0 ? u : (y + kDirectionDy[k]) * width_ + (x + kDirectionDx[k]);
        if (k >= 0 && (x + kDirectionDx[k] < 0 || y + kDirectionDy[k] < 0 || x + kDirectionDx[k] >= width_ ||
                       y + kDirectionDy[k] >= height_)) {
          continue;
        }
        const Cost c = k < 0 ? kInfinity : cost(s, kReverse[k]);
        if (s != index(goal_) && (k < 0 || rhs_[s] == add(c, g_old))) recompute_rhs(s);
        update_vertex(s);
      }
    }
  }
}

bool DStarLite::replan() {
  if (!changed_.empty()) {
    km_ += heuristic(index(last_start_), index(start_));
    last_start_ = start_;
    // A changed cell alters its own edges and, through the corner-cutting
    // rule, the diagonal edges of its 8 neighbours: recompute all of them.
    for (int c : changed_) {
      const int x = c % width_;
      const int y = c / width_;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
          const int s = ny * width_ + nx;
          recompute_rhs(s);
          update_vertex(s);
        }
      }
    }
    changed_.clear();
  }
  compute_shortest_path();
  return rhs_[index(start_)] < kInfinity;
}

Cell DStarLite::next_step() const {
  const int s = index(start_);
  if (s == index(goal_)) return start_;
  Cost best = kInfinity;
  int best_cell = s;
  for (int k = 0; k < kNeighbourCount; ++k) {
    const Cost c = cost(s, k);
    if (c == kInfinity) continue;
    const int t = (start_.y + kDirectionDy[k]) * width_ + (start_.x + kDirectionDx[k]);
    if (add(c, g_[t]) < best) {
      best = add(c, g_[t]);
      best_cell = t;
    }
  }
  return cell(best_cell);
}

void DStarLite::heap_push(int s, Key k) {
  heap_key_[s] = k;
  heap_pos_[s] = static_cast<int>(heap_.size());
  heap_.push_back(s);
  sift_up(heap_.size() - 1);
}

void DStarLite::heap_remove(int s) {
  const std::size_t i = static_cast<std::size_t>(heap_pos_[s]);
  const int last = heap_.back();
  heap_.pop_back();
  heap_pos_[s] = -1;
  if (i == heap_.size()) return;
  heap_[i] = last;
  heap_pos_[last] = static_cast<int>(i);
  sift_up(i);
  sift_down(static_cast<std::size_t>(heap_pos_[last]));
}

void DStarLite::heap_update(int s, Key k) {
  heap_key_[s] = k;
  const std::size_t i = static_cast<std::size_t>(heap_pos_[s]);
  sift_up(i);
  sift_down(static_cast<std::size_t>(heap_pos_[s]));
}

void DStarLite::sift_up(std::size_t i) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!(heap_key_[heap_[i]] < heap_key_[heap_[parent]])) break;
    std::swap(heap_[i], heap_[parent]);
    heap_pos_[heap_[i]] = static_cast<int>(i);
    heap_pos_[heap_[parent]] = static_cast<int>(parent);
    i = parent;
  }
}

void DStarLite::sift_down(std::size_t i) {
  for (;;) {
    const std::size_t left = 2 * i + 1;
    const std::size_t right = left + 1;
    std::size_t smallest = i;
    if (left < heap_.size() && heap_key_[heap_[left]] < heap_key_[heap_[smallest]]) smallest = left;
    if (right < heap_.size() && heap_key_[heap_[right]] < heap_key_[heap_[smallest]]) smallest = right;
    if (smallest == i) return;
    std::swap(heap_[i], heap_[smallest]);
    heap_pos_[heap_[i]] = static_cast<int>(i);
    heap_pos_[heap_[smallest]] = static_cast<int>(smallest);
    i = smallest;
  }
}

}  // namespace safepath::posix

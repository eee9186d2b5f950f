// D* Lite (Koenig & Likhachev, 2002: the optimised algorithm of their Fig. 4
// with the basic version's termination test)
// on the same grid as the HNN planner: 8-connected, no corner cutting, step
// cost 1 or sqrt(2), unknown cells free. The baseline for navigation in
// unknown terrain; host only (uses the heap).
#pragma once

#include <cstdint>
#include <vector>

#include "core/plan/grid.h"

namespace safepath::posix {

class DStarLite {
 public:
  // A width x height map, all free, planning to `goal` from `start`.
  void reset(int width, int height, Cell start, Cell goal);
  // Marks a cell; returns true when it changed (edges are repaired lazily
  // at the next replan()).
  bool set_obstacle(Cell c, bool obstacle);
  bool obstacle(Cell c) const { return blocked_[index(c)] != 0; }
  // Moves the robot's start (before replan, as the robot moves).
  void move_start(Cell start);
  // Repairs changed edges and recomputes the shortest path; false when the
  // start has no path to the goal.
  bool replan();
  // The next cell from the start on a shortest path (start itself at the goal).
  Cell next_step() const;
  // Length of a shortest path from the start in cells (infinity when none).
  double start_cost() const;

 private:
  using Cost = std::int64_t;
  struct Key {
    Cost k1;
    Cost k2;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  };

  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cell(int i) const { return {i % width_, i / width_}; }
  bool free_at(int x, int y) const;
  Cost cost(int from, int direction) const;  // kInfinite when the move is illegal
  Cost heuristic(int a, int b) const;
  Key key(int s) const;
  void update_vertex(int s);
  void recompute_rhs(int s);
  void compute_shortest_path();

  // Indexed binary heap of cells by key.
  void heap_push(int s, Key k);
  void heap_remove(int s);
  void heap_update(int s, Key k);
  void sift_up(std::size_t i);
  void sift_down(std::size_t i);
  bool in_heap(int s) const { return heap_pos_[s] >= 0; }

  int width_ = 0;
  int height_ = 0;
  Cell start_{0, 0};
  Cell goal_{0, 0};
  Cell last_start_{0, 0};
  Cost km_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<Cost> g_;
  std::vector<Cost> rhs_;
  std::vector<Key> heap_key_;  // key of each cell while queued
  std::vector<int> heap_pos_;  // position in heap_, -1 if not queued
  std::vector<int> heap_;
  std::vector<int> changed_;  // cells changed since the last replan
};

}  // namespace safepath::posix

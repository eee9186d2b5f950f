// HNN parameters (paper, Sections II and IV) and the rules they must obey.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math/elementary.h"

namespace safepath {

// d = 4: every node has at most 2d = 8 neighbours (8-connectivity).
constexpr double kHalfNeighbourCount = 4.0;
// Exponent of the diagonal distance weight w0 = b^0.414 (paper, Section II).
constexpr double kDiagonalWeightExponent = 0.414;

struct HnnParams {
  // A = 32 rather than the paper's 8: with m = 1 and d = 4 the paper's A = 8
  // gives b = 2md/A = 1 exactly, where Theorems 1-3 fail and the safety
  // weights b^(ks/d) all equal 1. A = 32 gives b = 1/4: strictly stable, and
  // small b makes -log x closer to an octile distance, so paths are shorter
  // (README, "Which neighbour to climb to").
  double A = 32.0;                  // negative feedback gain
  double m = 1.0;                   // lateral gain
  double I = 1.0;                   // external input at the target
  double ks = 5.0;                  // safety strength (extra steps per cell ~ ks / d_i)
  double dsafe_cells = 5.0;         // safety acts on cells closer than this to an obstacle
  double robot_radius_cells = 0.0;  // cells closer than this to an obstacle are blocked
  // Unknown-space strength: a cell the robot has not proven (Planner::
  // set_proven, its trail) costs about (1 + ku) times as much as a proven
  // one: its coefficient (m/A) ws is raised to the power 1 + ku, so a way
  // through known space beats one up to about (1 + ku) times shorter
  // through space never driven. Every coefficient stays in (0, m/A], so the
  // no-local-maxima argument is unchanged. 0: the paper's network.
  double ku = 0.0;
  // Keep-out zone: a cell closer than keepout_radius_cells to an obstacle
  // (centre to centre, as robot_radius_cells) that C-space does not block
  // costs about keepout_strength extra steps, so a path keeps that far from
  // walls wherever the way round is shorter than the extra, and still
  // passes where only the zone is left (a narrow door). The coefficient
  // gains the factor b^keepout_strength: still in (0, m/A]. 0: none.
  double keepout_radius_cells = 0.0;
  double keepout_strength = 0.0;

  // b = 2md/A, the decay per orthogonal step of the potential (< 1 required).
  double decay() const { return 2.0 * m * kHalfNeighbourCount / A; }
};

// The C-space radius (cells, centre to centre: the planner blocks a cell
// whose squared distance d^2 to the nearest obstacle cell is below
// ceil(r^2)) that keeps the centre of every free cell at least
// `clearance_cells` from the nearest point of every obstacle cell's square,
// whatever the cell size. An obstacle cell is only known to hold some
// surface somewhere in its square, so its nearest point is what counts:
// a radius of 3 cells leaves the centre 2.5 cells from a wall's face. At
// 0.1 m cells and 0.30 m (0.25 m robot + 50 mm) this is sqrt(13.5): cells
// up to (3, 2) away are blocked, (4, 0) and (3, 3) are free. Bounded by 64
// cells (beyond any planner's capacity; set_params refuses it).
inline double surface_clearance_radius_cells(double clearance_cells) {
  if (!(clearance_cells > 0.0)) return 0.0;
  const double bounded = clearance_cells < 64.0 ? clearance_cells : 64.0;
  const int reach = static_cast<int>(std::ceil(bounded)) + 1;
  long bound = 1;  // the smallest squared distance that is free
  for (int a = 0; a <= reach; ++a) {
    for (int b = 0; b <= a; ++b) {
      const double gap_a = a > 0 ? a - 0.5 : 0.0;
      const double gap_b = b > 0 ? b - 0.5 : 0.0;
      if (gap_a * gap_a + gap_b * gap_b >= bounded * bounded) continue;
      const long d2 = static_cast<long>(a) * a + static_cast<long>(b) * b;
      if (d2 + 1 > bound) bound = d2 + 1;
    }
  }
  return std::sqrt(static_cast<double>(bound) - 0.5);
}

enum class ParamCheck : unsigned char {
  ok,
  not_finite,              // a parameter is NaN or infinite
  a_not_above_2md,         // A > 2md must hold strictly (Theorems 1-3)
  a_too_close_to_2md,      // b so close to 1 that float rounding could break strict ascent
  m_not_positive,          // m > 0
  i_not_positive,          // I > 0
  ks_negative,             // ks >= 0
  dsafe_negative,          // Dsafe >= 0
  ku_negative,             // ku >= 0
  ku_unsupported,          // ku > 0 on a compact planner built without UnknownCost (the firmware's)
  dsafe_above_capacity,    // Dsafe larger than the planner was compiled for
  radius_negative,         // robot radius >= 0
  radius_above_capacity,   // robot radius beyond the distances this planner build stores
  keepout_negative,        // keep-out radius and strength >= 0
  keepout_above_capacity,  // keep-out radius beyond what this planner build tabulates
  decay_too_steep,         // the potential would leave the exponent range on this grid
};

constexpr const char* to_message(ParamCheck check) {
  switch (check) {
    case ParamCheck::ok:
      return "parameters are valid";
    case ParamCheck::not_finite:
      return "every parameter must be a finite number";
    case ParamCheck::a_not_above_2md:
      return "A must be strictly greater than 2*m*d (d = 4, so A > 8*m); at A = 2*m*d the "
             "network is not stable, local maxima can appear and the safety weights vanish "
             "(the paper's A = 8, m = 1 sits exactly on this boundary)";
    case ParamCheck::a_too_close_to_2md:
      return "A is within 0.01% of 2*m*d; float rounding could then break the strict ascent "
             "that rules out local maxima, so choose A >= 1.0001 * 8 * m";
    case ParamCheck::m_not_positive:
      return "m must be greater than 0";
    case ParamCheck::i_not_positive:
      return "I must be greater than 0";
    case ParamCheck::ks_negative:
      return "ks must be 0 or greater";
    case ParamCheck::dsafe_negative:
      return "Dsafe must be 0 or greater";
    case ParamCheck::ku_negative:
      return "ku must be 0 or greater";
    case ParamCheck::ku_unsupported:
      return "this compact planner (a microcontroller build) has the paper's weights only: ku must be 0";
    case ParamCheck::dsafe_above_capacity:
      return "Dsafe is larger than this planner build supports (see kMaxSafeDistanceCells)";
    case ParamCheck::radius_negative:
      return "the robot radius must be 0 or greater";
    case ParamCheck::radius_above_capacity:
      return "the robot radius is larger than this planner build's distance range (compact builds: < 15.97 cells)";
    case ParamCheck::keepout_negative:
      return "the keep-out radius and strength must be 0 or greater";
    case ParamCheck::keepout_above_capacity:
      return "the keep-out radius is larger than this planner build's Dsafe capacity and distance range";
    case ParamCheck::decay_too_steep:
      return "A/m or ks is so large that the potential's exponent could overflow on this grid";
  }
  return "unknown parameter error";
}

// Exponent range (in bits of x) of the ExtFloat and fixed-point fields; a
// field with a narrower one passes its own to check_params.
constexpr double kDefaultExponentRangeBits = static_cast<double>(1 << 27);

// Largest decay in bits per path step the exponent range allows over a
// path that visits every one of `cell_count` cells.
constexpr double max_bits_per_step(double cell_count, double exponent_range_bits = kDefaultExponentRangeBits) {
  return exponent_range_bits / (cell_count + 1.0);
}

inline ParamCheck check_params(const HnnParams& p, double max_dsafe_cells, double cell_count,
                               double max_radius_cells = HUGE_VAL,
                               double exponent_range_bits = kDefaultExponentRangeBits) {
  if (!std::isfinite(p.A) || !std::isfinite(p.m) || !std::isfinite(p.I) || !std::isfinite(p.ks) ||
      !std::isfinite(p.dsafe_cells) || !std::isfinite(p.robot_radius_cells) || !std::isfinite(p.ku) ||
      !std::isfinite(p.keepout_radius_cells) || !std::isfinite(p.keepout_strength)) {
    return ParamCheck::not_finite;
  }
  if (!(p.m > 0.0)) return ParamCheck::m_not_positive;
  if (!(p.A > 2.0 * p.m * kHalfNeighbourCount)) return ParamCheck::a_not_above_2md;
  if (!(p.decay() <= 1.0 - 1e-4)) return ParamCheck::a_too_close_to_2md;
  if (!(p.I > 0.0)) return ParamCheck::i_not_positive;
  if (!(p.ks >= 0.0)) return ParamCheck::ks_negative;
  if (!(p.dsafe_cells >= 0.0)) return ParamCheck::dsafe_negative;
  if (!(p.ku >= 0.0)) return ParamCheck::ku_negative;
  if (p.dsafe_cells > max_dsafe_cells) return ParamCheck::dsafe_above_capacity;
  if (!(p.robot_radius_cells >= 0.0)) return ParamCheck::radius_negative;
  if (p.robot_radius_cells > max_radius_cells) return ParamCheck::radius_above_capacity;
  if (!(p.keepout_radius_cells >= 0.0) || !(p.keepout_strength >= 0.0)) return ParamCheck::keepout_negative;
  // The coefficient table holds a slot per squared distance up to the
  // largest Dsafe's, and saturated distances read up to max_radius_cells.
  if (p.keepout_radius_cells > max_dsafe_cells || p.keepout_radius_cells > max_radius_cells)
    return ParamCheck::keepout_above_capacity;
  // Worst step: log2(A/m) + the diagonal weight + the largest safety
  // penalty (d_i = 1) + the keep-out's, in bits, all of it (1 + ku) times
  // in unknown space.
  const double keepout = p.keepout_radius_cells > 0.0 ? p.keepout_strength : 0.0;
  const double step_bits =
      (math::log2(p.A / p.m) + (1.0 + kDiagonalWeightExponent + p.ks + keepout) * -math::log2(p.decay())) *
      (1.0 + p.ku);
  if (!(step_bits < max_bits_per_step(cell_count, exponent_range_bits))) return ParamCheck::decay_too_steep;
  const double input_bits = std::fabs(math::log2(p.I / p.A));
  if (!(input_bits < 0.5 * exponent_range_bits)) return ParamCheck::decay_too_steep;
  return ParamCheck::ok;
}

}  // namespace safepath

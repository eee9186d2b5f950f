// HNN parameters (paper, Sections II and IV) and the rules they must obey.
#pragma once

#include <cmath>
#include <cstdint>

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

  // b = 2md/A, the decay per orthogonal step of the potential (< 1 required).
  double decay() const { return 2.0 * m * kHalfNeighbourCount / A; }
};

enum class ParamCheck : unsigned char {
  ok,
  not_finite,             // a parameter is NaN or infinite
  a_not_above_2md,        // A > 2md must hold strictly (Theorems 1-3)
  a_too_close_to_2md,     // b so close to 1 that float rounding could break strict ascent
  m_not_positive,         // m > 0
  i_not_positive,         // I > 0
  ks_negative,            // ks >= 0
  dsafe_negative,         // Dsafe >= 0
  dsafe_above_capacity,   // Dsafe larger than the planner was compiled for
  radius_negative,        // robot radius >= 0
  radius_above_capacity,  // robot radius beyond the distances this planner build stores
  decay_too_steep,        // the potential would leave the exponent range on this grid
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
    case ParamCheck::dsafe_above_capacity:
      return "Dsafe is larger than this planner build supports (see kMaxSafeDistanceCells)";
    case ParamCheck::radius_negative:
      return "the robot radius must be 0 or greater";
    case ParamCheck::radius_above_capacity:
      return "the robot radius is larger than this planner build's distance range (compact builds: < 15.97 cells)";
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
      !std::isfinite(p.dsafe_cells) || !std::isfinite(p.robot_radius_cells)) {
    return ParamCheck::not_finite;
  }
  if (!(p.m > 0.0)) return ParamCheck::m_not_positive;
  if (!(p.A > 2.0 * p.m * kHalfNeighbourCount)) return ParamCheck::a_not_above_2md;
  if (!(p.decay() <= 1.0 - 1e-4)) return ParamCheck::a_too_close_to_2md;
  if (!(p.I > 0.0)) return ParamCheck::i_not_positive;
  if (!(p.ks >= 0.0)) return ParamCheck::ks_negative;
  if (!(p.dsafe_cells >= 0.0)) return ParamCheck::dsafe_negative;
  if (p.dsafe_cells > max_dsafe_cells) return ParamCheck::dsafe_above_capacity;
  if (!(p.robot_radius_cells >= 0.0)) return ParamCheck::radius_negative;
  if (p.robot_radius_cells > max_radius_cells) return ParamCheck::radius_above_capacity;
  // Worst step: log2(A/m) + the diagonal weight + the largest safety
  // penalty (d_i = 1), in bits.
  const double step_bits = std::log2(p.A / p.m) + (1.0 + kDiagonalWeightExponent + p.ks) * -std::log2(p.decay());
  if (!(step_bits < max_bits_per_step(cell_count, exponent_range_bits))) return ParamCheck::decay_too_steep;
  const double input_bits = std::fabs(std::log2(p.I / p.A));
  if (!(input_bits < 0.5 * exponent_range_bits)) return ParamCheck::decay_too_steep;
  return ParamCheck::ok;
}

}  // namespace safepath

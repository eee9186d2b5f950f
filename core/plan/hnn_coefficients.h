// What the three potential layouts (hnn_field.h, hnn_field_fixed.h,
// hnn_field_paged.h) share: the per-cell coefficient (m/A) ws by squared
// obstacle distance and by whether the robot has proven the cell (ku), the
// size of its table and the slot a cell reads,
// the relative rise a converging sweep tracks, and the operations the
// planner needs of a field (checked at compile time by Planner).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "core/math/elementary.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_params.h"

namespace safepath {

// log2 of a cell's coefficient (m/A) ws_i, by its squared distance sq to
// the nearest obstacle: ws_i = b^(ks/d_i) for 0 < d_i < Dsafe, else 1,
// times b^keepout_strength for d_i < keepout_radius_cells; in a cell the
// robot has not proven, (1 + ku) times that (the coefficient to the power
// 1 + ku, still in (0, m/A]).
class CoefficientRule {
 public:
  // Parameters must already be valid (check_params).
  explicit CoefficientRule(const HnnParams& params)
      : log2_b_(math::log2(params.decay())),
        log2_m_over_a_(math::log2(params.m / params.A)),
        ks_(params.ks),
        dsafe_cells_(params.dsafe_cells),
        unknown_scale_(1.0 + params.ku),
        keepout_below_(params.keepout_radius_cells > 0.0
                           ? std::ceil(params.keepout_radius_cells * params.keepout_radius_cells)
                           : 0.0),
        keepout_log2_(params.keepout_strength * log2_b_) {}

  double log2_b() const { return log2_b_; }
  double log2_coefficient(std::size_t sq, bool proven = true) const {
    const double d = std::sqrt(static_cast<double>(sq));
    const bool near = d > 0.0 && d < dsafe_cells_;
    // d < r  <=>  d^2 < ceil(r^2) for integer d^2, as for C-space.
    const bool kept_out = static_cast<double>(sq) < keepout_below_;
    const double known = log2_m_over_a_ + (near ? (ks_ / d) * log2_b_ : 0.0) + (kept_out ? keepout_log2_ : 0.0);
    return proven ? known : known * unknown_scale_;
  }

 private:
  double log2_b_;
  double log2_m_over_a_;
  double ks_;
  double dsafe_cells_;
  double unknown_scale_;
  double keepout_below_;  // ceil(keepout radius^2): squared distances below it are kept out
  double keepout_log2_;
};

// Entries for one kind of cell: every squared distance up to the largest
// Dsafe's, the last entry standing for all beyond (ws = 1).
constexpr std::size_t coefficient_half(int max_safe_distance_cells) {
  return static_cast<std::size_t>(max_safe_distance_cells) * max_safe_distance_cells + 1;
}
// Compact layouts without the unknown-space weights tabulate the proven
// coefficients only (ku must be 0 there), with byte distances every byte
// value, so that the clamp compiles away.
constexpr std::size_t coefficient_count(int max_safe_distance_cells, bool cover_byte) {
  const std::size_t safety = coefficient_half(max_safe_distance_cells);
  return cover_byte && safety < 256 ? 256 : safety;
}
// The entry a squared distance reads there: beyond the table, the last (ws = 1).
template <std::size_t Count, typename DistSq>
std::size_t coefficient_slot(DistSq sq) {
  return sq < Count ? static_cast<std::size_t>(sq) : Count - 1;
}

// A table with the unknown-space weights has two halves of
// coefficient_half entries, the cells not proven first, then the proven ones.
constexpr std::size_t coefficient_halves_count(int max_safe_distance_cells) {
  return 2 * coefficient_half(max_safe_distance_cells);
}

// The entry a cell reads, by its squared distance and its flags: the
// distance clamped to the half, in the proven half when the flags say so.
template <std::size_t Half, typename DistSq>
std::size_t coefficient_slot(DistSq sq, std::uint8_t cell_flags) {
  const std::size_t distance = sq < Half ? static_cast<std::size_t>(sq) : Half - 1;
  const std::size_t proven = static_cast<std::size_t>((cell_flags & cell_flag::kProven) != 0);
  return distance + proven * Half;
}

// log2 of the coefficient a table entry holds: with Halves the first Half
// entries for cells not proven, then the proven ones (coefficient_slot
// with flags reads them so); without, every entry a proven one.
template <bool Halves, std::size_t Half>
double log2_coefficient_at(const CoefficientRule& rule, std::size_t slot) {
  if constexpr (Halves) {
    return rule.log2_coefficient(slot % Half, slot >= Half);
  } else {
    return rule.log2_coefficient(slot, true);
  }
}

// A compact layout's entry: with UnknownCost the two halves' slot
// (coefficient_halves_count entries), else the distance's (Count entries).
template <bool UnknownCost, std::size_t Half, std::size_t Count, typename DistSq>
std::size_t compact_coefficient_slot(DistSq sq, std::uint8_t cell_flags) {
  if constexpr (UnknownCost) {
    return coefficient_slot<Half>(sq, cell_flags);
  } else {
    (void)cell_flags;
    return coefficient_slot<Count>(sq);
  }
}

// Relative rise of one cell, (new - old) / old, from mantissa and binary
// exponent (values normalised to one binade, so a gap of two or more is
// more than a doubling): infinity when the cell rose from 0.
template <typename Mantissa>
float relative_rise(Mantissa old_mantissa, std::int32_t old_exponent, Mantissa new_mantissa,
                    std::int32_t new_exponent) {
  if (old_mantissa == 0) return HUGE_VALF;
  const std::int32_t exponent_gap = new_exponent - old_exponent;
  if (exponent_gap > 1) return HUGE_VALF;
  return static_cast<float>(new_mantissa) / static_cast<float>(old_mantissa) * (exponent_gap == 1 ? 2.0f : 1.0f) - 1.0f;
}
inline float larger_rise(float max_rise, float rise) { return rise > max_rise ? rise : max_rise; }

// The operations Planner uses of a potential field, with their types.
template <typename Field, typename DistSq, bool TrackRise>
using SweepResult = decltype(std::declval<Field&>().template sweep<TrackRise, DistSq>(
    std::declval<const typename Field::Index*>(), std::size_t{}, std::declval<const std::uint8_t*>(),
    std::declval<const DistSq*>()));
template <typename Field>
using PotentialResult = decltype(std::declval<const Field&>().potential(std::size_t{}));
template <typename Field>
using ContributionResult = decltype(std::declval<const Field&>().contribution(std::size_t{}, int{}));

template <typename Field, typename DistSq, typename = void>
struct is_potential_field : std::false_type {};
template <typename Field, typename DistSq>
struct is_potential_field<
    Field, DistSq,
    std::void_t<
        decltype(std::declval<Field&>().set_params(std::declval<const HnnParams&>())),
        decltype(std::declval<Field&>().clear()), decltype(std::declval<Field&>().reset(std::size_t{}, std::size_t{})),
        decltype(std::declval<Field&>().map_changed(std::int32_t{}, std::int32_t{}, std::int32_t{}, std::int32_t{})),
        decltype(Field::kExponentRangeBits), decltype(Field::kUnknownCost), SweepResult<Field, DistSq, true>,
        SweepResult<Field, DistSq, false>, PotentialResult<Field>, ContributionResult<Field>>>
    : std::integral_constant<bool, std::is_same<SweepResult<Field, DistSq, true>, float>::value &&
                                       std::is_same<SweepResult<Field, DistSq, false>, float>::value &&
                                       std::is_same<PotentialResult<Field>, ExtFloat>::value &&
                                       std::is_same<ContributionResult<Field>, ExtFloat>::value> {};

}  // namespace safepath

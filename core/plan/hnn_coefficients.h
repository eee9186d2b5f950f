// What the three potential layouts (hnn_field.h, hnn_field_fixed.h,
// hnn_field_paged.h) share: the per-cell coefficient (m/A) ws by squared
// obstacle distance, the size of its table and the slot a distance reads,
// the relative rise a converging sweep tracks, and the operations the
// planner needs of a field (checked at compile time by Planner).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "core/plan/ext_float.h"
#include "core/plan/hnn_params.h"

namespace safepath {

// log2 of a cell's coefficient (m/A) ws_i, by its squared distance sq to
// the nearest obstacle: ws_i = b^(ks/d_i) for 0 < d_i < Dsafe, else 1.
class CoefficientRule {
 public:
  // Parameters must already be valid (check_params).
  explicit CoefficientRule(const HnnParams& params)
      : log2_b_(std::log2(params.decay())),
        log2_m_over_a_(std::log2(params.m / params.A)),
        ks_(params.ks),
        dsafe_cells_(params.dsafe_cells) {}

  double log2_b() const { return log2_b_; }
  double log2_coefficient(std::size_t sq) const {
    const double d = std::sqrt(static_cast<double>(sq));
    const bool near = d > 0.0 && d < dsafe_cells_;
    return log2_m_over_a_ + (near ? (ks_ / d) * log2_b_ : 0.0);
  }

 private:
  double log2_b_;
  double log2_m_over_a_;
  double ks_;
  double dsafe_cells_;
};

// Entries of a coefficient table: every squared distance below the largest
// Dsafe, and with byte distances (compact planners) every byte value, so
// that coefficient_slot's clamp compiles away there.
constexpr std::size_t coefficient_count(int max_safe_distance_cells, bool cover_byte) {
  const std::size_t safety = static_cast<std::size_t>(max_safe_distance_cells) * max_safe_distance_cells + 1;
  return cover_byte && safety < 256 ? 256 : safety;
}

// The entry a squared distance reads: beyond the table, the last (ws = 1).
template <std::size_t Count, typename DistSq>
std::size_t coefficient_slot(DistSq sq) {
  return sq < Count ? static_cast<std::size_t>(sq) : Count - 1;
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
        decltype(Field::kExponentRangeBits), SweepResult<Field, DistSq, true>, SweepResult<Field, DistSq, false>,
        PotentialResult<Field>, ContributionResult<Field>>>
    : std::integral_constant<bool, std::is_same<SweepResult<Field, DistSq, true>, float>::value &&
                                       std::is_same<SweepResult<Field, DistSq, false>, float>::value &&
                                       std::is_same<PotentialResult<Field>, ExtFloat>::value &&
                                       std::is_same<ContributionResult<Field>, ExtFloat>::value> {};

}  // namespace safepath

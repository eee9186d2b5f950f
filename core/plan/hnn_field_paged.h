// The HNN potential field in single-precision floats with a page exponent
// per cell: the same equilibrium and CDTGSIM sweep as HnnField
// (hnn_field.h), for microcontrollers with a single-precision FPU
// (Cortex-M4F, M7), 6 bytes per cell.
//
// x_i = y_i * 2^-(kPageBits * page_i + G), y_i a float in [2^-100, 2^123)
// or 0, G chosen so that the target's x = I/A is y = 2^118 on page 0: x
// only falls away from the target, so page 0 then holds 218 orders of it.
// Why pages: a float alone underflows within a few hundred cells (README,
// "Underflow"), and aligning a per-cell exponent for each of the 8
// neighbours costs more than the sum itself. Pages change only every 192
// binary orders of x, so most cells' neighbours share their page and the
// update is 8 float loads and multiply-adds in that page.
//
// Each cell carries a page code: its page, or "unset" before its first
// value (x = 0 in any page), and a trust bit. A cell is trusted when every
// neighbour its update reads with a non-zero weight (not blocked;
// diagonals only when legal) has its page or is unset. Trusted cells take
// the fast update; an untrusted one first re-checks that (with its own
// page, or for an unset cell the page last written) and then takes the
// fast update too. A fast result below its page moves to the next page
// (scaled by 2^192, exactly). Cells on a page seam (neighbours on two
// consecutive pages) take the seam update, which scales the further page
// into the nearer one and may move the cell to its neighbours' page; the
// target, results above a page, wider spans and tiny coefficients take the
// exact update (ExtFloat). The invariant holds because (a) an update that
// changes a set page, or sets one without the check, untrusts the cell's
// 8 neighbours, (b) trust is only set after the check, and (c) the planner
// calls map_changed() for cells whose blocked state or diagonal legality
// changed. Pages are kept across resets (the next decision's values are
// close, so the same pages fit them) and forgotten by clear(), which the
// planner calls for a new target or map size.
//
// Rounding is to nearest (float), about 1e-6 relative per update at most,
// which the margin b <= 1 - 1e-4 from check_params absorbs as in HnnField;
// the seam update also drops what falls below 2^-126 in the nearer page,
// about 2^-25 of its largest term at most with the default b (an
// underestimate, which cannot break the ascent). A cell keeps max(old,
// new), so values never fall and after every complete sweep each reached
// non-target cell has a neighbour whose contribution strictly exceeds its
// x (no local maxima).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/math/elementary.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_coefficients.h"
#include "core/plan/hnn_params.h"

namespace safepath {

// UnknownCost: the unknown-space weights (HnnParams::ku) with a second
// coefficient half read by each cell's proven bit; off in the firmware
// images, whose tick budget it would pass (firmware_config.h).
template <int W, int H, int MaxSafeDistanceCells, bool UnknownCost = false>
class PagedHnnField {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  static constexpr std::size_t kCoefficientHalf = coefficient_half(MaxSafeDistanceCells);
  static constexpr std::size_t kCoefficientCount =
      UnknownCost ? coefficient_halves_count(MaxSafeDistanceCells) : coefficient_count(MaxSafeDistanceCells, true);
  // Binary orders of x one page spans.
  static constexpr std::int32_t kPageBits = 192;
  // Pages are 14 bits (-8192 to 8191): x falls at most this many binary
  // orders below the target (check_params bounds the decay over a
  // whole-grid path by it), 5462 pages from page 0.
  static constexpr double kExponentRangeBits = static_cast<double>(1 << 20);
  static constexpr bool kUnknownCost = UnknownCost;  // else HnnParams::ku must be 0
  static constexpr bool kSweepsInPairs = false;      // one at a time: a microcontroller has no data cache to spare it

  PagedHnnField() { clear(); }

  void set_params(const HnnParams& params) {
    const CoefficientRule rule(params);
    diagonal_ = static_cast<float>(math::exp2(kDiagonalWeightExponent * rule.log2_b()));
    diagonal_ext_ = ExtFloat::from_float(diagonal_);
    for (int mask = 0; mask < kDiagonalMaskCount; ++mask) {
      for (int k = 0; k < kDiagonalCount; ++k) diagonal_weight_[mask][k] = (mask & (1 << k)) ? diagonal_ : 0.0f;
    }
    input_ = ExtFloat::from_log2(math::log2(params.I / params.A));
    offset_ = kTopExponent - 4 - input_.exponent;
    for (std::size_t slot = 0; slot < kCoefficientCount; ++slot) {
      const double log2_coefficient = log2_coefficient_at<UnknownCost, kCoefficientHalf>(rule, slot);
      coefficient_exact_[slot] = ExtFloat::from_log2(log2_coefficient);
      // A smaller coefficient would take most fast results below float's
      // normal range; -1 sends such cells to the exact update.
      coefficient_[slot] =
          log2_coefficient >= kFastCoefficientLog2 ? static_cast<float>(math::exp2(log2_coefficient)) : -1.0f;
    }
  }

  // x = 0 on the top-left `columns` x `rows` of the padded grid. Pages and
  // trust stay (see above).
  void reset(std::size_t columns = Shape::kStride, std::size_t rows = H + 2) {
    for (std::size_t y = 0; y < rows; ++y) {
      const std::size_t row = y * static_cast<std::size_t>(Shape::kStride);
      for (std::size_t i = row; i < row + columns; ++i) value_[i] = 0.0f;
    }
  }

  // x = 0 everywhere and every page unset: for a map or target unlike the
  // last one, whose pages would mislead.
  void clear() {
    for (std::size_t i = 0; i < Shape::kPaddedCells; ++i) {
      value_[i] = 0.0f;
      page_[i] = kUnset;
    }
    lowest_page_ = 0;
    highest_page_ = -1;
  }

  // Every cell whose blocked state changed lies in the padded rectangle
  // [x0, x1] x [y0, y1]: the cells within one of it (their neighbours'
  // states or their own diagonals changed) must re-check trust.
  void map_changed(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
    const std::int32_t last_column = Shape::kStride - 1;
    const std::int32_t last_row = H + 1;
    x0 = x0 > 1 ? x0 - 1 : 0;
    y0 = y0 > 1 ? y0 - 1 : 0;
    x1 = x1 + 1 < last_column ? x1 + 1 : last_column;
    y1 = y1 + 1 < last_row ? y1 + 1 : last_row;
    for (std::int32_t y = y0; y <= y1; ++y) {
      std::uint16_t* row = page_ + static_cast<std::size_t>(y) * Shape::kStride;
      for (std::int32_t x = x0; x <= x1; ++x) row[x] = static_cast<std::uint16_t>(row[x] | kUntrusted);
    }
  }

  // One Gauss-Seidel sweep in CDT order (order[0] is the target); with
  // TrackRise returns the largest relative rise (infinity when a cell rose
  // from 0), else 0.
  template <bool TrackRise, typename DistSq>
  float sweep(const Index* order, std::size_t count, const std::uint8_t* flags, const DistSq* dist_sq) {
    if (count == 0) return 0.0f;
    return sweep_cells<TrackRise>(order, count, flags, dist_sq);
  }

  ExtFloat potential(std::size_t padded_index) const { return to_ext(padded_index); }
  ExtFloat contribution(std::size_t neighbour_index, int direction) const {
    const ExtFloat x = to_ext(neighbour_index);
    if (direction < kOrthogonalCount || x.is_zero()) return x;
    return ext_multiply(x, diagonal_ext_);
  }

 private:
  template <typename DistSqValue>
  static std::size_t slot_of(DistSqValue sq, std::uint8_t cell_flags) {
    return compact_coefficient_slot<UnknownCost, kCoefficientHalf, kCoefficientCount>(sq, cell_flags);
  }
  static constexpr int kDiagonalCount = 4;
  static constexpr int kDiagonalMaskCount = 16;
  // Flags with every diagonal legal: the four top bits (grid.h).
  static constexpr std::uint8_t kAllDiagonalFlags =
      static_cast<std::uint8_t>((kDiagonalMaskCount - 1) << cell_flag::kDiagonalShift);
  static_assert(cell_flag::kDiagonalShift + kDiagonalCount == 8, "diagonal bits are the top four");
  static constexpr std::uint16_t kUntrusted = 0x8000u;
  static constexpr std::uint16_t kUnset = 0x4000u;      // never given a value: x = 0
  static constexpr std::uint16_t kPageField = 0x7FFFu;  // the biased page, or kUnset
  static constexpr std::uint16_t kPageMask = 0x3FFFu;
  static constexpr std::int32_t kPageBias = 0x2000;
  static constexpr std::int32_t kLowestExponent = -100;  // y >= 2^-100
  static constexpr std::int32_t kTopExponent = 122;      // y < 2^123: 8 terms stay finite
  static constexpr std::uint32_t kLowestBits = static_cast<std::uint32_t>(127 + kLowestExponent) << 23;
  static constexpr std::uint32_t kSpanBits = static_cast<std::uint32_t>(kTopExponent + 1 - kLowestExponent) << 23;
  static constexpr std::uint32_t kTopBits = static_cast<std::uint32_t>(127 + kTopExponent + 1) << 23;  // 2^123
  // Coefficients from here up take the fast and seam updates. A result of
  // theirs may fall below float's normal range (2^-100 times a diagonal
  // weight times 2^-40 can), and such results take the exact update, so
  // the bound only keeps that rare: the keep-out zone's coefficients
  // (HnnParams::keepout_strength, about 2^-28 by default) stay fast.
  static constexpr double kFastCoefficientLog2 = -40.0;
  static constexpr std::uint32_t kSmallestNormalBits = 0x00800000u;  // 2^-126

  static std::uint32_t bits_of(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
  }
  static float float_of(std::uint32_t bits) {
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  static std::int32_t page_of(std::uint16_t code) { return static_cast<std::int32_t>(code & kPageMask) - kPageBias; }
  static std::uint16_t code_of(std::int32_t page) { return static_cast<std::uint16_t>(page + kPageBias); }
  static std::size_t neighbour(std::size_t i, int k) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + Shape::kOffset[k]);
  }
  static bool diagonal_legal(std::uint8_t cell_flags, int direction) {
    return (cell_flags & cell_flag::diagonal_bit(direction)) != 0;
  }
  // y on the next page (x * 2^192 there): exact, a power of two in two
  // representable steps; and back.
  static float onto_next_page(float y) { return y * 0x1p+96f * 0x1p+96f; }
  static float from_next_page(float y) { return y * 0x1p-96f * 0x1p-96f; }
  // y * 2^(exponent) as a float, exponent within a page's range.
  static float in_page(ExtFloat x, std::int32_t y_exponent) {
    return float_of((bits_of(x.mantissa) & 0x007FFFFFu) | (static_cast<std::uint32_t>(y_exponent + 127) << 23));
  }

  // The sweep's loop (see the top of this file). A separate function: with
  // GCC 12 on the M4 the worst tick measured 9k instructions fewer so.
  template <bool TrackRise, typename DistSq>
  float sweep_cells(const Index* order, std::size_t count, const std::uint8_t* flags, const DistSq* dist_sq) {
    float max_rise = update_exact<TrackRise>(order[0], flags, dist_sq[order[0]], true, 0.0f);
    // The page an unset cell tries first: the last one written in CDT order
    // (the same wavefront, so usually the same page).
    std::uint16_t recent_page = static_cast<std::uint16_t>(page_[order[0]] & kPageField);
    constexpr std::ptrdiff_t kStride = Shape::kStride;
    // Locals keep the tables' addresses in registers.
    float* const values = value_;
    std::uint16_t* const codes = page_;
    const float* const coefficients = coefficient_;
    const float(*const weights)[kDiagonalCount] = diagonal_weight_;
    const float diagonal_weight = diagonal_;
    const Index* const end = order + count;
    for (const Index* next_cell = order + 1; next_cell != end; ++next_cell) {
      const std::size_t i = *next_cell;
      const std::uint8_t cell_flags = flags[i];
      std::uint32_t code = codes[i];
      if (code >= kUnset) {  // unset, or kUntrusted
        const std::uint16_t page = (code & kUnset) ? recent_page : static_cast<std::uint16_t>(code & kPageField);
        // While one page only was ever given since clear() (a fresh target's
        // first pages), every set neighbour has it: no check needed. An
        // unset `page` (the last cell written stayed unset, which a
        // reachable cell cannot) passes the check only with no neighbour set.
        if ((lowest_page_ != highest_page_ || (page & kUnset)) && !neighbours_match(i, flags, page)) {
          max_rise = update_untrusted<TrackRise>(i, flags, dist_sq[i], max_rise);
          recent_page = static_cast<std::uint16_t>(codes[i] & kPageField);
          continue;
        }
        // Setting an unset cell's page needs no untrusting: the check just
        // found every neighbour on that page or unset.
        code = page;
        codes[i] = page;
      }
      recent_page = static_cast<std::uint16_t>(code);
      const float* v = values + i;
      // Rows as pointers: small offsets that fit the FPU's load instruction.
      const float* up = v - kStride;
      const float* down = v + kStride;
      // Diagonal directions 4..7: SE, NE, SW, NW (grid.h).
      const float orthogonal = (v[1] + v[-1]) + (down[0] + up[0]);
      float diagonal;
      if (cell_flags >= kAllDiagonalFlags) {
        // The common case in open space: one multiply for the four.
        diagonal = ((down[1] + up[1]) + (down[-1] + up[-1])) * diagonal_weight;
      } else {
        const float* wd = weights[cell_flags >> cell_flag::kDiagonalShift];
        diagonal = (down[1] * wd[0] + up[1] * wd[1]) + (down[-1] * wd[2] + up[-1] * wd[3]);
      }
      const float updated = (orthogonal + diagonal) * coefficients[slot_of(dist_sq[i], cell_flags)];
      const std::uint32_t bits = bits_of(updated);
      // Zero (no neighbour reached), outside the page's range, or a
      // coefficient that needs the exact update (negative): one unsigned
      // compare covers all three.
      if (bits - kLowestBits >= kSpanBits) {
        if (bits - kSmallestNormalBits < kLowestBits - kSmallestNormalBits) {
          // Normal and below this page: the next page holds it exactly.
          // (Zero, denormal, too large or a negative coefficient: exact.)
          max_rise = move_down<TrackRise>(i, updated, code, max_rise);
        } else {
          max_rise = update_exact<TrackRise>(i, flags, dist_sq[i], false, max_rise);
        }
        recent_page = static_cast<std::uint16_t>(codes[i] & kPageField);
        continue;
      }
      // Same page, positive floats: the bit patterns order as the values.
      const std::uint32_t old_bits = bits_of(values[i]);
      if (old_bits >= bits) continue;
      if (TrackRise) max_rise = larger_rise(max_rise, old_bits == 0 ? HUGE_VALF : updated / values[i] - 1.0f);
      values[i] = updated;
    }
    return max_rise;
  }

  ExtFloat to_ext(std::size_t i) const {
    ExtFloat x = ExtFloat::from_float(value_[i]);  // non-zero only with a set page
    if (!x.is_zero()) x.exponent -= kPageBits * page_of(page_[i]) + offset_;
    return x;
  }

  // Every neighbour read with a non-zero weight has `page` (a code's page
  // field) or is unset. Blocked neighbours hold 0 (the planner restarts
  // the field when one appears), so their pages do not matter;
  // map_changed() covers a cell that stops being blocked. Legal diagonals
  // are never blocked.
  bool neighbours_match(std::size_t i, const std::uint8_t* flags, std::uint16_t page) const {
    const std::uint8_t cell_flags = flags[i];
#pragma GCC unroll 8
    for (int k = 0; k < kNeighbourCount; ++k) {
      const std::size_t j = neighbour(i, k);
      const std::uint16_t field = static_cast<std::uint16_t>(page_[j] & kPageField);
      if (field == page || (field & kUnset)) continue;
      if (k >= kOrthogonalCount ? !diagonal_legal(cell_flags, k) : (flags[j] & cell_flag::kBlocked) != 0) continue;
      return false;
    }
    return true;
  }

  // An untrusted cell whose neighbours are not all on one page: the seam
  // update when they lie on two consecutive pages, else the exact one.
  template <bool TrackRise, typename DistSqValue>
  float update_untrusted(std::size_t i, const std::uint8_t* flags, DistSqValue sq, float max_rise) {
    const std::uint8_t cell_flags = flags[i];
    const float* v = value_ + i;
    const std::uint16_t* c = page_ + i;
    // The smallest and largest page among the non-zero neighbours (zero
    // ones, which include the blocked, add nothing in any page).
    std::uint32_t lowest = kPageMask + 1u;
    std::uint32_t highest = 0;
#pragma GCC unroll 8
    for (int k = 0; k < kNeighbourCount; ++k) {
      const std::ptrdiff_t offset = Shape::kOffset[k];
      if (bits_of(v[offset]) == 0) continue;
      if (k >= kOrthogonalCount && !diagonal_legal(cell_flags, k)) continue;
      const std::uint32_t page = c[offset] & kPageMask;
      lowest = page < lowest ? page : lowest;
      highest = page > highest ? page : highest;
    }
    const float coefficient = coefficient_[slot_of(sq, cell_flags)];
    if (highest - lowest > 1u || (bits_of(coefficient) >> 31) != 0) {
      return update_exact<TrackRise>(i, flags, sq, false, max_rise);
    }
    if (lowest > kPageMask) return max_rise;  // no neighbour reached yet
    const float* wd = diagonal_weight_[cell_flags >> cell_flag::kDiagonalShift];
    // Terms on page `lowest` and on the next one. A zero neighbour's code
    // may be anything: its term is 0 in either sum.
    float same = 0.0f;
    float next = 0.0f;
#pragma GCC unroll 8
    for (int k = 0; k < kNeighbourCount; ++k) {
      const std::ptrdiff_t offset = Shape::kOffset[k];
      const float term = k < kOrthogonalCount ? v[offset] : v[offset] * wd[k - kOrthogonalCount];
      if (((c[offset] & kPageMask) - lowest) & 1u) {
        next += term;
      } else {
        same += term;
      }
    }
    // What falls below float range is below 2^-126, against at least
    // 2^-100 times a weight on `lowest`.
    const float sum = same + from_next_page(next);
    const float updated = sum * coefficient;  // in page `lowest`
    const std::uint32_t updated_bits = bits_of(updated);
    // 0, denormal (digits lost) or too large: exact.
    if (updated_bits - kSmallestNormalBits >= kTopBits - kSmallestNormalBits)
      return update_exact<TrackRise>(i, flags, sq, false, max_rise);
    // The page: `lowest` when the value fits it, else the next one (where
    // it fits: it is below 2^-100 on `lowest`). A cell already on the next
    // page stays there while the value fits it (fewer seams move).
    const std::uint16_t old_code = page_[i];
    const bool set = !(old_code & kUnset);
    std::int32_t page = static_cast<std::int32_t>(lowest) - kPageBias;
    float y = updated;
    const float on_next = onto_next_page(updated);
    const bool fits_next = bits_of(on_next) < kTopBits;
    if (updated_bits < kLowestBits || (set && (old_code & kPageMask) == lowest + 1u && fits_next)) {
      y = on_next;
      page += 1;
    }
    const std::uint32_t bits = bits_of(y);
    if (set && page_of(old_code) == page) {
      // Same page: the bit patterns order as the values.
      const std::uint32_t old_bits = bits_of(value_[i]);
      if (old_bits >= bits) return max_rise;
      if (TrackRise) max_rise = larger_rise(max_rise, old_bits == 0 ? HUGE_VALF : y / value_[i] - 1.0f);
      value_[i] = y;
      return max_rise;
    }
    // A new page for this cell (its old one, if any, is not where its
    // neighbours are): compare in extended range, then move.
    const ExtFloat old = to_ext(i);
    ExtFloat candidate = ExtFloat::from_float(y);
    candidate.exponent -= kPageBits * page + offset_;
    if (!ext_less(old, candidate)) return max_rise;
    if (TrackRise)
      max_rise =
          larger_rise(max_rise, relative_rise(old.mantissa, old.exponent, candidate.mantissa, candidate.exponent));
    value_[i] = y;
    repage(i, page);
    return max_rise;
  }

  // sum_j w0_ij x_j with every neighbour aligned exactly (ExtFloat).
  ExtFloat neighbour_sum(std::size_t i, std::uint8_t cell_flags, std::int32_t& reference) const {
    ExtFloat sum = ExtFloat::zero();
    const ExtFloat diagonal = diagonal_ext_;
    for (int k = 0; k < kNeighbourCount; ++k) {
      if (k >= kOrthogonalCount && !diagonal_legal(cell_flags, k)) continue;
      const std::size_t j = neighbour(i, k);
      if (value_[j] == 0.0f) continue;
      const std::int32_t page = page_of(page_[j]);
      if (sum.is_zero() || page < reference) reference = page;
      const ExtFloat x = to_ext(j);
      sum = ext_add(sum, k >= kOrthogonalCount ? ext_multiply(x, diagonal) : x);
    }
    return sum;
  }

  // The page that holds x (non-zero): the preferred one when x fits it,
  // else the one that puts y in (2^-70, 2^122].
  std::int32_t page_for(ExtFloat x, std::int32_t preferred) const {
    const std::int32_t in_preferred = x.exponent + kPageBits * preferred + offset_;
    if (in_preferred >= kLowestExponent && in_preferred <= kTopExponent) return preferred;
    const std::int32_t numerator = kTopExponent - x.exponent - offset_;
    return numerator >= 0 ? numerator / kPageBits : -((-numerator + kPageBits - 1) / kPageBits);
  }

  // The target, results outside the page, wide spans, tiny coefficients.
  template <bool TrackRise, typename DistSqValue>
  float update_exact(std::size_t i, const std::uint8_t* flags, DistSqValue sq, bool is_target, float max_rise) {
    std::int32_t reference = 0;
    const ExtFloat sum = neighbour_sum(i, flags[i], reference);
    ExtFloat updated = ext_multiply(sum, coefficient_exact_[slot_of(sq, flags[i])]);
    if (is_target) updated = ext_add(input_, updated);
    const std::uint16_t old_code = page_[i];
    if (!updated.is_zero()) {
      const ExtFloat old = to_ext(i);
      if (ext_less(old, updated)) {
        if (TrackRise)
          max_rise =
              larger_rise(max_rise, relative_rise(old.mantissa, old.exponent, updated.mantissa, updated.exponent));
        const bool set = !(old_code & kUnset);
        const std::int32_t page = page_for(updated, set ? page_of(old_code) : reference);
        value_[i] = in_page(updated, updated.exponent + kPageBits * page + offset_);
        if (!set || page != page_of(old_code)) repage(i, page);
      }
    }
    if (page_[i] & kUntrusted) check_trust(i, flags);
    return max_rise;
  }

  // A fast result below the page's range, a normal float (the caller
  // checked), goes to the next page, scaled by 2^192 exactly, when it beats
  // the old value.
  template <bool TrackRise>
  float move_down(std::size_t i, float updated, std::uint32_t code, float max_rise) {
    const float old = value_[i];
    if (!(updated > old)) return max_rise;  // same page: compare as they are
    if (TrackRise) max_rise = larger_rise(max_rise, old == 0.0f ? HUGE_VALF : updated / old - 1.0f);
    value_[i] = onto_next_page(updated);
    repage(i, page_of(static_cast<std::uint16_t>(code)) + 1);
    return max_rise;
  }

  void note_page(std::int32_t page) {
    if (highest_page_ < lowest_page_) {
      lowest_page_ = highest_page_ = page;
    } else {
      lowest_page_ = page < lowest_page_ ? page : lowest_page_;
      highest_page_ = page > highest_page_ ? page : highest_page_;
    }
  }

  // Rule (a): a page set or changed without the check untrusts the cell
  // and its neighbours.
  void repage(std::size_t i, std::int32_t page) {
    note_page(page);
    page_[i] = static_cast<std::uint16_t>(code_of(page) | kUntrusted);
    for (int k = 0; k < kNeighbourCount; ++k) {
      const std::size_t j = neighbour(i, k);
      page_[j] = static_cast<std::uint16_t>(page_[j] | kUntrusted);
    }
  }

  // Rule (b): trusted again after the check.
  void check_trust(std::size_t i, const std::uint8_t* flags) {
    const std::uint16_t field = static_cast<std::uint16_t>(page_[i] & kPageField);
    if (field & kUnset) return;
    if (neighbours_match(i, flags, field)) page_[i] = field;
  }

  float value_[Shape::kPaddedCells] = {};
  std::uint16_t page_[Shape::kPaddedCells] = {};  // codes, all unset by the constructor
  float coefficient_[kCoefficientCount] = {};
  ExtFloat coefficient_exact_[kCoefficientCount] = {};
  float diagonal_weight_[kDiagonalMaskCount][kDiagonalCount] = {};
  float diagonal_ = 1.0f;
  ExtFloat diagonal_ext_ = ExtFloat::from_float(1.0f);  // the same, for exact updates and the ascent
  ExtFloat input_{};
  std::int32_t offset_ = 0;  // G
  // Pages given since clear(): while one only, no cell needs the check.
  std::int32_t lowest_page_ = 0;
  std::int32_t highest_page_ = -1;
};

}  // namespace safepath

// A point walked along the arc the robot drives at a constant forward
// speed and rotation, one chord per step: what the proximity guard and the
// unseen-space limit check the robot's disc against before each command.
//
// Float (the M4F's FPU is single-precision), with the heading turned by
// kappa * step per step, kappa = -rotation / speed (y down: a
// counter-clockwise rotation lowers the heading). Each step moves along
// the chord of the mid-step heading, then turns.
#pragma once

#include "core/math/elementary.h"
#include "core/nav/grid_pose.h"

namespace safepath {

class ArcWalk {
 public:
  // heading: the robot's heading's cosine and sine (the callers have them).
  ArcWalk(const GridPose& pose, float heading_x, float heading_y, double speed_mm_s, double rotation_deg_s,
          double step_m)
      : x_m_(static_cast<float>(pose.x_m)), y_m_(static_cast<float>(pose.y_m)), hx_(heading_x), hy_(heading_y) {
    const double kappa = -rotation_deg_s * kPiValue / 180.0 / (speed_mm_s * 1e-3);  // rad per metre
    const math::SinCos turn = math::sin_cos(kappa * step_m);
    turn_cos_ = static_cast<float>(turn.cos);
    turn_sin_ = static_cast<float>(turn.sin);
    half_step_ = static_cast<float>(step_m * 0.5);
  }

  void advance() {
    const float nhx = hx_ * turn_cos_ - hy_ * turn_sin_, nhy = hx_ * turn_sin_ + hy_ * turn_cos_;
    x_m_ += (hx_ + nhx) * half_step_;
    y_m_ += (hy_ + nhy) * half_step_;
    hx_ = nhx;
    hy_ = nhy;
  }
  float x_m() const { return x_m_; }
  float y_m() const { return y_m_; }

 private:
  float x_m_, y_m_;
  float hx_, hy_;
  float turn_cos_ = 1.0f, turn_sin_ = 0.0f;
  float half_step_ = 0.0f;
};

}  // namespace safepath

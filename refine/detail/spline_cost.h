// INTERNAL to refine/ (includes Ceres): a per-frame cost evaluated on the
// spline displacement (refine/detail/displacement_spline.h).
//
// Given a per-frame cost r(x_1 .. x_S, y_1 .. y_D) whose first S blocks of 3
// are frame deltas (body translation, joint rotations: refine_detail::Chain)
// and whose last D blocks of 3 are other unknowns (e.g. a plant position),
// SplineFrameCost is r with x_b = sum_i w_i c_{i,b} over the frame's four
// controls. Its parameter blocks are c_{0,1} .. c_{3,1}, c_{0,2} .., c_{3,S}
// (4 per frame block, control-major inside each), then y_1 .. y_D. By the
// chain rule dr/dc_{i,b} = w_i dr/dx_b and dr/dy = the inner Jacobian.
#pragma once

#include <ceres/ceres.h>

#include <array>
#include <memory>

namespace ms::refine_detail {

class SplineFrameCost final : public ceres::CostFunction {
 public:
  static constexpr int kControls = 4;
  static constexpr int kMaxInnerBlocks = 16;

  // Takes ownership of `inner` (all blocks of size 3, at most kMaxInnerBlocks).
  SplineFrameCost(ceres::CostFunction* inner, int splineBlocks, const std::array<double, 4>& weights)
      : inner_(inner), splineBlocks_(splineBlocks), weights_(weights) {
    const int blocks = int(inner->parameter_block_sizes().size());
    set_num_residuals(inner->num_residuals());
    for (int b = 0; b < blocks; ++b)
      for (int i = 0; i < (b < splineBlocks ? kControls : 1); ++i) mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* p, double* r, double** J) const override {
    const int blocks = int(inner_->parameter_block_sizes().size());
    const int nr = num_residuals();
    std::array<std::array<double, 3>, kMaxInnerBlocks> x;
    std::array<const double*, kMaxInnerBlocks> xp;
    for (int b = 0; b < blocks; ++b) {
      if (b < splineBlocks_) {
        x[b] = {0, 0, 0};
        for (int i = 0; i < kControls; ++i)
          for (int k = 0; k < 3; ++k) x[b][k] += weights_[i] * p[kControls * b + i][k];
        xp[b] = x[b].data();
      } else {
        xp[b] = p[kControls * splineBlocks_ + (b - splineBlocks_)];
      }
    }
    if (!J) return inner_->Evaluate(xp.data(), r, nullptr);
    std::array<double, kMaxInnerBlocks * 3 * 3> buffer;  // up to 3 residuals x 3 per block
    std::array<double*, kMaxInnerBlocks> ij;
    for (int b = 0; b < blocks; ++b) ij[b] = buffer.data() + b * 3 * nr;
    if (!inner_->Evaluate(xp.data(), r, ij.data())) return false;
    for (int b = 0; b < blocks; ++b) {
      if (b < splineBlocks_) {
        for (int i = 0; i < kControls; ++i) {
          double* out = J[kControls * b + i];
          if (!out) continue;
          for (int e = 0; e < 3 * nr; ++e) out[e] = weights_[i] * ij[b][e];
        }
      } else if (double* out = J[kControls * splineBlocks_ + (b - splineBlocks_)]) {
        for (int e = 0; e < 3 * nr; ++e) out[e] = ij[b][e];
      }
    }
    return true;
  }

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
  int splineBlocks_;
  std::array<double, 4> weights_;
};

}  // namespace ms::refine_detail

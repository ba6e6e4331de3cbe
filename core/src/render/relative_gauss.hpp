#pragma once
// The Gaussian blending weight of SSPB and DB (eq. 10) relative to the largest
// one reaching the same output pixel (spec section 4, numerical limits),
// shared by the fast and the reference renderers.

namespace lf::detail {

// Log of the weight for a squared offset dq = (u-m)^2 - (u*-m)^2 >= 0 beyond
// the nearest window centre u* (an exact integer difference). Written so that
// no sigma gives 0/0 or inf - inf: dq == 0 is exactly 0 (the nearest
// contribution keeps weight 1), a tiny sigma gives -inf (weight 0, so sigma
// -> 0 tends to SSP), a huge one -0 (weight 1, the plain mean).
inline double relative_log_gauss(long dq, double sigma) {
  return dq == 0 ? 0.0 : -double(dq) / (2 * sigma * sigma);
}

}  // namespace lf::detail

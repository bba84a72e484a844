#pragma once
// sin and cos of one angle together, inline: the product of exponentials needs both for every joint,
// and a libm call pair costs more than the rest of a joint's update. Within 2 ulp of libm for
// |x| < 1e5, and within |x| · 5e-32 absolute near the zeros (Cody–Waite reduction by π/2 in three
// parts, fdlibm's kernel polynomials on [-π/4, π/4]); larger or non-finite arguments go to libm.
#include <cmath>

namespace lego {

namespace detail {
inline void sincos_double(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // x = k π/2 + r: π/2 split in three pieces whose products with k (|k| < 2^17) are exact.
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
                   pio2_3 = 2.02226624871116645580e-21;
  const double k = std::nearbyint(x * two_over_pi);
  const double r = ((x - k * pio2_1) - k * pio2_2) - k * pio2_3;
  const double z = r * r;
  // fdlibm __kernel_sin / __kernel_cos minimax coefficients.
  const double sin_r = r + r * z * (-1.66666666666666324348e-01 +
                       z * (8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04 +
                       z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double tail = z * z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 +
                      z * (2.48015872894767294178e-05 + z * (-2.75573143513906633035e-07 +
                      z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cos_r = w + (((1.0 - w) - hz) + tail);  // keeps the bits 1 - z/2 would lose
  switch (static_cast<long long>(k) & 3) {
    case 0: s = sin_r; c = cos_r; break;
    case 1: s = cos_r; c = -sin_r; break;
    case 2: s = -sin_r; c = -cos_r; break;
    default: s = -cos_r; c = sin_r; break;
  }
}
}  // namespace detail

// s = sin(x), c = cos(x).
template <class Scalar>
inline void sincos(Scalar x, Scalar& s, Scalar& c) {
  double sd, cd;
  detail::sincos_double(double(x), sd, cd);
  s = Scalar(sd);
  c = Scalar(cd);
}

}  // namespace lego

#pragma once
// sin and cos of one angle together, inline: the product of exponentials needs both for every joint,
// and a libm call pair costs more than the rest of a joint's update. Within 2 ulp of libm for
// |x| < 1e5, and within |x| · 5e-32 absolute near the zeros (Cody–Waite reduction by π/2 in three
// parts, fdlibm's kernel polynomials on [-π/4, π/4]); larger or non-finite arguments go to libm.
// Other scalars (float, autodiff) take their own sin and cos, found by argument-dependent lookup.
#include <cmath>
#include <type_traits>

namespace lego {

namespace detail {
// sin and cos of |x| < 1e5: x = k π/2 + r with π/2 split in three pieces whose products with k
// (|k| < 2^17) are exact, fdlibm's __kernel_sin / __kernel_cos minimax polynomials on [-π/4, π/4],
// then the quadrant. Branch-free (k rounds with the 1.5·2^52 shift, to nearest even like nearbyint,
// which SSE2 could not vectorise), so a loop over it vectorises.
inline void sincos_reduced(double x, double& s, double& c) {
  constexpr double two_over_pi = 6.36619772367581382433e-01, shift = 6755399441055744.0;
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
                   pio2_3 = 2.02226624871116645580e-21;
  const double k = (x * two_over_pi + shift) - shift;
  const double r = ((x - k * pio2_1) - k * pio2_2) - k * pio2_3;
  const double z = r * r;
  const double sin_r = r + r * z * (-1.66666666666666324348e-01 +
                       z * (8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04 +
                       z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double tail = z * z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 +
                      z * (2.48015872894767294178e-05 + z * (-2.75573143513906633035e-07 +
                      z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cos_r = w + (((1.0 - w) - hz) + tail);  // keeps the bits 1 - z/2 would lose
  // Quadrant q = k mod 4: odd q swaps sin and cos, q = 2, 3 negate sin, q = 1, 2 negate cos.
  const int q = static_cast<int>(k) & 3;
  const double a = (q & 1) ? cos_r : sin_r, b = (q & 1) ? sin_r : cos_r;
  s = (q & 2) ? -a : a;
  c = ((q + 1) & 2) ? -b : b;
}

inline void sincos_double(double x, double& s, double& c) {
  if (std::abs(x) < 1e5) return sincos_reduced(x, s, c);
  s = std::sin(x);
  c = std::cos(x);
}

// sin and cos of x[0 .. n) into s and c, the values sincos_double gives one by one, in a loop the
// compiler vectorises (forward kinematics needs every joint's pair before it composes anything).
inline void sincos_n(const double* x, double* s, double* c, int n) {
  int outside = 0;  // counted rather than and-ed so that this loop vectorises too
  for (int i = 0; i < n; ++i) outside += !(std::abs(x[i]) < 1e5);
  if (outside) {
    for (int i = 0; i < n; ++i) sincos_double(x[i], s[i], c[i]);
    return;
  }
  for (int i = 0; i < n; ++i) sincos_reduced(x[i], s[i], c[i]);
}
}  // namespace detail

// s = sin(x), c = cos(x); the inline kernel for double, the scalar's own sin and cos otherwise.
template <class Scalar>
inline void sincos(const Scalar& x, Scalar& s, Scalar& c) {
  if constexpr (std::is_same_v<Scalar, double>) {
    detail::sincos_double(x, s, c);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

namespace detail {
// sincos_n for any other scalar: one sincos() per element (the double overload above is the
// vectorised one, and overload resolution prefers it for double).
template <class Scalar>
inline void sincos_n(const Scalar* x, Scalar* s, Scalar* c, int n) {
  for (int i = 0; i < n; ++i) lego::sincos(x[i], s[i], c[i]);
}
}  // namespace detail

}  // namespace lego

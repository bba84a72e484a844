#pragma once
// Scalar-dependent thresholds: every tolerance in lego comes from here, never a bare literal.
#include <cmath>
#include <limits>

namespace lego {

template <class Scalar>
struct ScalarTraits {
  // Machine epsilon of Scalar.
  static constexpr Scalar epsilon() { return std::numeric_limits<Scalar>::epsilon(); }
  // Below this angle (rad) series expansions replace the closed forms (where 1 - cos θ loses all digits).
  static Scalar small_angle() { return std::sqrt(std::sqrt(epsilon())); }
  // Tolerance for "is this unit / orthonormal / equal" checks on O(1) quantities.
  static Scalar dummy_precision() { return Scalar(1e3) * epsilon(); }
  // Precision a well-conditioned iterative solver can reach on O(1) quantities.
  static Scalar solver_precision() { return std::sqrt(epsilon()) * Scalar(1e-2); }
  static constexpr Scalar infinity() { return std::numeric_limits<Scalar>::infinity(); }
  static constexpr Scalar pi() { return Scalar(3.141592653589793238462643383279502884L); }
};

// Degrees → radians.
template <class Scalar>
constexpr Scalar deg2rad(Scalar deg) { return deg * ScalarTraits<Scalar>::pi() / Scalar(180); }

}  // namespace lego

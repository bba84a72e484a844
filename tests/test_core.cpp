#define BOOST_TEST_MODULE core
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <type_traits>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/scalar.hpp"
#include "lego/core/sincos.hpp"

using lego::Rng;

BOOST_AUTO_TEST_CASE(rng_is_deterministic_per_seed) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a(), y = b(), z = c();
    BOOST_TEST(x == y);
    differs |= x != z;
  }
  BOOST_TEST(differs);
  a.reseed(7);
  b.reseed(7);
  for (int i = 0; i < 100; ++i) BOOST_TEST(a.normal() == b.normal());
}

BOOST_AUTO_TEST_CASE(rng_golden_stream) {
  // Pins the stream: a change of generator or seeding would silently change every experiment.
  // (Values recorded from this implementation of xoshiro256** seeded by SplitMix64.)
  Rng r(123456789);
  BOOST_TEST(r() == 15127205273500847298ull);
  BOOST_TEST(r() == 16265768176396019016ull);
  BOOST_TEST(Rng(7).uniform() == 0.7005764821796896);
  BOOST_TEST(Rng(0)() != Rng(1)());
}

BOOST_AUTO_TEST_CASE(rng_distributions) {
  Rng r(1);
  const int n = 200000;
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double g = r.normal();
    nsum += g;
    nsum2 += g * g;
  }
  BOOST_TEST(lo >= 0.0);
  BOOST_TEST(hi < 1.0);
  BOOST_TEST(std::abs(sum / n - 0.5) < 0.005);
  BOOST_TEST(std::abs(sum2 / n - sum * sum / n / n - 1.0 / 12) < 0.002);
  BOOST_TEST(std::abs(nsum / n) < 0.012);  // 5σ
  BOOST_TEST(std::abs(nsum2 / n - 1.0) < 0.016);  // 5σ of the sample variance
  // below(n): every value reached, none outside, roughly uniform.
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) {
    const auto k = r.below(7);
    BOOST_REQUIRE(k < 7u);
    ++counts[k];
  }
  for (int c : counts) BOOST_TEST(std::abs(c - 10000) < 500);
}

BOOST_AUTO_TEST_CASE(derived_seeds_are_distinct) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 1000; ++i) seeds.insert(Rng::derive_seed(123456789, i));
  BOOST_TEST(seeds.size() == 1000u);
  BOOST_TEST(Rng::derive_seed(1, 0) == Rng::derive_seed(1, 0));
}

BOOST_AUTO_TEST_CASE(parse_error_names_file_line_column) {
  const lego::ParseError e("robot.xml", 12, 5, "expected '>'");
  BOOST_TEST(std::string(e.what()) == "robot.xml:12:5: expected '>'");
  BOOST_TEST(e.line() == 12u);
  BOOST_TEST(e.column() == 5u);
  BOOST_TEST(e.message() == "expected '>'");
  BOOST_TEST(std::string(lego::ParseError("", 3, 0, "x").what()) == "<input>:3: x");
  // One hierarchy: everything is a lego::Error.
  BOOST_CHECK_THROW(throw lego::ParseError("f", 1, 1, "m"), lego::Error);
  BOOST_CHECK_THROW(lego::require(false, "boom"), lego::InvalidArgument);
  BOOST_CHECK_NO_THROW(lego::require(true, "fine"));
}

BOOST_AUTO_TEST_CASE(scalar_traits_scale_with_precision) {
  BOOST_TEST(lego::ScalarTraits<float>::small_angle() > lego::ScalarTraits<double>::small_angle());
  BOOST_TEST(lego::ScalarTraits<double>::dummy_precision() < 1e-12);
  BOOST_TEST(std::abs(lego::deg2rad(180.0) - lego::ScalarTraits<double>::pi()) < 1e-15);
}

BOOST_AUTO_TEST_CASE(scalar_traits_of_builtin_types_are_constant_expressions) {
  static_assert(lego::ScalarTraits<double>::epsilon() == std::numeric_limits<double>::epsilon());
  static_assert(lego::ScalarTraits<float>::infinity() == std::numeric_limits<float>::infinity());
  static_assert(lego::ScalarTraits<float>::pi() == 3.14159265358979323846f);
  static_assert(lego::deg2rad(180.0) == lego::ScalarTraits<double>::pi());
  BOOST_TEST(lego::ScalarTraits<double>::small_angle() == std::sqrt(std::sqrt(std::numeric_limits<double>::epsilon())));
  BOOST_TEST(lego::ScalarTraits<float>::dummy_precision() == 1e3f * std::numeric_limits<float>::epsilon());
  BOOST_TEST(lego::ScalarTraits<double>::solver_precision() == std::sqrt(std::numeric_limits<double>::epsilon()) * 1e-2);
  // value_of / is_finite / is_nan are the identity and std::isfinite / std::isnan for built-in types.
  static_assert(lego::value_of(2.5) == 2.5 && std::is_same_v<lego::real_t<float>, float>);
  BOOST_TEST(lego::is_finite(1.0f));
  BOOST_TEST(!lego::is_finite(std::numeric_limits<double>::infinity()));
  BOOST_TEST(!lego::is_finite(std::nan("")));
  BOOST_TEST(lego::is_nan(std::nanf("")));
  BOOST_TEST(!lego::is_nan(0.0));
}

BOOST_AUTO_TEST_CASE(sincos_of_other_scalars_is_their_own) {
  // float takes std::sin / std::cos of float, element by element in sincos_n too.
  Rng rng(8);
  std::vector<float> x;
  for (int i = 0; i < 500; ++i) x.push_back(float(rng.uniform(-10, 10)));
  std::vector<float> s(x.size()), c(x.size());
  lego::detail::sincos_n(x.data(), s.data(), c.data(), int(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    float si, ci;
    lego::sincos(x[i], si, ci);
    BOOST_TEST_REQUIRE(si == std::sin(x[i]));
    BOOST_TEST_REQUIRE(ci == std::cos(x[i]));
    BOOST_TEST_REQUIRE(s[i] == si);
    BOOST_TEST_REQUIRE(c[i] == ci);
  }
}

BOOST_AUTO_TEST_CASE(sincos_within_two_ulp_of_libm) {
  // Ulp distance to glibc's (correctly rounded to < 1 ulp) sin and cos, over the ranges joints use,
  // tiny angles, the quadrant boundaries, and the reduction limit.
  // Near the zeros of sin and cos the reduction's absolute error (|k| · 8.5e-32) dominates the
  // relative one; 1e-26 absolute is far below anything kinematics can see.
  auto ulps = [](double a, double b) {
    if (std::abs(a - b) <= 1e-26) return 0.0;
    const double spacing = std::nextafter(std::abs(b), 1e300) - std::abs(b);
    return std::abs(a - b) / std::max(spacing, 1e-300);
  };
  Rng rng(5);
  double worst = 0;
  std::vector<double> xs = {0.0, -0.0, 1e-300, 1e-9, 0.785398163397448, 1.5707963267948966, 3.141592653589793,
                            -3.141592653589793, 4.71238898038469, 99999.0, -99999.0};
  for (int i = 0; i < 200000; ++i) xs.push_back(rng.uniform(-7, 7));
  for (int i = 0; i < 20000; ++i) xs.push_back(rng.uniform(-1e5, 1e5));
  for (double x : xs) {
    double s, c;
    lego::sincos(x, s, c);
    worst = std::max({worst, ulps(s, std::sin(x)), ulps(c, std::cos(x))});
  }
  BOOST_TEST(worst <= 2.0);
  // Beyond the reduction range and for non-finite input it is libm's answer.
  double s, c;
  lego::sincos(3e7, s, c);
  BOOST_TEST(s == std::sin(3e7));
  lego::sincos(std::nan(""), s, c);
  BOOST_TEST(std::isnan(s));
  BOOST_TEST(std::isnan(c));
  float sf, cf;
  lego::sincos(0.5f, sf, cf);
  BOOST_TEST(std::abs(sf - std::sin(0.5f)) <= 1e-7f);
}

BOOST_AUTO_TEST_CASE(sincos_n_equals_sincos_element_by_element) {
  // The vectorised loop fk() uses must give exactly the scalar values, also when one argument sends
  // the call to the libm path, and for every quadrant (k mod 4, negative k included).
  Rng rng(9);
  std::vector<double> x;
  for (int i = 0; i < 1003; ++i) x.push_back(rng.uniform(-20, 20));
  for (int k = -8; k <= 8; ++k) x.push_back(k * 1.5707963267948966);
  std::vector<double> s(x.size()), c(x.size());
  auto check = [&] {
    lego::detail::sincos_n(x.data(), s.data(), c.data(), int(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
      double si, ci;
      lego::sincos(x[i], si, ci);
      BOOST_TEST_REQUIRE(s[i] == si);
      BOOST_TEST_REQUIRE(c[i] == ci);
    }
  };
  check();
  x[500] = 3e7;
  check();
  BOOST_TEST(s[500] == std::sin(3e7));
}

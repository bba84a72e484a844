#define BOOST_TEST_MODULE geometry
// geometry/convex_hull.hpp: the hull of known shapes (square, cube) with interior points, membership
// of random points against an independent test (a point is in the hull of a 2-D set iff it is not
// separated from it by any line through it: checked by the winding of the hull's vertices), and
// degenerate sets.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <Eigen/Core>

#include "lego/core/rng.hpp"
#include "lego/geometry/convex_hull.hpp"

using lego::geometry::convex_hull_facets;
using lego::geometry::in_hull;

namespace {
// Andrew's monotone chain: the hull vertices of 2-D points, counter-clockwise (an independent method).
std::vector<Eigen::Vector2d> monotone_chain(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}
bool inside_ccw_polygon(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& z) {
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d a = h[i], b = h[(i + 1) % h.size()];
    if ((b.x() - a.x()) * (z.y() - a.y()) - (b.y() - a.y()) * (z.x() - a.x()) < 0) return false;
  }
  return true;
}
}  // namespace

BOOST_AUTO_TEST_CASE(square_with_interior_points) {
  Eigen::MatrixXd Z(2, 6);
  Z << 0, 1, 1, 0, 0.5, 0.2,  //
      0, 0, 1, 1, 0.5, 0.7;
  const auto facets = convex_hull_facets(Z);
  BOOST_TEST(facets.size() == 4u);
  for (const auto& f : facets) {
    BOOST_TEST(f.normal.norm() == 1.0, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(f.points[0] < 4);  // only corners span edges
    BOOST_TEST(f.points[1] < 4);
  }
  BOOST_TEST(in_hull(facets, Eigen::Vector2d(0.5, 0.5), 1e-12));
  BOOST_TEST(in_hull(facets, Eigen::Vector2d(1, 1), 1e-12));  // on a corner
  BOOST_TEST(!in_hull(facets, Eigen::Vector2d(1.01, 0.5), 1e-12));
  BOOST_TEST(!in_hull(facets, Eigen::Vector2d(-0.5, -0.5), 1e-12));
}

BOOST_AUTO_TEST_CASE(cube_in_three_dimensions) {
  Eigen::Matrix<double, 3, 9> Z;
  for (int i = 0; i < 8; ++i) Z.col(i) << (i & 1), (i >> 1 & 1), (i >> 2 & 1);
  Z.col(8) << 0.5, 0.5, 0.5;
  const auto facets = convex_hull_facets(Z);  // a fixed-size point set works too
  std::set<std::pair<int, double>> planes;   // (axis of the normal, offset): the 6 faces
  for (const auto& f : facets) {
    Eigen::Index k;
    f.normal.cwiseAbs().maxCoeff(&k);
    BOOST_TEST(std::abs(f.normal[k]) == 1.0, boost::test_tools::tolerance(1e-12));
    planes.insert({int(k) * (f.normal[k] > 0 ? 1 : -1) + 3, std::round(f.offset)});
  }
  BOOST_TEST(planes.size() == 6u);
  BOOST_TEST(in_hull(facets, Eigen::Vector3d(0.1, 0.9, 0.5), 1e-12));
  BOOST_TEST(!in_hull(facets, Eigen::Vector3d(0.5, 0.5, 1.2), 1e-12));
}

BOOST_AUTO_TEST_CASE(random_membership_matches_an_independent_hull) {
  lego::Rng rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const int N = 5 + trial;
    Eigen::MatrixXd Z(2, N);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < N; ++i) {
      Z.col(i) = Eigen::Vector2d{rng.normal(), rng.normal()};
      pts.push_back(Z.col(i));
    }
    const auto facets = convex_hull_facets(Z);
    const auto chain = monotone_chain(pts);
    BOOST_TEST(facets.size() == chain.size());  // general position: one facet per hull edge
    for (int s = 0; s < 500; ++s) {
      const Eigen::Vector2d z{3 * rng.uniform(-1, 1), 3 * rng.uniform(-1, 1)};
      BOOST_TEST(in_hull(facets, z, 1e-12) == inside_ccw_polygon(chain, z));
    }
    for (int i = 0; i < N; ++i) BOOST_TEST(in_hull(facets, Z.col(i), 1e-9));  // every point is in its hull
  }
}

BOOST_AUTO_TEST_CASE(degenerate_sets) {
  BOOST_TEST(convex_hull_facets(Eigen::MatrixXd(2, 0)).empty());
  Eigen::MatrixXd line(2, 3);
  line << 0, 1, 2, 0, 1, 2;  // collinear: the line from both sides (its affine hull, as documented)
  const auto facets = convex_hull_facets(line);
  BOOST_TEST(in_hull(facets, Eigen::Vector2d(1, 1), 1e-9));
  BOOST_TEST(in_hull(facets, Eigen::Vector2d(5, 5), 1e-9));
  BOOST_TEST(!in_hull(facets, Eigen::Vector2d(1, 1.1), 1e-9));
  BOOST_TEST(!in_hull(facets, Eigen::Vector2d(1, 0.9), 1e-9));
  BOOST_CHECK_THROW(convex_hull_facets(Eigen::MatrixXd(4, 5)), lego::InvalidArgument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(2, 3);
  bad(0, 1) = std::nan("");
  BOOST_CHECK_THROW(convex_hull_facets(bad), lego::InvalidArgument);
}

#define BOOST_TEST_MODULE geometry
// geometry/convex_hull.hpp: the hull of known shapes (square, cube) with interior points, membership
// of random points against an independent test (a point is in the hull of a 2-D set iff it is not
// separated from it by any line through it: checked by the winding of the hull's vertices), and
// degenerate sets.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/rng.hpp"
#include "lego/geometry/capsule.hpp"
#include "lego/geometry/collision_penalty.hpp"
#include "lego/geometry/convex_hull.hpp"
#include "lego/geometry/self_collision.hpp"
#include "lego/kinematics/ik.hpp"
#include "support/random_models.hpp"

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

// geometry/capsule.hpp, self_collision.hpp, collision_penalty.hpp: segment distance against brute-force
// sampling, its gradient and the pair gradients in q against finite differences, MuJoCo's pair rule on
// a small tree, the penalty's IK keeping a pair apart.
namespace capsule_cases {
using lego::geometry::Capsule;
using lego::geometry::capsule_distance;
using lego::geometry::segment_closest_points;
using V = Eigen::Vector3d;

V random_point(lego::Rng& rng) { return {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}; }

// The four endpoints of a random pair of one of the hard kinds: general, parallel (overlapping or
// not), crossing, touching end to end, one or both of zero length, collinear.
std::array<V, 4> random_pair(lego::Rng& rng, int kind) {
  V p0 = random_point(rng), p1 = random_point(rng), q0 = random_point(rng), q1 = random_point(rng);
  switch (kind % 7) {
    case 1: q1 = q0 + rng.uniform(-2, 2) * (p1 - p0); break;                  // parallel
    case 2: { const V c = p0 + rng.uniform() * (p1 - p0); q0 = c - 0.7 * (q1 - c); break; }  // crossing at c
    case 3: q0 = p1; break;                                                   // touching end to end
    case 4: p1 = p0; break;                                                   // a point and a segment
    case 5: p1 = p0; q1 = q0; break;                                          // two points
    case 6: q0 = p0 + rng.uniform(-2, 2) * (p1 - p0); q1 = p0 + rng.uniform(-2, 2) * (p1 - p0); break;  // collinear
    default: break;
  }
  return {p0, p1, q0, q1};
}

BOOST_AUTO_TEST_CASE(segment_distance_is_the_sampled_minimum) {
  lego::Rng rng(2026);
  const int grid = 100;
  for (int trial = 0; trial < 2100; ++trial) {
    const auto [p0, p1, q0, q1] = random_pair(rng, trial);
    const auto c = segment_closest_points(p0, p1, q0, q1);
    BOOST_TEST_REQUIRE((c.s >= 0 && c.s <= 1 && c.t >= 0 && c.t <= 1));
    BOOST_TEST((c.p - (p0 + c.s * (p1 - p0))).norm() < 1e-12);
    double sampled = 1e300;
    for (int i = 0; i <= grid; ++i)
      for (int k = 0; k <= grid; ++k)
        sampled = std::min(sampled, ((p0 + (p1 - p0) * (double(i) / grid)) - (q0 + (q1 - q0) * (double(k) / grid))).norm());
    // Never above a sample (it is the minimum), never below it by more than the grid can miss.
    const double slack = 0.5 * ((p1 - p0).norm() + (q1 - q0).norm()) / grid;
    BOOST_TEST(c.distance <= sampled + 1e-12);
    BOOST_TEST(c.distance >= sampled - slack);
    // The minimum is stationary: no nearby feasible (s, t) does better.
    for (double ds : {-1e-4, 0.0, 1e-4})
      for (double dt : {-1e-4, 0.0, 1e-4}) {
        const double s = std::clamp(c.s + ds, 0.0, 1.0), t = std::clamp(c.t + dt, 0.0, 1.0);
        BOOST_TEST(c.distance <= ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm() + 1e-12);
      }
    if (trial % 7 == 2) BOOST_TEST(c.distance < 1e-12);  // crossing
    if (trial % 7 == 3) BOOST_TEST(c.distance == 0.0);   // shared endpoint
  }
}

BOOST_AUTO_TEST_CASE(float_segments_agree_with_double) {
  lego::Rng rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const auto e = random_pair(rng, trial);
    const auto d = segment_closest_points(e[0], e[1], e[2], e[3]).distance;
    const auto f = segment_closest_points<float>(e[0].cast<float>(), e[1].cast<float>(), e[2].cast<float>(), e[3].cast<float>()).distance;
    BOOST_TEST(std::abs(double(f) - d) < 1e-5);
  }
}

BOOST_AUTO_TEST_CASE(capsule_distance_gradient_matches_finite_differences) {
  lego::Rng rng(11);
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Capsule c1{random_point(rng), random_point(rng), rng.uniform(0, 0.3)}, c2{random_point(rng), random_point(rng), rng.uniform(0, 0.3)};
    const auto d = capsule_distance(c1, c2);
    BOOST_TEST(std::abs(d.distance - (d.closest.distance - c1.radius - c2.radius)) < 1e-15);
    if (d.closest.distance < 1e-3) continue;  // no direction where the axes meet
    // The documented gradient, coordinate by coordinate, against central differences.
    const V grad[4] = {(1 - d.closest.s) * d.normal, d.closest.s * d.normal, -(1 - d.closest.t) * d.normal, -d.closest.t * d.normal};
    V* ends[4] = {&c1.a, &c1.b, &c2.a, &c2.b};
    const double h = 1e-6;
    for (int e = 0; e < 4; ++e)
      for (int x = 0; x < 3; ++x) {
        const double keep = (*ends[e])[x];
        (*ends[e])[x] = keep + h;
        const double up = capsule_distance(c1, c2).distance;
        (*ends[e])[x] = keep - h;
        const double down = capsule_distance(c1, c2).distance;
        (*ends[e])[x] = keep;
        BOOST_TEST(std::abs((up - down) / (2 * h) - grad[e][x]) < 1e-5);
      }
    ++checked;
  }
  BOOST_TEST(checked > 900);
}

// A chain base → a → b → c with a branch d off a, capsules along every link, and a capsule on the base.
lego::kinematics::Model small_tree() {
  using lego::kinematics::Joint;
  std::vector<Joint> J(4);
  J[0] = {"a", lego::kinematics::JointType::revolute, -1, V::UnitZ(), V(0, 0, 0.2)};
  J[1] = {"b", lego::kinematics::JointType::revolute, 0, V::UnitY(), V(0, 0, 0.6)};
  J[2] = {"c", lego::kinematics::JointType::revolute, 1, V::UnitY(), V(0.4, 0, 0.6)};
  J[3] = {"d", lego::kinematics::JointType::revolute, 0, V::UnitX(), V(0, 0.3, 0.2)};
  std::vector<lego::kinematics::Frame> F = {{"tip", 2, lego::SE3(Eigen::Matrix3d::Identity(), V(0.4, 0, 0.2))},
                                            {"hand", 3, lego::SE3(Eigen::Matrix3d::Identity(), V(0.3, 0.3, 0.2))}};
  return lego::kinematics::Model(J, F);
}

std::set<std::string> pair_names(const lego::geometry::CollisionModel& cm) {
  std::set<std::string> out;
  for (const auto& p : cm.pairs()) out.insert(cm.capsules()[p[0]].name + "|" + cm.capsules()[p[1]].name);
  return out;
}

BOOST_AUTO_TEST_CASE(pairs_follow_mujocos_rule) {
  const auto model = small_tree();
  auto caps = lego::geometry::link_capsules(model, 0.03, 1e-3);
  std::vector<std::string> names;
  for (const auto& c : caps) names.push_back(c.name);
  const std::vector<std::string> links = {"base->a", "a->b", "a->d", "b->c", "c->tip", "d->hand"};
  BOOST_TEST(names == links, boost::test_tools::per_element());
  // Never one body's capsules (a->b, a->d) nor parent and child (a–b, a–d, b–c); the base pairs with
  // every body (MuJoCo's parent filter skips the world), except a, which touches it at the reference.
  const lego::geometry::CollisionModel thin(model, caps);
  const std::set<std::string> expected = {"base->a|b->c", "base->a|c->tip", "base->a|d->hand", "a->b|c->tip",
                                          "a->d|c->tip", "b->c|d->hand", "c->tip|d->hand"};
  BOOST_TEST(pair_names(thin) == expected, boost::test_tools::per_element());
  BOOST_TEST((thin.excluded() == std::vector<std::pair<int, int>>{{-1, 0}}));
  // Thick links overlap at the reference everywhere but between b->c and d->hand (0.5 apart > 0.44).
  for (auto& c : caps) c.capsule.radius = 0.22;
  const lego::geometry::CollisionModel thick(model, caps);
  BOOST_TEST(pair_names(thick) == std::set<std::string>{"b->c|d->hand"}, boost::test_tools::per_element());
  BOOST_TEST((thick.excluded() == std::vector<std::pair<int, int>>{{-1, 0}, {-1, 1}, {-1, 2}, {-1, 3}, {0, 2}, {2, 3}}));
  caps[0].joint = 4;
  BOOST_CHECK_THROW(lego::geometry::CollisionModel(model, caps), lego::InvalidArgument);
  caps[0].joint = -1;
  caps[1].capsule.radius = -1;
  BOOST_CHECK_THROW(lego::geometry::CollisionModel(model, caps), lego::InvalidArgument);
}

// At random configurations of random trees: the minimum is the brute-force minimum over the checked
// pairs, the near and colliding lists are exact, and every near pair's gradient in q matches central
// differences of its distance.
BOOST_AUTO_TEST_CASE(self_collision_and_its_gradient) {
  lego::Rng rng(5);
  int gradients = 0, collisions = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto model = lego::testing::random_tree(rng, 3 + trial % 10, 0.1, 0.5).model();
    const lego::geometry::CollisionModel cm(model, lego::geometry::link_capsules(model, 0.05, 1e-3));
    lego::kinematics::Data data(model);
    lego::geometry::CollisionData cd(cm);
    for (int pose = 0; pose < 10; ++pose) {
      Eigen::VectorXd q(model.num_joints());
      for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(-2, 2);
      lego::kinematics::fk(model, data, q);
      const double within = 0.1;
      const auto r = lego::geometry::self_collision(model, data, cm, cd, within);
      double brute = std::numeric_limits<double>::infinity();
      std::vector<int> near, colliding;
      for (int k = 0; k < cm.num_pairs(); ++k) {
        const double d = capsule_distance(cd.world[cm.pairs()[k][0]], cd.world[cm.pairs()[k][1]]).distance;
        brute = std::min(brute, d);
        if (d < within) near.push_back(k);
        if (d < 0) colliding.push_back(k);
      }
      BOOST_TEST(r.min_distance == brute);
      BOOST_TEST(cd.near == near, boost::test_tools::per_element());
      BOOST_TEST(cd.colliding == colliding, boost::test_tools::per_element());
      BOOST_TEST(r.colliding == int(colliding.size()));
      collisions += r.colliding;
      for (int k : near) {
        if (cd.distance[k].closest.distance < 1e-3) continue;
        Eigen::RowVectorXd g(model.num_joints());
        lego::geometry::pair_distance_gradient(model, data, cm, cd, k, g.transpose());
        auto distance_at = [&](const Eigen::VectorXd& x) {
          lego::kinematics::Data d2(model);
          lego::kinematics::fk(model, d2, x);
          lego::geometry::CollisionData c2(cm);
          lego::geometry::self_collision(model, d2, cm, c2, 1e9);  // every pair exact
          return c2.distance[k].distance;
        };
        const double h = 1e-6;
        for (int j = 0; j < q.size(); ++j) {
          Eigen::VectorXd up = q, down = q;
          up[j] += h;
          down[j] -= h;
          BOOST_TEST(std::abs((distance_at(up) - distance_at(down)) / (2 * h) - g[j]) < 1e-5);
        }
        ++gradients;
      }
    }
  }
  BOOST_TEST(gradients > 200);
  BOOST_TEST(collisions > 20);
}

// The penalty's IK: an arm whose target lies behind a post is held off the post by the margin, while
// the plain IK goes through it.
BOOST_AUTO_TEST_CASE(collision_aware_ik_keeps_the_margin) {
  using lego::kinematics::Joint;
  // A planar 2-link arm about z from the origin; a fixed post (on the base) at x = 0.5.
  std::vector<Joint> J(2);
  J[0] = {"shoulder", lego::kinematics::JointType::revolute, -1, V::UnitZ(), V::Zero()};
  J[1] = {"elbow", lego::kinematics::JointType::revolute, 0, V::UnitZ(), V(0.5, 0, 0)};
  const lego::kinematics::Model model(J, {{"hand", 1, lego::SE3(Eigen::Matrix3d::Identity(), V(1.0, 0, 0))}});
  std::vector<lego::geometry::BodyCapsule> caps = {{"upper", 0, {V::Zero(), V(0.5, 0, 0), 0.05}},
                                                   {"fore", 1, {V(0.5, 0, 0), V(1.0, 0, 0), 0.05}},
                                                   {"post", -1, {V(0.3, 0.5, -1), V(0.3, 0.5, 1), 0.05}}};
  const lego::geometry::CollisionModel cm(model, caps);
  BOOST_TEST_REQUIRE(cm.num_pairs() == 2);  // the post against either link (the links are parent and child)
  lego::kinematics::Data data(model);
  lego::geometry::CollisionData cd(cm);
  // The hand's target would put the forearm through the post.
  const std::vector<lego::kinematics::IkTarget> target = {{0, V(0.3, 0.75, 0), 1.0}};
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(2), aware = plain;
  lego::kinematics::ik(model, data, target, plain);
  lego::kinematics::fk(model, data, plain);
  BOOST_TEST(lego::geometry::self_collision(model, data, cm, cd).min_distance < 0.0);
  const double margin = 0.02;
  lego::geometry::CollisionPenalty penalty(cm, cd, margin, 1e3);
  const auto r = lego::kinematics::ik(model, data, target.data(), target.size(), aware, lego::kinematics::IkOptions{}, penalty);
  lego::kinematics::fk(model, data, aware);
  const double clearance = lego::geometry::self_collision(model, data, cm, cd).min_distance;
  BOOST_TEST(clearance > 0.0);
  BOOST_TEST(clearance > 0.9 * margin);  // the margin holds up to what the target's pull buys
  BOOST_TEST((r.status != lego::kinematics::IkStatus::converged));  // the target itself is inside the post
  // Away from the post, the penalty changes nothing: both reach the target.
  const std::vector<lego::kinematics::IkTarget> free_target = {{0, V(0.2, -0.7, 0), 1.0}};
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b = a;
  const auto ra = lego::kinematics::ik(model, data, free_target, a);
  const auto rb = lego::kinematics::ik(model, data, free_target.data(), 1, b, lego::kinematics::IkOptions{}, penalty);
  BOOST_TEST((ra.status == lego::kinematics::IkStatus::converged));
  BOOST_TEST((rb.status == lego::kinematics::IkStatus::converged));
  BOOST_TEST((a - b).norm() < 1e-9);
}
// A solid capsule's mass properties: MuJoCo 2.2.2's own numbers for a capsule geom of radius 0.1 m
// and length 0.6 m at 1000 kg/m³ (mj_loadXML, body_mass and body_inertia), and a sphere's 2/5 m r².
BOOST_AUTO_TEST_CASE(capsule_mass_properties) {
  const auto I = lego::geometry::capsule_inertia<double>({V(0, 0, 0), V(0, 0, 0.6), 0.1}, 1000);
  BOOST_TEST(I.mass == 23.038346126325152, boost::test_tools::tolerance(1e-14));
  BOOST_TEST((I.com - V(0, 0, 0.3)).norm() < 1e-16);
  BOOST_TEST(I.rotational(0, 0) == 1.1006046263076243, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(I.rotational(1, 1) == 1.1006046263076243, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(I.rotational(2, 2) == 0.11100294042683936, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(std::abs(I.rotational(0, 1)) + std::abs(I.rotational(0, 2)) + std::abs(I.rotational(1, 2)) < 1e-18);
  const auto ball = lego::geometry::capsule_inertia<double>({V(1, 2, 3), V(1, 2, 3), 0.1}, 1000);
  BOOST_TEST(ball.mass == 4.1887902047863914, boost::test_tools::tolerance(1e-14));
  BOOST_TEST((ball.rotational - 0.4 * ball.mass * 0.01 * Eigen::Matrix3d::Identity()).norm() < 1e-16);
  // Turned onto another axis, the same body.
  const Eigen::Matrix3d R = lego::testing::random_rotation(*std::make_unique<lego::Rng>(9));
  const auto turned = lego::geometry::capsule_inertia<double>({V::Zero(), R * V(0, 0, 0.6), 0.1}, 1000);
  BOOST_TEST((turned.rotational - R * I.rotational * R.transpose()).norm() < 1e-14);
}
}  // namespace capsule_cases

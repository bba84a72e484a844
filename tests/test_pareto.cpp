#define BOOST_TEST_MODULE pareto
// opt/pareto.hpp against a brute-force O(N²) dominance check on random point sets (2, 3 and 4
// objectives, ties and duplicates), non_dominated_sort against the definition of its ranks and against
// peeling fronts one at a time, hand-worked examples (front, ranks, crowding distances), unscored
// (+inf) designs, NaN and -inf rejected; report/pareto_svg.hpp parsed as XML: one dot per design, the
// front, the line along the 2-D front in x order, the chosen ring.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/mpl/list.hpp>

#include "lego/core/rng.hpp"
#include "lego/io/xml.hpp"
#include "lego/opt/pareto.hpp"
#include "lego/report/pareto_svg.hpp"

using namespace lego;
using Eigen::Index;

namespace {

using Scalars = boost::mpl::list<float, double>;
constexpr double inf = std::numeric_limits<double>::infinity();

template <class S>
using Points = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

// Dominance as the definition states it, written independently of the header: a ≤ b everywhere and
// a < b somewhere, where an unscored point (any +inf) loses to every scored one.
template <class S>
bool brute_dominates(const Points<S>& P, Index a, Index b) {
  const bool sa = P.col(a).allFinite(), sb = P.col(b).allFinite();
  if (sa && !sb) return true;
  if (!sa && sb) return false;
  bool le = true, lt = false;
  for (Index i = 0; i < P.rows(); ++i) le = le && P(i, a) <= P(i, b), lt = lt || P(i, a) < P(i, b);
  return le && lt;
}

template <class S>
std::vector<Index> brute_front(const Points<S>& P, const std::vector<char>& alive) {
  std::vector<Index> f;
  for (Index j = 0; j < P.cols(); ++j) {
    if (!alive[std::size_t(j)]) continue;
    bool dominated = false;
    for (Index k = 0; k < P.cols(); ++k) dominated = dominated || (alive[std::size_t(k)] && brute_dominates(P, k, j));
    if (!dominated) f.push_back(j);
  }
  return f;
}

// m × n points on a coarse integer grid (so objectives tie often), with some columns copies of
// earlier ones (exact duplicates) and, when `unscored` > 0, that many columns with a +inf.
template <class S>
Points<S> random_points(Rng& rng, int m, int n, int levels, int unscored = 0) {
  Points<S> P(m, n);
  for (Index j = 0; j < n; ++j) {
    if (j > 0 && rng.below(5) == 0) {
      P.col(j) = P.col(Index(rng.below(std::uint64_t(j))));
      continue;
    }
    for (Index i = 0; i < m; ++i) P(i, j) = S(rng.below(std::uint64_t(levels))) - S(levels / 2);
  }
  for (int u = 0; u < unscored; ++u) P(Index(rng.below(std::uint64_t(m))), Index(rng.below(std::uint64_t(n)))) = S(inf);
  return P;
}

// Elements of the SVG called `name` with class `cls` (any class when empty), the whole tree searched.
void collect(const io::xml::Element& e, const std::string& name, const std::string& cls, std::vector<const io::xml::Element*>& out) {
  if (e.name() == name && (cls.empty() || e.value_or("class", "") == cls)) out.push_back(&e);
  for (const io::xml::Element& c : io::xml::children(e)) collect(c, name, cls, out);
}
std::vector<const io::xml::Element*> elements(const io::xml::Document& d, const std::string& name, const std::string& cls = "") {
  std::vector<const io::xml::Element*> out;
  collect(d.root(), name, cls, out);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(front_matches_brute_force, S, Scalars) {
  Rng rng(11);
  int fronts_with_duplicates = 0;
  for (int m : {2, 3, 4})
    for (int trial = 0; trial < 40; ++trial) {
      const int n = 1 + int(rng.below(60)), levels = 2 + int(rng.below(8));
      const Points<S> P = random_points<S>(rng, m, n, levels, trial % 4 == 3 ? 3 : 0);
      const std::vector<Index> front = opt::pareto_front(P);
      BOOST_TEST(front == brute_front(P, std::vector<char>(std::size_t(n), 1)), "m " << m << " n " << n << " trial " << trial);
      BOOST_TEST(std::is_sorted(front.begin(), front.end()));
      for (std::size_t a = 0; a < front.size(); ++a)
        for (std::size_t b = a + 1; b < front.size(); ++b) fronts_with_duplicates += P.col(front[a]) == P.col(front[b]);
      for (Index a = 0; a < std::min(n, 12); ++a)
        for (Index b = 0; b < std::min(n, 12); ++b) BOOST_TEST(opt::dominates(P.col(a), P.col(b)) == brute_dominates(P, a, b));
    }
  BOOST_TEST(fronts_with_duplicates > 0);  // the sets did exercise identical points on the front
}

BOOST_AUTO_TEST_CASE_TEMPLATE(ranks_satisfy_their_definition, S, Scalars) {
  Rng rng(12);
  int deepest = 0;
  for (int m : {2, 3, 4})
    for (int trial = 0; trial < 30; ++trial) {
      const int n = 1 + int(rng.below(70));
      const Points<S> P = random_points<S>(rng, m, n, 3 + int(rng.below(6)), trial % 3 == 2 ? 4 : 0);
      const std::vector<int> rank = opt::non_dominated_sort(P);
      BOOST_TEST_REQUIRE(rank.size() == std::size_t(n));
      for (Index p = 0; p < n; ++p) {
        const int k = rank[std::size_t(p)];
        BOOST_TEST_REQUIRE(k >= 0);
        deepest = std::max(deepest, k);
        bool by_previous = false;
        for (Index q = 0; q < n; ++q) {
          if (rank[std::size_t(q)] >= k) BOOST_TEST(!brute_dominates(P, q, p), "rank " << k << " point dominated at same/higher rank");
          if (rank[std::size_t(q)] == k - 1) by_previous = by_previous || brute_dominates(P, q, p);
        }
        BOOST_TEST((k == 0 || by_previous), "point " << p << " of rank " << k << " not dominated by rank " << k - 1);
      }
      // Peeling: rank k is the brute-force front of what remains once ranks < k are removed.
      std::vector<char> alive(std::size_t(n), 1);
      for (int k = 0; std::count(alive.begin(), alive.end(), 1) > 0; ++k) {
        const std::vector<Index> f = brute_front(P, alive);
        std::vector<Index> at_k;
        for (Index p = 0; p < n; ++p)
          if (rank[std::size_t(p)] == k) at_k.push_back(p);
        BOOST_TEST(f == at_k, "rank " << k);
        for (Index p : f) alive[std::size_t(p)] = 0;
      }
    }
  BOOST_TEST(deepest >= 3);  // some sets were deep enough to test ranks beyond the first two
}

BOOST_AUTO_TEST_CASE(results_follow_the_points_under_permutation) {
  Rng rng(13);
  const Points<double> P = random_points<double>(rng, 3, 50, 5);
  std::vector<Index> perm(50);
  for (Index j = 0; j < 50; ++j) perm[std::size_t(j)] = j;
  for (Index j = 49; j > 0; --j) std::swap(perm[std::size_t(j)], perm[rng.below(std::uint64_t(j + 1))]);
  Points<double> Q(3, 50);
  for (Index j = 0; j < 50; ++j) Q.col(j) = P.col(perm[std::size_t(j)]);
  const std::vector<int> rp = opt::non_dominated_sort(P), rq = opt::non_dominated_sort(Q);
  for (Index j = 0; j < 50; ++j) BOOST_TEST(rq[std::size_t(j)] == rp[std::size_t(perm[std::size_t(j)])]);
  BOOST_TEST(opt::non_dominated_sort(P) == rp);  // deterministic
}

BOOST_AUTO_TEST_CASE(hand_worked_example) {
  // Minimise both: (1,5) (2,3) (3,4) (4,1) (2,3) (5,5). (3,4) loses to (2,3); (5,5) to (3,4).
  Points<double> P(2, 6);
  P << 1, 2, 3, 4, 2, 5,
       5, 3, 4, 1, 3, 5;
  BOOST_TEST(opt::pareto_front(P) == (std::vector<Index>{0, 1, 3, 4}));
  BOOST_TEST(opt::non_dominated_sort(P) == (std::vector<int>{0, 0, 1, 0, 0, 2}));
  // Crowding in front 0: objective 0 sorts 0,1,4,3 (range 3), objective 1 sorts 3,1,4,0 (range 4), so
  // point 1 gets (2-1)/3 + (3-1)/4 and point 4 gets (4-2)/3 + (5-3)/4; the rest are ends or alone.
  const Eigen::VectorXd d = opt::crowding_distance(P, opt::non_dominated_sort(P));
  BOOST_TEST(d(1) == 1.0 / 3 + 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(d(4) == 2.0 / 3 + 0.5, boost::test_tools::tolerance(1e-15));
  for (Index j : {0, 2, 3, 5}) BOOST_TEST(std::isinf(d(j)));
  // Dominance: equal points do not dominate; one strictly better objective suffices; a trade-off is neither.
  const Eigen::Vector2d a(1, 2), b(1, 3), c(2, 1);
  BOOST_TEST(!opt::dominates(a, a));
  BOOST_TEST(opt::dominates(a, b));
  BOOST_TEST(!opt::dominates(b, a));
  BOOST_TEST(!opt::dominates(b, c));
  BOOST_TEST(!opt::dominates(c, b));
  // One point, and no points.
  BOOST_TEST(opt::pareto_front(Points<double>::Zero(3, 1)) == (std::vector<Index>{0}));
  BOOST_TEST(opt::pareto_front(Points<double>(3, 0)).empty());
  BOOST_TEST(opt::non_dominated_sort(Points<double>(3, 0)).empty());
  // A chain in 3 objectives: each point beats the next in one objective and ties the others.
  Points<double> C(3, 4);
  C << 0, 1, 1, 1,
       0, 0, 1, 1,
       0, 0, 0, 1;
  BOOST_TEST(opt::non_dominated_sort(C) == (std::vector<int>{0, 1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(crowding_distance_edge_cases) {
  // Fronts of one or two points are all ends.
  Points<double> P(2, 3);
  P << 0, 1, 2,
       2, 1, 0;
  const Eigen::VectorXd two = opt::crowding_distance(P, {0, 0, 1});
  BOOST_TEST((std::isinf(two(0)) && std::isinf(two(1)) && std::isinf(two(2))));
  // An objective constant over the front adds nothing (no 0/0); the ends are still +inf.
  Points<double> Q(2, 4);
  Q << 0, 1, 2, 4,
       7, 7, 7, 7;
  const Eigen::VectorXd q = opt::crowding_distance(Q, {0, 0, 0, 0});
  BOOST_TEST(q(1) == 0.5);
  BOOST_TEST(q(2) == 0.75);
  BOOST_TEST((std::isinf(q(0)) && std::isinf(q(3))));
  // A front of unscored points: infinite ranges add nothing, and no NaN comes out.
  Points<double> U(3, 4);
  U << inf, 1, 2, inf,
       1, inf, 3, 2,
       3, 2, inf, 2;
  BOOST_TEST(opt::non_dominated_sort(U) == (std::vector<int>{0, 0, 0, 0}));
  const Eigen::VectorXd u = opt::crowding_distance(U, opt::non_dominated_sort(U));
  BOOST_TEST(!u.array().isNaN().any());
  BOOST_CHECK_THROW(opt::crowding_distance(Q, {0, 0, 0}), InvalidArgument);
  BOOST_CHECK_THROW(opt::crowding_distance(Q, {0, -1, 0, 0}), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(unscored_designs_lose_to_every_scored_one) {
  // Design 2 is best in objective 0 but could not be scored in objective 1.
  Points<double> P(2, 4);
  P << 5, 6, 0, 9,
       5, 4, inf, 9;
  BOOST_TEST(opt::pareto_front(P) == (std::vector<Index>{0, 1}));
  BOOST_TEST(opt::non_dominated_sort(P) == (std::vector<int>{0, 0, 2, 1}));  // below even (9, 9)
  BOOST_TEST(opt::dominates(Eigen::Vector2d(100, 100), Eigen::Vector2d(0, inf)));
  BOOST_TEST(!opt::dominates(Eigen::Vector2d(0, inf), Eigen::Vector2d(100, 100)));
  // When nothing could be scored, the unscored compare among themselves (+inf ties +inf).
  Points<double> U(2, 4);
  U << inf, inf, 1, inf,
       1, 2, inf, inf;
  BOOST_TEST(opt::pareto_front(U) == (std::vector<Index>{0, 2}));
  BOOST_TEST(opt::non_dominated_sort(U) == (std::vector<int>{0, 1, 0, 2}));
  BOOST_TEST(!opt::dominates(Eigen::Vector2d(inf, inf), Eigen::Vector2d(inf, inf)));
}

BOOST_AUTO_TEST_CASE(nan_and_minus_infinity_are_rejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {nan, -inf}) {
    Points<double> P(3, 5);
    P.setOnes();
    P(1, 3) = bad;
    BOOST_CHECK_THROW(opt::pareto_front(P), InvalidArgument);
    BOOST_CHECK_THROW(opt::non_dominated_sort(P), InvalidArgument);
    BOOST_CHECK_THROW(opt::crowding_distance(P, std::vector<int>(5, 0)), InvalidArgument);
    BOOST_CHECK_THROW(opt::dominates(P.col(0), P.col(3)), InvalidArgument);
    BOOST_CHECK_THROW(opt::dominates(P.col(3), P.col(0)), InvalidArgument);
    BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 1, -1, "t"), InvalidArgument);
  }
  Points<double> P = Points<double>::Ones(2, 3);
  P(0, 2) = nan;
  try {
    opt::pareto_front(P);
    BOOST_FAIL("NaN accepted");
  } catch (const InvalidArgument& e) {
    BOOST_TEST(std::string(e.what()).find("objective 0 of point 2 is NaN") != std::string::npos, e.what());
  }
  BOOST_CHECK_THROW(opt::dominates(Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)), InvalidArgument);
  BOOST_CHECK_THROW(opt::pareto_front(Points<double>(0, 4)), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(svg_draws_every_design_the_front_and_the_chosen_one) {
  Rng rng(14);
  const int n = 40;
  Points<double> P = random_points<double>(rng, 3, n, 7);
  P(1, 5) = inf;  // one design could not be scored: still drawn, in the ∞ band
  const std::vector<Index> front = opt::pareto_front(P);
  // A front design whose two drawn objectives differ, so a ring drawn with them swapped would show.
  Index chosen = -1;
  for (Index j : front)
    if (P(0, j) != P(1, j)) chosen = j;
  BOOST_TEST_REQUIRE(chosen >= 0);
  const std::string svg = report::pareto_svg(P, {"error <mm>", "joints & links", "mass"}, 0, 1, chosen, "front of \"designs\"");
  const io::xml::Document doc = io::xml::parse(svg, "pareto.svg");  // throws unless well-formed
  BOOST_TEST(std::string(doc.root().name()) == "svg");
  BOOST_TEST(elements(doc, "circle", "point").size() == std::size_t(n));
  BOOST_TEST(elements(doc, "circle", "front").size() == front.size());
  const auto ring = elements(doc, "circle", "chosen");
  BOOST_TEST_REQUIRE(ring.size() == 1u);
  // The ring sits on the chosen design's dot.
  const auto dots = elements(doc, "circle", "point");
  BOOST_TEST(ring[0]->value_or("cx", "") == dots[std::size_t(chosen)]->value_or("cx", ""));
  BOOST_TEST(ring[0]->value_or("cy", "") == dots[std::size_t(chosen)]->value_or("cy", ""));
  const auto label = elements(doc, "text", "chosen-label");
  BOOST_TEST_REQUIRE(label.size() == 1u);
  BOOST_TEST(std::string(label[0]->text()).find("design " + std::to_string(chosen)) == 0);
  BOOST_TEST(svg.find("error &lt;mm&gt;") != std::string::npos);
  BOOST_TEST(svg.find("\u221e") != std::string::npos);
  // The line joins exactly the front points non-dominated in objectives 0 and 1, left to right.
  Points<double> F2(2, Index(front.size()));
  for (std::size_t k = 0; k < front.size(); ++k) F2.col(Index(k)) = P.block(0, front[k], 2, 1);
  const std::size_t traced = opt::pareto_front(F2).size();
  const auto lines = elements(doc, "polyline", "front-line");
  BOOST_TEST_REQUIRE(lines.size() == 1u);
  std::vector<double> xs;
  const std::string pts(lines[0]->value_or("points", ""));
  for (std::size_t at = 0; at < pts.size();) {
    xs.push_back(std::stod(pts.substr(at)));
    at = pts.find(' ', at);
    if (at == std::string::npos) break;
    ++at;
  }
  BOOST_TEST(xs.size() == traced);
  BOOST_TEST(std::is_sorted(xs.begin(), xs.end()));
  BOOST_TEST(traced < front.size());  // in 3 objectives some front points are hidden in these two axes
  // No chosen design: no ring, no label.
  const io::xml::Document none = io::xml::parse(report::pareto_svg(P, {"a", "b", "c"}, 2, 0, -1, "t"), "none.svg");
  BOOST_TEST(elements(none, "circle", "chosen").empty());
  BOOST_TEST(elements(none, "text", "chosen-label").empty());
  BOOST_TEST(elements(none, "circle", "point").size() == std::size_t(n));
  // Bad arguments.
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b"}, 0, 1, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 0, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 3, -1, "t"), InvalidArgument);
  BOOST_CHECK_THROW(report::pareto_svg(P, {"a", "b", "c"}, 0, 1, n, "t"), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(svg_of_a_two_objective_front_joins_all_of_it) {
  Points<float> P(2, 5);
  P << 1, 2, 3, 4, 3,
       4, 2, 1, 0.5f, 3;
  const io::xml::Document doc = io::xml::parse(report::pareto_svg(P, {"f1", "f2"}, 0, 1, 3, "two"), "two.svg");
  const auto dots = elements(doc, "circle", "point"), ring = elements(doc, "circle", "chosen");
  BOOST_TEST_REQUIRE(dots.size() == 5u);
  BOOST_TEST_REQUIRE(ring.size() == 1u);
  BOOST_TEST(ring[0]->value_or("cx", "") == dots[3]->value_or("cx", ""));
  BOOST_TEST(ring[0]->value_or("cy", "") == dots[3]->value_or("cy", ""));
  BOOST_TEST(elements(doc, "circle", "front").size() == 4u);
  BOOST_TEST_REQUIRE(elements(doc, "polyline", "front-line").size() == 1u);
  const std::string pts(elements(doc, "polyline", "front-line")[0]->value_or("points", ""));
  BOOST_TEST(std::count(pts.begin(), pts.end(), ',') == 4);
}

// core/parallel.hpp: every index runs once, results do not depend on the thread count, the
// exception of the lowest failing index comes back to the caller (the one a single thread throws),
// and workers stop claiming work after a failure.
#define BOOST_TEST_MODULE parallel
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "lego/core/parallel.hpp"
#include "lego/core/rng.hpp"

namespace {

// A job whose result depends on i only, with uneven costs so that workers interleave.
double work(int i) {
  lego::Rng rng(lego::Rng::derive_seed(7, std::uint64_t(i)));
  double s = 0;
  for (int k = 0; k < 200 * (1 + i % 7); ++k) s += rng.normal();
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_index_once_and_the_same_results_for_any_thread_count) {
  const int n = 97;
  std::vector<double> reference(n);
  lego::parallel_for(n, 1, [&](int i, int worker) {
    BOOST_TEST(worker == 0);
    reference[std::size_t(i)] = work(i);
  });
  for (int threads : {2, 3, 8, 200}) {
    std::vector<double> out(n, 0.0);
    std::vector<std::atomic<int>> visits(n);
    std::atomic<int> bad_worker{0};
    lego::parallel_for(n, threads, [&](int i, int worker) {
      if (worker < 0 || worker >= std::min(threads, n)) ++bad_worker;
      ++visits[std::size_t(i)];
      out[std::size_t(i)] = work(i);
    });
    BOOST_TEST(bad_worker == 0);
    for (int i = 0; i < n; ++i) BOOST_TEST(visits[std::size_t(i)] == 1);
    BOOST_TEST(out == reference, "threads = " << threads);
  }
  int calls = 0;
  lego::parallel_for(0, 2, [&](int, int) { ++calls; });
  lego::parallel_for(-3, 2, [&](int, int) { ++calls; });
  BOOST_TEST(calls == 0);
  lego::parallel_for(3, 0, [&](int, int) { ++calls; });  // threads < 1 counts as one
  BOOST_TEST(calls == 3);
}

BOOST_AUTO_TEST_CASE(the_lowest_failing_index_is_rethrown_for_any_thread_count) {
  // Jobs 40 and 13 and 77 throw; the caller sees job 13's exception whatever the thread count.
  for (int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::atomic<int> ran_below{0};
      try {
        lego::parallel_for(100, threads, [&](int i, int) {
          work(i);
          if (i == 40 || i == 13 || i == 77) throw std::runtime_error("job " + std::to_string(i));
          if (i < 13) ++ran_below;
        });
        BOOST_FAIL("parallel_for did not rethrow");
      } catch (const std::runtime_error& e) {
        BOOST_TEST(std::string(e.what()) == "job 13", "threads = " << threads);
      }
      BOOST_TEST(ran_below == 13);  // every job below the failure ran
    }
  }
}

BOOST_AUTO_TEST_CASE(workers_stop_claiming_after_a_failure) {
  std::atomic<int> started{0};
  try {
    lego::parallel_for(10000, 2, [&](int i, int) {
      ++started;
      if (i == 5) throw std::logic_error("stop");
    });
  } catch (const std::logic_error&) {
  }
  // The other worker may finish a handful of jobs it already held; it does not run the rest.
  BOOST_TEST(started < 1000);
}

BOOST_AUTO_TEST_CASE(non_std_exceptions_come_back_too) {
  BOOST_CHECK_THROW(lego::parallel_for(4, 2, [](int i, int) {
                      if (i == 2) throw 42;
                    }),
                    int);
}

// The progress reporter shared by the long operations: fractions increase and end at 1, a
// `false` reply cancels with Operation_cancelled, and concurrent reporting stays consistent.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/progress.h>

#include <thread>
#include <vector>

BOOST_AUTO_TEST_SUITE(progress)

namespace SMA = CGAL::Surface_mesh_analysis;

namespace {

// Records every fraction it receives; answers `false` once `cancel_at` is reached.
struct Recorder
{
  std::vector<double> fractions;
  double cancel_at = 2.0;

  SMA::Progress_callback callback()
  {
    return [this](double fraction) {
      fractions.push_back(fraction);
      return fraction < cancel_at;
    };
  }
};

bool non_decreasing(const std::vector<double>& values)
{
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] < values[i - 1]) return false;
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(fractions_increase_and_end_at_one)
{
  Recorder recorder;
  SMA::internal::Progress_reporter reporter(recorder.callback(), 1000, "test", 10);
  for (int i = 0; i < 1000; ++i) reporter.advance();
  reporter.finish();
  BOOST_REQUIRE(!recorder.fractions.empty());
  BOOST_TEST(non_decreasing(recorder.fractions));
  BOOST_TEST(recorder.fractions.back() == 1.0);
  // 10 steps requested: about one call per tenth, not one per unit of work.
  BOOST_TEST(recorder.fractions.size() >= 10u);
  BOOST_TEST(recorder.fractions.size() <= 12u);
  for (double f : recorder.fractions) {
    BOOST_TEST(f >= 0.0);
    BOOST_TEST(f <= 1.0);
  }
}

BOOST_AUTO_TEST_CASE(false_reply_cancels)
{
  Recorder recorder;
  recorder.cancel_at = 0.5;
  SMA::internal::Progress_reporter reporter(recorder.callback(), 100, "long operation", 100);
  int done = 0;
  BOOST_CHECK_THROW(
    {
      for (; done < 100; ++done) reporter.advance();
    },
    SMA::Operation_cancelled);
  BOOST_TEST(done == 49);  // the 50th unit reports 0.5, which the callback refuses
  BOOST_TEST(reporter.cancelled());
  BOOST_CHECK_THROW(reporter.throw_if_cancelled(), SMA::Operation_cancelled);
  try {
    reporter.finish();
    BOOST_FAIL("finish after a cancel must throw");
  } catch (const SMA::Operation_cancelled& e) {
    BOOST_TEST(std::string(e.what()).find("long operation") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(empty_callback_and_zero_work_are_harmless)
{
  SMA::internal::Progress_reporter silent(SMA::Progress_callback(), 10, "silent");
  for (int i = 0; i < 20; ++i) silent.advance();
  silent.finish();
  BOOST_TEST(!silent.cancelled());

  Recorder recorder;
  SMA::internal::Progress_reporter nothing(recorder.callback(), 0, "empty");
  nothing.finish();
  BOOST_REQUIRE(recorder.fractions.size() == 1u);
  BOOST_TEST(recorder.fractions.front() == 1.0);
}

BOOST_AUTO_TEST_CASE(concurrent_advances_report_in_order)
{
  Recorder recorder;
  const std::size_t per_thread = 5000, threads = 4;
  SMA::internal::Progress_reporter reporter(recorder.callback(), per_thread * threads, "parallel");
  std::vector<std::thread> workers;
  for (std::size_t t = 0; t < threads; ++t)
    workers.emplace_back([&] {
      for (std::size_t i = 0; i < per_thread; ++i) reporter.advance();
    });
  for (std::thread& w : workers) w.join();
  BOOST_TEST(non_decreasing(recorder.fractions));
  BOOST_REQUIRE(!recorder.fractions.empty());
  BOOST_TEST(recorder.fractions.back() == 1.0);  // the last unit reaches the total
}

// The `callback` named parameter: read from any pack (empty without it), rescaled onto a part
// of the caller's range, and hidden from a silent stage by an empty one in front.
BOOST_AUTO_TEST_CASE(callback_named_parameter)
{
  BOOST_TEST(!SMA::internal::progress_callback(CGAL::parameters::default_values()));
  std::vector<double> seen;
  const auto np = CGAL::parameters::geom_traits(0).callback([&](double f) {
    seen.push_back(f);
    return f < 0.75;
  });
  const SMA::Progress_callback callback = SMA::internal::progress_callback(np);
  BOOST_REQUIRE(callback);
  const SMA::Progress_callback half = SMA::internal::rescaled(callback, 0.5, 1.0);
  BOOST_TEST(half(0.0));
  BOOST_TEST(!half(0.5)); // 0.75 reaches the user's callback, which cancels
  BOOST_TEST(seen == std::vector<double>({0.5, 0.75}));
  BOOST_TEST(!SMA::internal::rescaled(SMA::Progress_callback(), 0, 1));
  BOOST_TEST(!SMA::internal::progress_callback(SMA::internal::without_callback(np)));
}

// Every exception of the package is caught as one base class, with its message intact.
BOOST_AUTO_TEST_CASE(package_exceptions_share_one_base)
{
  Recorder recorder;
  recorder.cancel_at = 0.0;
  SMA::internal::Progress_reporter reporter(recorder.callback(), 10, "cancelled operation", 10);
  const auto message_caught_as_base = [](const auto& throwing) {
    try {
      throwing();
    } catch (const SMA::Exception& e) {
      return std::string(e.what());
    }
    return std::string("nothing thrown");
  };
  BOOST_TEST(message_caught_as_base([&] { reporter.advance(); }).find("cancelled operation") == 0);
  BOOST_TEST(message_caught_as_base([] {
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "a reason", "an API hint");
  }) == "a reason; an API hint");
  BOOST_TEST(message_caught_as_base([] { throw SMA::Internal_error("an invariant"); }) == "an invariant");
}

BOOST_AUTO_TEST_SUITE_END()

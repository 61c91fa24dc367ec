#include <gtest/gtest.h>

#include <cmath>

#include "app/gui/frame_pacing.h"
#include "app/gui/message_log.h"
#include "app/gui/widgets.h"

namespace sulci {
namespace {

// Where a point sits between the bottom (0) and the top (1) of a plot.
double height_in(const PlotRange& r, float y) {
  return (double(y) - r.y0) / (r.y1 - r.y0);
}

TEST(XyPlot, AFlatLineLiesFlatInTheMiddle) {
  const PlotRange r = plot_range({{0.0f, 1.0f}, {1.0f, 1.0f}, {2.0f, 1.0f}});
  EXPECT_LT(r.y0, 1.0);
  EXPECT_GT(r.y1, 1.0);
  EXPECT_NEAR(height_in(r, 1.0f), 0.5, 1e-9);
}

// Float rounding (1 .. 1 + 1 ulp) once spanned the whole plot: a fake spike.
TEST(XyPlot, RoundingNoiseIsNoSpike) {
  const float up = std::nextafter(1.0f, 2.0f);
  const PlotRange r = plot_range({{0.0f, 1.0f}, {1.0f, 1.0f}, {2.0f, up}, {3.0f, 1.0f}});
  EXPECT_NEAR(height_in(r, up) - height_in(r, 1.0f), 0.0, 1e-3);
}

TEST(XyPlot, ARealRangeFillsThePlot) {
  const PlotRange r = plot_range({{0.54f, 0.90f}, {0.76f, 1.0f}});
  EXPECT_NEAR(r.y0, 0.90, 1e-6);
  EXPECT_NEAR(r.y1, 1.0, 1e-6);
  EXPECT_NEAR(r.x0, 0.54, 1e-6);
  EXPECT_NEAR(r.x1, 0.76, 1e-6);
}

TEST(XyPlot, TicksAreRoundNumbersInsideTheRange) {
  const std::vector<double> t = nice_ticks(0.9995, 1.0005, 3);
  ASSERT_GE(t.size(), 2u);
  for (double v : t) {
    EXPECT_GE(v, 0.9995 - 1e-12);
    EXPECT_LE(v, 1.0005 + 1e-12);
  }
  const double step = t[1] - t[0];
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
              std::abs(mantissa - 5) < 1e-6)
      << step;
  EXPECT_TRUE(nice_ticks(1.0, 1.0, 3).empty());
}

TEST(MessageLog, ErrorsStayUntilDismissedAndRepeatsAreCounted) {
  MessageLog log;
  log.add("error: cannot write x");
  for (int k = 0; k < 100; ++k) log.add("saved frame " + std::to_string(k));
  log.add("error: cannot write x");
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_EQ(log.errors()[0].repeats, 2);
  EXPECT_LE(log.notices().size(), 40u);
  log.add("mold released");
  log.add("mold released");
  EXPECT_EQ(log.notices().back().repeats, 2);
  log.dismiss_error(0);
  EXPECT_TRUE(log.errors().empty());
}

TEST(MessageLog, AStatusLineIsReplacedInPlace) {
  MessageLog log;
  for (int k = 1; k <= 50; ++k)
    log.set_status("record", "Recording: " + std::to_string(k) + " frames");
  ASSERT_EQ(log.status_lines().size(), 1u);
  EXPECT_EQ(log.status_lines()[0], "Recording: 50 frames");
  EXPECT_TRUE(log.notices().empty());
  log.set_status("record", "");
  EXPECT_TRUE(log.status_lines().empty());
}

TEST(MessageLog, ARollbackIsAWarningNotAnError) {
  MessageLog log;
  log.add("step 10: inverted element; rolled back to step 0 with the time step cut to 0.5");
  log.add("paused: the run cannot go on");
  EXPECT_EQ(log.errors().size(), 1u);
  ASSERT_EQ(log.notices().size(), 1u);
  EXPECT_TRUE(log.notices()[0].warning);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

TEST(FramePacer, FullRateOnlyWhileTheControlsAreUsed) {
  FramePacer p;
  // Nobody at the window: about as often as snapshots come.
  EXPECT_DOUBLE_EQ(p.interval(0.0, {}), FramePacer::kIdleInterval);
  // Input: full rate, and for kLinger seconds after it.
  EXPECT_DOUBLE_EQ(p.interval(1.0, {true, false}), FramePacer::kBusyInterval);
  EXPECT_DOUBLE_EQ(p.interval(1.0 + 0.5 * FramePacer::kLinger, {}), FramePacer::kBusyInterval);
  EXPECT_DOUBLE_EQ(p.interval(1.0 + 1.01 * FramePacer::kLinger, {}), FramePacer::kIdleInterval);
  // A recording counts every frame.
  EXPECT_DOUBLE_EQ(p.interval(100.0, {false, true}), FramePacer::kBusyInterval);
  EXPECT_LT(FramePacer::kBusyInterval, FramePacer::kIdleInterval);
}

}  // namespace
}  // namespace sulci

#include "keypose/render/curve_plot.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "render/picture_test_support.hpp"

namespace keypose {
namespace {

using test::count_svg_paths;
using test::describe;
using test::read_png;
using test::same_colour;

/// A 4 s cosine sampled at 100 Hz: maxima at 0, 2 s, 4 s (ends) and 2 s inside, minima at 1 s and 3 s.
CurvePlot cosine_plot() {
  CurvePlot p;
  p.title = "test";
  p.subtitle = "a cosine";
  p.value_label = "GV^{1/6} (inch)";
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 100.0;
    p.times.push_back(t);
    p.raw.push_back(10 + 2 * std::cos(std::numbers::pi * t));
  }
  p.keyposes = {{1.0, 8.0, KeyposeKind::minimum}, {2.0, 12.0, KeyposeKind::maximum}, {3.0, 8.0, KeyposeKind::minimum}};
  return p;
}

class CurvePlotTest : public test::PictureTest {};

TEST_F(CurvePlotTest, PngPutsEveryMarkerWhereTheLayoutSays) {
  const CurvePlot plot = cosine_plot();
  const std::string file = path("curve.png");
  ASSERT_TRUE(render_curve_plot(plot, file).ok());
  const CurvePlotLayout layout = layout_curve_plot(plot);
  const auto png = read_png(file);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->width, static_cast<int>(std::ceil(layout.width)));
  EXPECT_EQ(png->height, static_cast<int>(std::ceil(layout.height)));
  for (const CurveMarker& m : plot.keyposes) {
    const Rgb expected = m.kind == KeyposeKind::maximum ? okabe_ito::vermillion : okabe_ito::blue;
    const Rgb got = png->at(layout.x(m.time), layout.y(m.value));
    EXPECT_TRUE(same_colour(got, expected)) << "t=" << m.time << " " << describe(got);
  }
  // Between curve and frame there is only background.
  EXPECT_TRUE(same_colour(png->at(layout.x(1.0) + 3, layout.plot_top + 12), greys::white));
  // The curve itself is drawn (black, 2 px) at a sample without a marker.
  EXPECT_TRUE(same_colour(png->at(layout.x(0.5), layout.y(10)), okabe_ito::black, 0.25));
}

TEST_F(CurvePlotTest, TruthWindowsAndSkippedFramesAreShaded) {
  CurvePlot plot = cosine_plot();
  plot.truth_times = {1.05, 2.1};
  plot.truth_tolerance = 0.2;
  plot.skipped = {{0.0, 0.005}};
  plot.raw[0] = 1000;  // a T-pose: must not set the y range
  const std::string file = path("curve.png");
  ASSERT_TRUE(render_curve_plot(plot, file).ok());
  const CurvePlotLayout layout = layout_curve_plot(plot);
  EXPECT_LT(layout.value_max, 13);
  const auto png = read_png(file);
  ASSERT_TRUE(png);
  // Inside the window, away from the truth line and the curve: white blended with bluish green.
  const Rgb band = png->at(layout.x(1.05 + 0.15), layout.plot_top + 12);
  EXPECT_LT(band.r, 0.95) << describe(band);
  EXPECT_GT(band.g, band.r) << describe(band);
  // Outside every window: white.
  EXPECT_TRUE(same_colour(png->at(layout.x(2.6), layout.plot_top + 12), greys::white));
  // The truth line (dashed, 1.6 px, antialiased): dark green along much of its column.
  int green = 0;
  for (double y = layout.plot_top + 2; y < layout.plot_bottom - 2; y += 1) {
    bool hit = false;
    for (double dx : {-1.0, 0.0, 1.0}) {
      const Rgb c = png->at(layout.x(1.05) + dx, y);
      hit = hit || (c.r < 0.4 && c.g > 0.45 && c.g > c.b);
    }
    green += hit ? 1 : 0;
  }
  EXPECT_GT(green, 100);
  // The skipped span is 0.5 px wide in data but drawn at least 3 px wide, grey.
  const Rgb skipped = png->at(layout.plot_left + 2.5, (layout.plot_top + layout.plot_bottom) / 2);
  EXPECT_FALSE(same_colour(skipped, greys::white)) << describe(skipped);
}

TEST_F(CurvePlotTest, SvgHoldsOneShapePerKeyposeAndTruth) {
  CurvePlot plot = cosine_plot();
  plot.truth_times = {1.0, 2.0, 3.0};
  plot.truth_tolerance = 0.1;
  const std::string file = path("curve.svg");
  ASSERT_TRUE(render_curve_plot(plot, file).ok());
  // Each kind: its markers and one legend swatch.
  EXPECT_EQ(count_svg_paths(file, "fill", okabe_ito::vermillion), 1 + 1);
  EXPECT_EQ(count_svg_paths(file, "fill", okabe_ito::blue), 2 + 1);
  EXPECT_EQ(count_svg_paths(file, "fill", okabe_ito::reddish_purple), 0);
  EXPECT_EQ(count_svg_paths(file, "stroke", okabe_ito::bluish_green), 3 + 1);
}

TEST_F(CurvePlotTest, ASecondCurveIsDrawnOverTheFirst) {
  CurvePlot plot = cosine_plot();
  plot.signal = plot.raw;
  for (double& v : plot.signal) v = 10 + 0.9 * (v - 10);
  const std::string file = path("curve.png");
  ASSERT_TRUE(render_curve_plot(plot, file).ok());
  const CurvePlotLayout layout = layout_curve_plot(plot);
  const auto png = read_png(file);
  ASSERT_TRUE(png);
  // At t = 0.25 s the two curves are apart: grey raw, black signal.
  const double t = 0.25, raw = 10 + 2 * std::cos(std::numbers::pi * t), signal = 10 + 0.9 * (raw - 10);
  EXPECT_TRUE(same_colour(png->at(layout.x(t), layout.y(signal)), okabe_ito::black, 0.3));
  EXPECT_TRUE(same_colour(png->at(layout.x(t), layout.y(raw)), greys::raw_curve, 0.2));
}

TEST_F(CurvePlotTest, LongClipsGetWiderPictures) {
  CurvePlot plot = cosine_plot();
  for (double& t : plot.times) t *= 6;  // 24 s
  EXPECT_EQ(layout_curve_plot(cosine_plot()).width, 1000);
  EXPECT_GT(layout_curve_plot(plot).width, 1300);
}

TEST_F(CurvePlotTest, BadRequestsWriteNothing) {
  const CurvePlot plot = cosine_plot();
  Status wrong_extension = render_curve_plot(plot, path("curve.jpg"));
  ASSERT_FALSE(wrong_extension.ok());
  EXPECT_EQ(wrong_extension.error().kind, ErrorKind::bad_usage);
  CurvePlot one_sample = plot;
  one_sample.times.resize(1);
  one_sample.raw.resize(1);
  EXPECT_FALSE(render_curve_plot(one_sample, path("one.png")).ok());
  Status no_folder = render_curve_plot(plot, path("missing/curve.png"));
  ASSERT_FALSE(no_folder.ok());
  EXPECT_EQ(no_folder.error().kind, ErrorKind::io);
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

}  // namespace
}  // namespace keypose

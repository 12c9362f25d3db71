#include "keypose/render/f_measure_chart.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "render/picture_test_support.hpp"

namespace keypose {
namespace {

using test::count_svg_paths;
using test::describe;
using test::read_png;
using test::same_colour;

const double nan = std::nan("");

FMeasureChart paper_chart() {
  FMeasureChart c;
  c.title = "F-measure per trial";
  c.groups = {"Walk 07_01", "Run 09_01", "Kick 10_05", "Mean"};
  c.series = {"GV min", "GV max", "GV both"};
  c.values = {{0.2, 0.9, 0.6}, {0.5, 1.0, 0.7}, {0.5, 0.545, nan}, {0.4, 0.8, 0.65}};
  c.separators = {2, 3};
  return c;
}

class FMeasureChartTest : public test::PictureTest {};

TEST_F(FMeasureChartTest, BarsHaveTheirSeriesColourAndLength) {
  const FMeasureChart chart = paper_chart();
  const std::string file = path("chart.png");
  ASSERT_TRUE(render_f_measure_chart(chart, file).ok());
  Result<FMeasureChartLayout> layout = layout_f_measure_chart(chart);
  ASSERT_TRUE(layout.ok());
  const auto png = read_png(file);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->width, static_cast<int>(layout->width));
  EXPECT_EQ(png->height, static_cast<int>(layout->height));
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      const auto& bar = layout->bars[g][s];
      const double v = chart.values[g][s];
      if (std::isnan(v)) {
        EXPECT_EQ(bar.width, 0);
        continue;
      }
      EXPECT_NEAR(layout->x(v), bar.left + bar.width, 1e-9);
      const Rgb inside = png->at(bar.left + bar.width / 2, bar.top + bar.height / 2);
      EXPECT_TRUE(same_colour(inside, f_measure_series_colour(s))) << g << "," << s << " " << describe(inside);
      // Just past the end of the bar (beyond its value label's start): not the bar's colour.
      const Rgb past = png->at(bar.left + bar.width + 2, bar.top + 1);
      EXPECT_FALSE(same_colour(past, f_measure_series_colour(s))) << g << "," << s;
    }
  }
}

TEST_F(FMeasureChartTest, SvgHoldsOneBarPerValue) {
  const FMeasureChart chart = paper_chart();
  const std::string file = path("chart.svg");
  ASSERT_TRUE(render_f_measure_chart(chart, file).ok());
  // Bars plus one legend swatch per series; the missing value has no bar.
  EXPECT_EQ(count_svg_paths(file, "fill", f_measure_series_colour(0)), 4 + 1);
  EXPECT_EQ(count_svg_paths(file, "fill", f_measure_series_colour(1)), 4 + 1);
  EXPECT_EQ(count_svg_paths(file, "fill", f_measure_series_colour(2)), 3 + 1);
}

TEST_F(FMeasureChartTest, ManySeriesAndGroupsStayApart) {
  FMeasureChart chart;
  chart.title = "twelve methods, twenty trials";
  for (int s = 0; s < 12; ++s) chart.series.push_back("method " + std::to_string(s));
  for (int g = 0; g < 20; ++g) {
    chart.groups.push_back("Category trial " + std::to_string(g));
    std::vector<double> row;
    for (int s = 0; s < 12; ++s) row.push_back(std::fmod(0.37 * (g + 1) + 0.11 * s, 1.0));
    chart.values.push_back(row);
  }
  chart.separators = {10};
  Result<FMeasureChartLayout> layout = layout_f_measure_chart(chart);
  ASSERT_TRUE(layout.ok());
  double previous_bottom = layout->plot_top;
  for (const auto& group : layout->bars) {
    for (const auto& bar : group) {
      EXPECT_GE(bar.top, previous_bottom);
      EXPECT_GE(bar.height, 9);
      previous_bottom = bar.top + bar.height;
    }
  }
  EXPECT_LE(previous_bottom, layout->plot_bottom);
  // Colours repeat after eight series, told apart by hatching.
  EXPECT_EQ(f_measure_series_colour(8), f_measure_series_colour(0));
  EXPECT_NE(f_measure_series_colour(1), f_measure_series_colour(0));
  const std::string file = path("many.png");
  ASSERT_TRUE(render_f_measure_chart(chart, file).ok());
  const auto png = read_png(file);
  ASSERT_TRUE(png);
  const auto& hatched = layout->bars[0][8];
  int white = 0;
  for (double x = hatched.left + 1; x < hatched.left + hatched.width - 1; x += 1) {
    white += same_colour(png->at(x, hatched.top + hatched.height / 2), greys::white, 0.15) ? 1 : 0;
  }
  EXPECT_GT(white, 0) << "series 9 is hatched";
  // So tall a chart repeats its legend under the axis: one swatch more per series.
  const std::string svg = path("many.svg");
  ASSERT_TRUE(render_f_measure_chart(chart, svg).ok());
  EXPECT_EQ(count_svg_paths(svg, "fill", f_measure_series_colour(5)), 20 + 2);  // used by series 5 only
}

TEST_F(FMeasureChartTest, InconsistentChartsAreRefusedAndWriteNothing) {
  FMeasureChart rows = paper_chart();
  rows.values.pop_back();
  FMeasureChart columns = paper_chart();
  columns.values[1].push_back(0.5);
  FMeasureChart range = paper_chart();
  range.values[0][0] = 1.5;
  FMeasureChart separator = paper_chart();
  separator.separators = {4};
  for (const FMeasureChart& c : {rows, columns, range, separator}) {
    Status st = render_f_measure_chart(c, path("chart.png"));
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().kind, ErrorKind::bad_usage);
    EXPECT_FALSE(layout_f_measure_chart(c).ok());
  }
  EXPECT_FALSE(render_f_measure_chart(paper_chart(), path("chart.pdf")).ok());
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

}  // namespace
}  // namespace keypose

#include "eval_chart.hpp"

#ifndef KEYPOSE_HAVE_F_MEASURE_CHART
#define KEYPOSE_HAVE_F_MEASURE_CHART 0
#endif

#if KEYPOSE_HAVE_F_MEASURE_CHART
#include "keypose/render/f_measure_chart.hpp"
#endif

namespace keypose::cli {

bool eval_chart_available() { return KEYPOSE_HAVE_F_MEASURE_CHART != 0; }

Status write_eval_chart(const EvalSetup& setup, const DatasetEvaluation& result, const std::string& path) {
#if KEYPOSE_HAVE_F_MEASURE_CHART
  const CategorySummary& sum = result.summary;
  FMeasureChart chart;
  chart.title = "F-measure per motion category (" + setup.manifest + ")";
  chart.series = setup.labels;
  std::vector<bool> periodic;
  for (const std::string& c : sum.categories) {
    bool p = false;
    for (const TrialEvaluation& t : result.trials) p = p || (t.trial.category == c && t.truth.periodic);
    periodic.push_back(p);
  }
  for (std::size_t c = 0; c < sum.categories.size(); ++c) {
    if (c > 0 && periodic[c] != periodic[c - 1]) chart.separators.push_back(c);
    chart.groups.push_back(sum.categories[c]);
    chart.values.push_back(sum.mean_f[c]);
  }
  chart.separators.push_back(chart.groups.size());
  chart.groups.push_back("mean of categories");
  chart.values.push_back(sum.mean_of_category_means);
  return render_f_measure_chart(chart, path);
#else
  (void)setup;
  (void)result;
  return make_error(ErrorKind::bad_usage, {}, "--chart " + path + ": this build has no chart renderer",
                    "build with the render layer (include/keypose/render/f_measure_chart.hpp), or plot the JSON/CSV output");
#endif
}

}  // namespace keypose::cli

#include "keypose/core/extrema.hpp"

#include <algorithm>

namespace keypose {

std::string_view to_string(ExtremumKind kind) {
  return kind == ExtremumKind::minimum ? "min" : "max";
}

std::string_view to_string(ExtremaSelection selection) {
  switch (selection) {
    case ExtremaSelection::minima: return "min";
    case ExtremaSelection::maxima: return "max";
    case ExtremaSelection::both: break;
  }
  return "both";
}

std::vector<Extremum> find_local_extrema(std::span<const double> signal,
                                         ExtremaSelection selection) {
  std::vector<Extremum> out;
  const std::size_t n = signal.size();
  const bool want_min = selection != ExtremaSelection::maxima;
  const bool want_max = selection != ExtremaSelection::minima;
  std::size_t begin = 0;
  while (begin < n) {
    std::size_t end = begin + 1;  // [begin, end) is a run of equal samples
    while (end < n && signal[end] == signal[begin]) ++end;
    if (begin > 0 && end < n) {
      const double v = signal[begin];
      const bool above_left = signal[begin - 1] < v;
      const bool above_right = signal[end] < v;
      const std::size_t middle = begin + (end - 1 - begin) / 2;
      if (above_left && above_right && want_max) {
        out.push_back({middle, ExtremumKind::maximum});
      } else if (!above_left && !above_right && want_min) {
        out.push_back({middle, ExtremumKind::minimum});
      }
    }
    begin = end;
  }
  return out;
}

double prominence(std::span<const double> signal, const Extremum& extremum) {
  const bool is_max = extremum.kind == ExtremumKind::maximum;
  // Work on the maximum's view: for minima, heights are negated.
  auto height = [&](std::size_t i) { return is_max ? signal[i] : -signal[i]; };
  const double peak = height(extremum.index);

  double left_base = peak;
  for (std::size_t i = extremum.index; i-- > 0;) {
    const double h = height(i);
    if (h > peak) break;
    left_base = std::min(left_base, h);
  }
  double right_base = peak;
  for (std::size_t i = extremum.index + 1; i < signal.size(); ++i) {
    const double h = height(i);
    if (h > peak) break;
    right_base = std::min(right_base, h);
  }
  return peak - std::max(left_base, right_base);
}

}  // namespace keypose

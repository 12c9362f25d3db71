#include "keypose/render/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace keypose {

AxisTicks nice_ticks(double low, double high, int target) {
  AxisTicks ticks;
  if (!(high > low)) {
    ticks.values.push_back(low);
    return ticks;
  }
  const double raw = (high - low) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * 0.999) {
      step = m * magnitude;
      break;
    }
  }
  ticks.step = step;
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const double eps = step * 1e-9;
  for (double k = std::ceil((low - eps) / step); k * step <= high + eps; k += 1) ticks.values.push_back(k * step);
  return ticks;
}

std::string format_tick(double value, const AxisTicks& ticks) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", ticks.decimals, value);
  std::string out = buffer;
  if (out.find_first_not_of("-0.") == std::string::npos && out.front() == '-') out.erase(0, 1);
  return out;
}

}  // namespace keypose

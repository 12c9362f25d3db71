#include "keypose/methods/method_parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace keypose {

Error usage_error(std::string message, std::string hint) {
  return make_error(ErrorKind::bad_usage, {}, std::move(message), std::move(hint));
}

Status check_parameters(const std::string& method, const MethodParameters& parameters,
                        std::initializer_list<const char*> known) {
  for (const auto& [key, value] : parameters) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return usage_error("method '" + method + "' has no parameter '" + key + "'",
                   list.empty() ? "it takes no parameters" : "it takes: " + list);
    }
  }
  return {};
}

Result<double> number_parameter(const std::string& method, const MethodParameters& parameters,
                                const std::string& key, double fallback, double minimum) {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return fallback;
  double value = 0;
  const std::string& text = it->second;
  const auto [stop, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || stop != text.data() + text.size() || !std::isfinite(value)) {
    return usage_error(method + ": " + key + "=" + text + " is not a number");
  }
  if (value < minimum) return usage_error(method + ": " + key + " must be at least " + std::to_string(minimum));
  return value;
}

Result<ExtremaSelection> mode_parameter(const std::string& method, const MethodParameters& parameters,
                                        ExtremaSelection fallback) {
  const auto it = parameters.find("mode");
  if (it == parameters.end()) return fallback;
  if (it->second == "max") return ExtremaSelection::maxima;
  if (it->second == "min") return ExtremaSelection::minima;
  if (it->second == "both") return ExtremaSelection::both;
  return usage_error(method + ": mode=" + it->second + " is not max, min or both");
}

Result<bool> flag_parameter(const std::string& method, const MethodParameters& parameters, const std::string& key,
                            bool fallback) {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return fallback;
  if (it->second == "true" || it->second == "1" || it->second == "yes") return true;
  if (it->second == "false" || it->second == "0" || it->second == "no") return false;
  return usage_error(method + ": " + key + "=" + it->second + " is not true or false");
}

Result<GvKeyposeSettings> extrema_parameters(const std::string& method, const MethodParameters& parameters,
                                             const GvKeyposeSettings& defaults, const std::string& signal) {
  Result<ExtremaSelection> mode = mode_parameter(method, parameters, defaults.selection);
  if (!mode) return std::move(mode).error();
  Result<bool> literal = flag_parameter(method, parameters, "literal", false);
  if (!literal) return std::move(literal).error();
  if (*literal) {
    if (parameters.contains("smooth") || parameters.contains("prominence")) {
      return usage_error(method + ": literal=true takes no smoothing or prominence",
                         "the literal method is every extremum of the raw " + signal);
    }
    return GvKeyposeSettings::literal(*mode);
  }
  Result<double> smooth = number_parameter(method, parameters, "smooth", defaults.smoothing_sigma_seconds, 0);
  if (!smooth) return std::move(smooth).error();
  Result<double> prominence = number_parameter(method, parameters, "prominence", defaults.min_prominence, 0);
  if (!prominence) return std::move(prominence).error();
  return GvKeyposeSettings{*mode, *smooth, *prominence};
}

Result<std::optional<std::size_t>> count_parameter(const std::string& method, const MethodParameters& parameters,
                                                   const std::string& key, std::size_t minimum) {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return std::optional<std::size_t>();
  std::size_t value = 0;
  const std::string& text = it->second;
  const auto [stop, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || stop != text.data() + text.size()) {
    return usage_error(method + ": " + key + "=" + text + " is not a whole number");
  }
  if (value < minimum) return usage_error(method + ": " + key + " must be at least " + std::to_string(minimum));
  return std::optional<std::size_t>(value);
}

Result<std::string> choice_parameter(const std::string& method, const MethodParameters& parameters,
                                     const std::string& key, std::initializer_list<const char*> choices,
                                     const std::string& fallback) {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return fallback;
  std::string list;
  for (const char* c : choices) {
    if (it->second == c) return it->second;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  return usage_error(method + ": " + key + "=" + it->second + " is not one of " + list);
}

Result<std::size_t> requested_count(const std::string& method, std::optional<std::size_t> parameter,
                                    const MethodRequest& request) {
  if (parameter) return *parameter;
  if (request.keypose_count) return *request.keypose_count;
  return usage_error(method + " needs the number of keyposes to place",
               "give --param count=K (eval passes the number of ground-truth keyposes)");
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace keypose

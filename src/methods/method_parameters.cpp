#include "keypose/methods/method_parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace keypose {

namespace {

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

/// The hint of a value error: what the parameter is and takes.
std::string about(const ParameterSpec& spec) { return spec.name + " (" + spec.range_text() + "): " + spec.help; }

Error value_error(const std::string& method, const ParameterSpec& spec, const std::string& text,
                  const std::string& is_not) {
  return usage_error(method + ": " + spec.name + "=" + text + " is not " + is_not, about(spec));
}

}  // namespace

Error usage_error(std::string message, std::string hint) {
  return make_error(ErrorKind::bad_usage, {}, std::move(message), std::move(hint));
}

std::string ParameterSpec::range_text() const {
  switch (type) {
    case ParameterType::flag: return "true|false";
    case ParameterType::choice: return joined(choices, "|");
    case ParameterType::number:
    case ParameterType::whole_number: {
      std::string out = type == ParameterType::number ? "number" : "whole number";
      if (minimum) out += (minimum->excluded ? " > " : " >= ") + short_number(minimum->value);
      return out;
    }
  }
  return {};
}

Status check_minimum(const std::string& method, const ParameterSpec& spec, double value) {
  if (!spec.minimum) return {};
  const Minimum& m = *spec.minimum;
  if (m.excluded ? value > m.value : value >= m.value) return {};
  return usage_error(
      method + ": " + spec.name + " must be " + (m.excluded ? "> " : "at least ") + short_number(m.value), about(spec));
}

Result<double> read_number(const std::string& method, const ParameterSpec& spec, const std::string& text) {
  double value = 0;
  const auto [stop, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || stop != text.data() + text.size() || !std::isfinite(value)) {
    return value_error(method, spec, text, "a number");
  }
  return value;
}

Result<std::size_t> read_whole_number(const std::string& method, const ParameterSpec& spec, const std::string& text) {
  std::size_t value = 0;
  const auto [stop, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || stop != text.data() + text.size()) return value_error(method, spec, text, "a whole number");
  return value;
}

Result<bool> read_flag(const std::string& method, const ParameterSpec& spec, const std::string& text) {
  if (text == "true" || text == "1" || text == "yes") return true;
  if (text == "false" || text == "0" || text == "no") return false;
  return value_error(method, spec, text, "true or false");
}

Result<std::size_t> read_choice(const std::string& method, const ParameterSpec& spec, const std::string& text) {
  for (std::size_t i = 0; i < spec.choices.size(); ++i) {
    if (spec.choices[i] == text) return i;
  }
  return value_error(method, spec, text, "one of " + joined(spec.choices, ", "));
}

Status check_parameter_names(const std::string& method, const MethodParameters& parameters,
                             std::span<const ParameterSpec> specs) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : specs) names.push_back(spec.name);
  for (const auto& [key, value] : parameters) {
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      return usage_error("method '" + method + "' has no parameter '" + key + "'",
                         names.empty() ? "it takes no parameters" : "it takes: " + joined(names, ", "));
    }
  }
  return {};
}

bool given_true(const MethodParameters& parameters, const std::string& key) {
  const auto it = parameters.find(key);
  return it != parameters.end() && (it->second == "true" || it->second == "1" || it->second == "yes");
}

Result<std::size_t> requested_count(const std::string& method, std::optional<std::size_t> parameter,
                                    const MethodRequest& request) {
  if (parameter) return *parameter;
  if (request.keypose_count) return *request.keypose_count;
  return usage_error(method + " needs the number of keyposes to place",
                     method == "salient"
                         ? "give --count K (or --param count=K), or --param error=F for the fewest keys within F "
                           "of the pose range; eval passes the number of ground-truth keyposes"
                         : "give --count K (or --param count=K); eval passes the number of ground-truth keyposes");
}

std::string short_number(double value, int significant_digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", significant_digits, value);
  return text;
}

}  // namespace keypose

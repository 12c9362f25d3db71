// Reading a method's parameters with clear usage errors.
#pragma once

#include <initializer_list>
#include <string>

#include "keypose/core/error.hpp"
#include "keypose/core/extrema.hpp"
#include "keypose/methods/keypose_method.hpp"

namespace keypose {

/// Refuses parameters outside `known`, naming the method and what it takes.
[[nodiscard]] Status check_parameters(const std::string& method, const MethodParameters& parameters,
                                      std::initializer_list<const char*> known);

/// The value of `key` as a number (default when absent); refuses non-numbers and values below `minimum`.
[[nodiscard]] Result<double> number_parameter(const std::string& method, const MethodParameters& parameters,
                                              const std::string& key, double fallback, double minimum);

/// "max", "min" or "both" (default when absent).
[[nodiscard]] Result<ExtremaSelection> mode_parameter(const std::string& method, const MethodParameters& parameters,
                                                      ExtremaSelection fallback);

/// "true"/"1"/"yes" or "false"/"0"/"no" (default when absent).
[[nodiscard]] Result<bool> flag_parameter(const std::string& method, const MethodParameters& parameters,
                                          const std::string& key, bool fallback);

}  // namespace keypose

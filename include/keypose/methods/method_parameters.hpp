// Reading a method's parameters with clear usage errors.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>

#include "keypose/core/error.hpp"
#include "keypose/core/extrema.hpp"
#include "keypose/core/gv_keyposes.hpp"
#include "keypose/methods/keypose_method.hpp"

namespace keypose {

/// A usage error (exit 2): what a user asked for cannot be done.
[[nodiscard]] Error usage_error(std::string message, std::string hint = {});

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

/// mode, smooth, prominence and literal, as the extrema methods (gv, kinesphere) take them;
/// absent ones take `defaults`' values (a literal method keeps only the mode). literal=true
/// with smooth or prominence is a usage error; `signal` names the curve in its hint ("GV").
[[nodiscard]] Result<GvKeyposeSettings> extrema_parameters(const std::string& method, const MethodParameters& parameters,
                                                           const GvKeyposeSettings& defaults, const std::string& signal);

/// The value of `key` as a whole number (nullopt when absent); refuses anything else and
/// values below `minimum`.
[[nodiscard]] Result<std::optional<std::size_t>> count_parameter(const std::string& method,
                                                                 const MethodParameters& parameters,
                                                                 const std::string& key, std::size_t minimum);

/// The value of `key`, which must be one of `choices` (default when absent).
[[nodiscard]] Result<std::string> choice_parameter(const std::string& method, const MethodParameters& parameters,
                                                   const std::string& key, std::initializer_list<const char*> choices,
                                                   const std::string& fallback);

/// The number of keyposes a count-taking method places: its own `count` parameter when the
/// user gave one (an explicit choice wins), else the request's (eval sets it to the number of
/// ground-truth keyposes). Neither is a usage error naming the parameter.
[[nodiscard]] Result<std::size_t> requested_count(const std::string& method, std::optional<std::size_t> parameter,
                                                  const MethodRequest& request);

/// A number as parameters are written and labels show it: printf's %g.
[[nodiscard]] std::string short_number(double value);

}  // namespace keypose

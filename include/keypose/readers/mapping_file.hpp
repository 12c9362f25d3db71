// The user's body-point mapping: a JSON object from point names to joint names.
//
//   { "head": "Head_Top", "left_finger": "L_Index1", "right_finger": null }
//
// A string names the joint for that point; null drops the point from the GV. Points not
// named keep the automatic mapping. Keys starting with '_' are comments.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "keypose/core/body_points.hpp"

namespace keypose {

[[nodiscard]] Result<std::vector<MappingOverride>> parse_mapping(std::string_view text, const std::string& name);
[[nodiscard]] Result<std::vector<MappingOverride>> read_mapping_file(const std::string& path);

}  // namespace keypose

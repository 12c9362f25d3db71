#include "keypose/readers/mapping_file.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace keypose {

namespace {

SourceLocation location_of_offset(std::string_view text, std::size_t offset, const std::string& name) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {name, line, static_cast<int>(offset - line_start + 1)};
}

/// Where `"key"` is written as a key of the top-level object (the text parsed already).
std::size_t offset_of_key(std::string_view text, const std::string& key) {
  const std::string quoted = nlohmann::json(key).dump();
  for (std::size_t at = text.find(quoted); at != std::string_view::npos; at = text.find(quoted, at + 1)) {
    std::size_t after = at + quoted.size();
    while (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '\r' || text[after] == '\n')) ++after;
    if (after < text.size() && text[after] == ':') return at;
  }
  return 0;
}

std::string point_list() {
  std::string out;
  for (std::size_t i = 0; i < body_point_count; ++i) {
    out += (i ? ", " : "") + std::string(body_point_name(body_point_at(i)));
  }
  return out;
}

}  // namespace

Result<std::vector<MappingOverride>> parse_mapping(std::string_view text, const std::string& name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // parse_error knows where; the parser also throws out_of_range, for a number too large
    // for a double (found by fuzz/fuzz_mapping.cpp), which does not.
    std::string what = e.what();
    if (const std::size_t id_end = what.find("] "); what.starts_with("[json.exception") && id_end != std::string::npos) {
      what = what.substr(id_end + 2);
    }
    if (const std::size_t colon = what.rfind(": "); colon != std::string::npos) what = what.substr(colon + 2);
    std::size_t offset = 0;
    if (const auto* parse = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
      offset = parse->byte > 0 ? parse->byte - 1 : 0;
    } else if (const std::size_t open = what.find('\''), close = what.rfind('\''); open < close) {
      // "number overflow parsing '1e999'": the number's first place in the text.
      offset = std::min(text.find(what.substr(open + 1, close - open - 1)), text.size());
    }
    const SourceLocation where = location_of_offset(text, offset, name);
    return make_error(ErrorKind::bad_input, where, "the mapping file is not valid JSON: " + what,
                      R"(expected an object such as { "head": "Head", "left_finger": null })");
  }
  if (!doc.is_object()) {
    return make_error(ErrorKind::bad_input, SourceLocation{name, 1, 1}, "the mapping file must hold one JSON object",
                      R"(expected an object such as { "head": "Head", "left_finger": null })");
  }
  std::vector<MappingOverride> out;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key().starts_with('_')) continue;
    const SourceLocation where = location_of_offset(text, offset_of_key(text, it.key()), name);
    const std::optional<BodyPoint> point = body_point_from_name(it.key());
    if (!point) {
      return make_error(ErrorKind::bad_input, where, fmt::format("unknown body point '{}'", it.key()),
                        "the points are: " + point_list());
    }
    MappingOverride o;
    o.target = *point;
    o.where = where;
    if (it.value().is_string()) {
      o.joint = it.value().get<std::string>();
      if (o.joint->empty()) return make_error(ErrorKind::bad_input, where, fmt::format("'{}' names an empty joint", it.key()));
    } else if (!it.value().is_null()) {
      return make_error(ErrorKind::bad_input, where,
                        fmt::format("the value of '{}' must be a joint name or null", it.key()),
                        "a string names the joint; null leaves the point out");
    }
    out.push_back(std::move(o));
  }
  return out;
}

Result<std::vector<MappingOverride>> read_mapping_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, "cannot open the mapping file", "check the path");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_mapping(buffer.str(), path);
}

}  // namespace keypose

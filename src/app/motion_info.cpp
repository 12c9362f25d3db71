#include "keypose/app/motion_info.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "keypose/app/text_reports.hpp"
#include "keypose/core/printable_text.hpp"
#include "keypose/core/setting_names.hpp"
#include "keypose/core/simd_path.hpp"

namespace keypose {

namespace {

std::string channel_list(const Skeleton& skeleton, const Joint& joint) {
  std::string out;
  for (int c = 0; c < joint.channel_count; ++c) {
    const ChannelKind kind = skeleton.channels[static_cast<std::size_t>(joint.first_channel + c)];
    out += (c ? " " : "") + std::string(channel_name(kind));
  }
  return out;
}

std::string joined(const std::vector<std::string>& names, std::string_view separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : std::string(separator)) + n;
  return out;
}

/// Words wrapped at about 100 columns, each line after the first indented by `indent`.
std::string wrapped(const std::vector<std::string>& words, std::size_t indent) {
  std::string out, line;
  for (const std::string& w : words) {
    if (!line.empty() && line.size() + w.size() + 1 > 100 - indent) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  return out + line;
}

/// The events as they happened (a file groups them by label and side), equal times in file order.
std::vector<TakeEvent> in_time_order(std::vector<TakeEvent> events) {
  std::stable_sort(events.begin(), events.end(),
                   [](const TakeEvent& x, const TakeEvent& y) { return x.time < y.time; });
  return events;
}

/// A marker file's points, events and gaps, for `info`.
std::string markers_text(const MotionAnalysis& a) {
  const MarkerTakeSummary& m = *a.markers;
  std::vector<std::string> labelled, unlabelled;
  std::map<std::string, std::size_t> outputs;
  for (const TakePoint& p : m.take.points) {
    if (p.kind == PointKind::marker) labelled.push_back(p.label);
    if (p.kind == PointKind::unlabelled) unlabelled.push_back(p.label);
    if (p.kind == PointKind::model_output) ++outputs[p.output_type];
  }
  const auto plural = [](const std::string& type, std::size_t n) {
    if (n == 1) return type;
    if (type == "segment axis") return std::string("segment axes");
    if (type == "centre of mass") return std::string("centres of mass");
    return type + "s";
  };
  std::string kinds;
  for (const auto& [type, n] : outputs) kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", n, plural(type, n));
  std::size_t output_count = 0;
  for (const auto& [type, n] : outputs) output_count += n;
  std::string text = fmt::format("  markers    {} labelled, {} unlabelled, {} model outputs{}\n", labelled.size(),
                                 unlabelled.size(), output_count, kinds.empty() ? "" : " (" + kinds + ")");
  if (!labelled.empty()) text += "             " + wrapped(labelled, 13) + "\n";
  if (!m.take.system.empty()) text += "  recorded   by " + m.take.system + "\n";
  for (const std::string& note : m.take.notes) text += "  layout     " + note + "\n";
  text += "  marker set " + (m.marker_set.empty() ? std::string("none recognised") : m.marker_set) +
          (m.subject.empty() ? std::string() : ", subject " + m.subject) + "\n";
  text += fmt::format("  events     {}\n", m.take.events.size());
  for (const TakeEvent& e : in_time_order(m.take.events)) {
    text += fmt::format("    {:<14} {:<8} {:8.3f} s  frame {}\n", e.label, e.context, e.time,
                        m.take.frame_of(e.time, a.header.frame_time));
  }
  const MarkerGaps& g = m.gaps;
  if (!m.marker_set.empty()) {
    text += fmt::format("  gaps       {} filled (at most {} frames each, in {} frames)", g.filled.size(), g.max_filled,
                        g.filled_frames);
    if (g.left_out_before > 0)
      text += fmt::format("; frames 0..{} left out: {}", g.left_out_before - 1, g.before_reason);
    if (g.left_out_from) {
      text += fmt::format("; frames {}..{} left out: {}", *g.left_out_from, *g.left_out_from + g.left_out_after - 1,
                          g.after_reason);
    }
    text += "\n";
  }
  return text;
}

}  // namespace

Json motion_info_json(const MotionAnalysis& a, const InputSettings& input) {
  Json out = analysis_json(a);
  Json joints = Json::array();
  for (const Joint& j : a.skeleton.joints) {
    Json e;
    e["name"] = j.name;
    e["parent"] = j.parent >= 0 ? Json(a.skeleton.joints[static_cast<std::size_t>(j.parent)].name) : Json(nullptr);
    e["end_point"] = j.is_end_point;
    e["channels"] = channel_list(a.skeleton, j);
    e["offset"] = {j.offset.x, j.offset.y, j.offset.z};
    joints.push_back(std::move(e));
  }
  Json left_out = Json::array();
  for (const LeftOutNode& n : a.header.left_out_nodes) left_out.push_back({{"name", n.name}, {"reason", n.reason}});
  out["skeleton"] = {
      {"joints", std::move(joints)}, {"channel_count", a.skeleton.channel_count()}, {"left_out", std::move(left_out)}};
  if (a.mapping_problem) {
    out["body_points"]["problem"] = {{"where", format_location(a.mapping_problem->where)},
                                     {"message", a.mapping_problem->message},
                                     {"hint", a.mapping_problem->hint}};
  }
  if (a.markers) {
    Json points = Json::array();
    for (const TakePoint& p : a.markers->take.points) {
      Json e = {{"label", p.label}, {"kind", std::string(to_string(p.kind))}};
      if (!p.subject.empty()) e["subject"] = p.subject;
      if (!p.output_type.empty()) e["output_type"] = p.output_type;
      if (!p.description.empty()) e["description"] = p.description;
      points.push_back(std::move(e));
    }
    Json events = Json::array();
    for (const TakeEvent& e : in_time_order(a.markers->take.events)) {
      events.push_back({{"label", e.label},
                        {"context", e.context},
                        {"subject", e.subject},
                        {"time", e.time},
                        {"frame", a.markers->take.frame_of(e.time, a.header.frame_time)}});
    }
    out["markers"]["file_points"] = std::move(points);
    out["markers"]["file_events"] = std::move(events);
  }
  out["settings"] = {{"input", input.settings_json()}};
  out["code_path"] = std::string(simd_path_description());
  return out;
}

std::string motion_info_text(const MotionAnalysis& a) {
  std::string text = motion_summary(a);
  std::size_t end_points = 0;
  for (const Joint& j : a.skeleton.joints) end_points += j.is_end_point ? 1 : 0;
  if (a.markers) {
    text += markers_text(a);
  } else {
    text += fmt::format("  skeleton   {} joints and {} end points, {} channels per frame, lengths in {}\n",
                        a.skeleton.joint_count() - end_points, end_points, a.skeleton.channel_count(),
                        a.skeleton.length_unit);
  }
  std::vector<int> depth(a.skeleton.joint_count(), 0);
  for (std::size_t i = 0; i < a.skeleton.joint_count() && !a.markers; ++i) {
    const Joint& j = a.skeleton.joints[i];
    depth[i] = j.parent >= 0 ? depth[static_cast<std::size_t>(j.parent)] + 1 : 0;
    const std::string label = std::string(2 * static_cast<std::size_t>(depth[i]), ' ') + printable_name(j.name);
    text += fmt::format("    {:<40} {}\n", label, j.is_end_point ? "(end point)" : channel_list(a.skeleton, j));
  }
  if (!a.header.left_out_nodes.empty()) {
    text += fmt::format("  left out   {} node{} of the file that {} not part of the body (not drawn, not exported):\n",
                        a.header.left_out_nodes.size(), a.header.left_out_nodes.size() == 1 ? "" : "s",
                        a.header.left_out_nodes.size() == 1 ? "is" : "are");
    for (const LeftOutNode& n : a.header.left_out_nodes) text += fmt::format("    {:<40} {}\n", n.name, n.reason);
  }
  if (!a.header.takes.empty()) {
    text += fmt::format("  animations {} (reading {}; choose with {})\n", a.header.takes.size(), a.header.take,
                        spelled("animation", "INDEX|NAME"));
    for (std::size_t i = 0; i < a.header.takes.size(); ++i) {
      const MotionTake& t = a.header.takes[i];
      text += fmt::format("    {:>3}  {:<30} {:8.3f} s  {:>6} frames at {:g} fps{}\n", i,
                          t.name.empty() ? "(no name)" : printable_name(t.name), t.duration_seconds, t.frame_count,
                          t.fps, t.problem.empty() ? "" : "  cannot be read: " + t.problem);
    }
  }
  if (a.mapping_problem) {
    // What `info` is for on a rig the tool cannot read: the tree above, what was found and
    // what is missing below, to write a mapping file from.
    text += "  mapping    NOT MAPPED: " + escaped(a.mapping_problem->message) + "\n";
    text += a.markers
                ? "             name the markers of every point, the pelvis and both hips in a mapping file "
                  "(docs/formats.md, \"C3D and TRC\") and pass it with " +
                      spelled("mapping", "FILE") + "\n"
                : "             write a mapping file naming the joints of the missing points (docs/motion_data.md, "
                  "\"The 16 body points\") and pass it with " +
                      spelled("mapping", "FILE") + "\n";
  } else {
    text += "  up         " + a.up.reason + "\n";
    text += "  body       " + a.body_check.summary + "\n";
    for (const BipedFinding& f : a.body_check.findings) text += "             " + f.text + "\n";
  }
  text += "  body points\n";
  for (const MappedPoint& p : a.mapping.points) {
    const bool missing = p.joint < 0 && a.mapping_problem;
    const std::string made_of = !p.markers.empty() ? printable_name(joined(p.markers, " + "))
                                                   : (p.joint >= 0 ? printable_name(p.joint_name) : "-");
    text += fmt::format("    {:<15} {:<28} {}{}\n", body_point_name(p.target), made_of,
                        missing ? "MISSING" : std::string(to_string(p.source)),
                        p.note.empty() ? "" : ": " + escaped(p.note));
  }
  if (a.markers && !a.markers->marker_set.empty()) {
    for (BodyTrack t : {BodyTrack::pelvis, BodyTrack::left_hip, BodyTrack::right_hip}) {
      text +=
          fmt::format("    {:<15} {:<28} {}\n", body_track_name(t), joined(a.markers->made_of[track_index(t)], " + "),
                      to_string(a.markers->sources[track_index(t)]));
    }
  }
  text += "  code path  " + std::string(simd_path_description()) + "\n";
  text += fmt::format("  warnings   {}\n", a.warnings.size());
  for (const Warning& w : a.warnings) text += "    " + w.to_string() + "\n";
  return text;
}

}  // namespace keypose

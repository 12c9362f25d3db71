#include "keypose/methods/body_events.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "keypose/core/body_height.hpp"
#include "keypose/core/extrema.hpp"
#include "keypose/core/limits.hpp"
#include "keypose/core/percentile.hpp"
#include "keypose/core/smoothing.hpp"
#include "keypose/methods/holds.hpp"
#include "keypose/methods/limb_stops.hpp"

namespace keypose {

namespace {

constexpr double stroke_horizon_seconds = 1.0;  ///< How far a contact's or a hold's movement is looked at.
constexpr std::size_t floor_percent = 5;        ///< A foot's floor level: this percentile of its height.

struct Limb {
  BodyPoint point;   ///< The limb's end (wrist, ankle): stops, strokes, speed peaks.
  BodyPoint tip;     ///< Its tip (finger, toe): contacts take the lower of the two.
  const char* part;  ///< "left_foot" ...: contact names.
  bool foot;
};
constexpr std::array<Limb, 4> limbs = {{
    {BodyPoint::left_wrist, BodyPoint::left_finger, "left_hand", false},
    {BodyPoint::right_wrist, BodyPoint::right_finger, "right_hand", false},
    {BodyPoint::left_ankle, BodyPoint::left_toe, "left_foot", true},
    {BodyPoint::right_ankle, BodyPoint::right_toe, "right_foot", true},
}};
constexpr std::array<BodyPoint, 7> apex_points = {BodyPoint::head,       BodyPoint::left_wrist, BodyPoint::right_wrist,
                                                  BodyPoint::left_knee,  BodyPoint::right_knee, BodyPoint::left_ankle,
                                                  BodyPoint::right_ankle};

std::optional<std::size_t> index_of(const MotionAnalysis& a, BodyPoint p) {
  const auto it = std::find(a.points.begin(), a.points.end(), p);
  if (it == a.points.end()) return std::nullopt;
  return static_cast<std::size_t>(it - a.points.begin());
}

double distance(std::span<const double> a, std::span<const double> b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

/// The largest displacement of any body point between two poses (length).
double largest_displacement(const PoseTrajectory& t, std::size_t i, std::size_t j) {
  double out = 0;
  const std::span<const double> a = t.pose(i), b = t.pose(j);
  for (std::size_t p = 0; p < t.point_count; ++p)
    out = std::max(out, distance(a.subspan(3 * p, 3), b.subspan(3 * p, 3)));
  return out;
}

/// The largest displacement of any body point from pose `i` over poses [from, to).
double largest_excursion(const PoseTrajectory& t, std::size_t i, std::size_t from, std::size_t to) {
  double out = 0;
  for (std::size_t j = from; j < to; ++j) out = std::max(out, largest_displacement(t, i, j));
  return out;
}

/// Point `j` of the trajectory (relative to the centroid), smoothed, as n x 3.
std::vector<double> relative_track(const PoseTrajectory& t, std::size_t j, double sigma_samples) {
  const std::size_t n = t.pose_count, d = t.dimension();
  std::vector<double> out(3 * n), column(n);
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t f = 0; f < n; ++f) column[f] = t.coordinates[f * d + 3 * j + a];
    const std::vector<double> smooth = gaussian_smooth(column, sigma_samples);
    for (std::size_t f = 0; f < n; ++f) out[3 * f + a] = smooth[f];
  }
  return out;
}

/// Mean height along `up` of points `js` in every kept frame, smoothed.
std::vector<double> height_track(const MotionAnalysis& a, std::span<const std::size_t> js, Vec3 up,
                                 double sigma_samples) {
  const std::size_t first = a.first_frame, n = a.frame_count - first;
  std::vector<double> h(n);
  for (std::size_t f = 0; f < n; ++f) {
    const std::span<const double> p = a.frame_points(first + f);
    double sum = 0;
    for (std::size_t j : js) sum += p[3 * j] * up.x + p[3 * j + 1] * up.y + p[3 * j + 2] * up.z;
    h[f] = sum / static_cast<double>(js.size());
  }
  return gaussian_smooth(h, sigma_samples);
}
std::vector<double> height_track(const MotionAnalysis& a, std::size_t j, Vec3 up, double sigma_samples) {
  return height_track(a, std::span<const std::size_t>(&j, 1), up, sigma_samples);
}

struct Builder {
  const MotionAnalysis& analysis;
  const PoseTrajectory& t;
  const BodyEventSettings& s;
  double bh = 1;
  double sigma = 1;         ///< Samples.
  std::size_t edge = 0;     ///< Poses at either end with no event.
  std::size_t horizon = 1;  ///< stroke_horizon_seconds in poses.
  std::vector<BodyEvent> out;

  bool reliable(std::size_t i) const { return i >= edge && i + edge < t.pose_count; }
  /// GV maxima are the GV method's, which treats the clip's ends itself (gv_keyposes.hpp).
  /// The event added, or null when frame i is too near an end to be reliable.
  BodyEvent* add(std::size_t i, EventFamily family, KeyType type, std::string name, double salience_length) {
    if (family != EventFamily::gv_max && !reliable(i)) return nullptr;
    out.push_back({i, family, type, std::move(name), salience_length / bh, std::nan("")});
    return &out.back();
  }

  void gv_maxima() {
    const std::size_t first = t.first_frame;
    const std::vector<Keypose> maxima = extract_gv_keyposes(analysis.gv, first, analysis.header.frame_time, s.gv());
    // The smoothed ln GV the maxima are extrema of, for the lowest point between two of them.
    std::vector<double> log_gv(t.pose_count);
    for (std::size_t i = 0; i < t.pose_count; ++i) log_gv[i] = std::log(std::max(analysis.gv[first + i], 1e-300));
    log_gv = gaussian_smooth(log_gv, smoothing_sigma_frames(s.sigma_seconds, analysis.header.frame_time));
    auto lowest = [&](std::size_t a, std::size_t b) {
      std::size_t at = a;
      for (std::size_t i = a; i < b; ++i) {
        if (log_gv[i] < log_gv[at]) at = i;
      }
      return at;
    };
    for (std::size_t k = 0; k < maxima.size(); ++k) {
      const std::size_t i = maxima[k].frame - first;
      const std::size_t before = k == 0 ? 0 : maxima[k - 1].frame - first;
      const std::size_t after = k + 1 == maxima.size() ? t.pose_count : maxima[k + 1].frame - first;
      const double a = largest_displacement(t, i, lowest(before, i + 1));
      const double b = largest_displacement(t, i, lowest(i, after));
      const std::size_t at = out.size();
      add(i, EventFamily::gv_max, KeyType::extreme, "gv_max", std::min(a, b));
      if (out.size() > at) out.back().gv_prominence = maxima[k].prominence;
    }
  }

  void holds_and_dips(const MotionStops& stops) {
    for (std::size_t k = 0; k < stops.stops.size(); ++k) {
      const MotionStop& m = stops.stops[k];
      const std::size_t i = m.index;
      if (m.kind == StopKind::dip) {
        const std::size_t before = k == 0 ? 0 : stops.stops[k - 1].index;
        const std::size_t after = k + 1 == stops.stops.size() ? t.pose_count - 1 : stops.stops[k + 1].index;
        add(i, EventFamily::pose_dip, KeyType::extreme, "pose_dip",
            std::min(largest_displacement(t, i, before), largest_displacement(t, i, after)));
      } else if (m.kind == StopKind::hold_start) {
        add(i, EventFamily::hold_boundary, KeyType::hold, "hold_start",
            largest_excursion(t, i, i > horizon ? i - horizon : 0, i + 1));
      } else {
        add(i, EventFamily::hold_boundary, KeyType::hold, "hold_end",
            largest_excursion(t, i, i, std::min(t.pose_count, i + horizon + 1)));
      }
    }
  }

  void strokes(const MotionStops& stops) {
    const double ft = analysis.header.frame_time;
    const std::vector<LimbStop> all = find_limb_stops(t, analysis.points, ft, {s.sigma_seconds, s.noise_factor});
    for (const Limb& limb : limbs) {
      const std::optional<std::size_t> j = index_of(analysis, limb.point);
      if (!j) continue;
      const std::vector<double> x = relative_track(t, *j, sigma);
      auto at = [&](std::size_t i) { return std::span<const double>(x).subspan(3 * i, 3); };
      const std::vector<double> speed = limb_speed(t, *j, ft, s.sigma_seconds);
      // The limb's stops bound its strokes; the reliable ends of the clip bound the first and last.
      std::vector<std::size_t> ends = {edge};
      for (const LimbStop& l : all) {
        if (l.point == limb.point) ends.push_back(l.index);
      }
      ends.push_back(t.pose_count > edge ? t.pose_count - 1 - edge : 0);
      const std::string name(body_point_name(limb.point));
      for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
        const std::size_t a = ends[k], b = ends[k + 1];
        if (b <= a + 1) continue;
        const double chord = distance(at(a), at(b));
        std::size_t fastest = a + 1;
        for (std::size_t i = a + 1; i < b; ++i) {
          if (speed[i] > speed[fastest]) fastest = i;
        }
        add(fastest, EventFamily::speed_peak, KeyType::breakdown, name + "_fastest", chord);
        if (k + 2 < ends.size()) {  // b is a stop: the shorter of its two strokes
          const double next = distance(at(b), at(ends[k + 2]));
          if (!stops.in_hold(b))
            add(b, EventFamily::limb_stop, KeyType::extreme, name + "_stop", std::min(chord, next));
        }
      }
    }
  }

  void apexes(Vec3 up) {
    auto one = [&](std::span<const std::size_t> js, const std::string& name) {
      const std::vector<double> h = height_track(analysis, js, up, sigma);
      const std::vector<Extremum> extrema = find_local_extrema(h, ExtremaSelection::both);
      const std::vector<double> heights = prominences(h, extrema);
      for (std::size_t k = 0; k < extrema.size(); ++k) {
        const Extremum& e = extrema[k];
        const double p = heights[k];
        if (p < s.min_apex_bh * bh) continue;
        const bool top = e.kind == ExtremumKind::maximum;
        BodyEvent* added = add(e.index, EventFamily::apex, KeyType::extreme, name + (top ? "_apex" : "_low"), p);
        if (added && name == "trunk") added->whole_body = true;
      }
    };
    for (BodyPoint p : apex_points) {
      if (const std::optional<std::size_t> j = index_of(analysis, p)) one({&*j, 1}, std::string(body_point_name(p)));
    }
    // The trunk (neck and shoulders), which rises and falls with the pelvis: a jump's apex.
    std::vector<std::size_t> trunk;
    for (BodyPoint p : {BodyPoint::neck, BodyPoint::left_shoulder, BodyPoint::right_shoulder}) {
      if (const std::optional<std::size_t> j = index_of(analysis, p)) trunk.push_back(*j);
    }
    if (!trunk.empty()) one(trunk, "trunk");
  }

  void contacts(Vec3 up) {
    const double ft = analysis.header.frame_time;
    const std::size_t n = t.pose_count;
    const auto min_run = std::max<std::size_t>(1, frames_in(gaussian_fwhm(s.sigma_seconds), ft));
    // Per limb and frame: the height of its lower point (end or tip) and that point's speed.
    std::vector<double> lowest[limbs.size()], lowest_speed[limbs.size()];
    for (std::size_t l = 0; l < limbs.size(); ++l) {
      const std::optional<std::size_t> j = index_of(analysis, limbs[l].point);
      if (!j) continue;
      lowest[l] = height_track(analysis, *j, up, sigma);
      lowest_speed[l] = world_speed(*j, ft);
      if (const std::optional<std::size_t> tip = index_of(analysis, limbs[l].tip)) {
        const std::vector<double> h = height_track(analysis, *tip, up, sigma);
        const std::vector<double> v = world_speed(*tip, ft);
        for (std::size_t i = 0; i < n; ++i) {
          if (h[i] < lowest[l][i]) lowest[l][i] = h[i], lowest_speed[l][i] = v[i];
        }
      }
    }
    // The floor: where the feet stand (the lower of the feet's floor levels).
    std::optional<double> floor;
    for (std::size_t l = 0; l < limbs.size(); ++l) {
      if (!limbs[l].foot || lowest[l].empty()) continue;
      const double f = low_percentile(lowest[l], floor_percent);
      floor = floor ? std::min(*floor, f) : f;
    }
    if (!floor) return;
    for (std::size_t l = 0; l < limbs.size(); ++l) {
      if (lowest[l].empty()) continue;
      const std::size_t j = *index_of(analysis, limbs[l].point);
      const std::vector<double> x = relative_track(t, j, sigma);
      auto at = [&](std::size_t i) { return std::span<const double>(x).subspan(3 * i, 3); };
      std::vector<bool> down(n);
      for (std::size_t i = 0; i < n; ++i) {
        down[i] = lowest[l][i] <= *floor + s.contact_height_bh * bh && lowest_speed[l][i] <= s.contact_speed_bh * bh;
      }
      // Runs on the floor of at least the smoothing's resolution; shorter breaks are no lift.
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      for (std::size_t i = 0; i < n;) {
        if (!down[i]) {
          ++i;
          continue;
        }
        std::size_t e = i;
        while (e < n && down[e]) ++e;
        if (!runs.empty() && i - runs.back().second <= min_run) {
          runs.back().second = e;
        } else {
          runs.push_back({i, e});
        }
        i = e;
      }
      const std::string part = limbs[l].part;
      auto near_floor = [&](std::size_t i) { return lowest[l][i] <= *floor + s.contact_height_bh * bh; };
      for (auto [a, e] : runs) {
        if (e - a < min_run) continue;
        // The contact is from the first touch to the last: the slow run widened while the limb
        // is still at the floor (it lands fast and takes off fast).
        while (a > 0 && near_floor(a - 1)) --a;
        while (e < n && near_floor(e)) ++e;
        if (a > 0) {
          double travel = 0;
          for (std::size_t i = a > horizon ? a - horizon : 0; i < a; ++i)
            travel = std::max(travel, distance(at(a), at(i)));
          add(a, EventFamily::contact, KeyType::contact, part + "_plant", travel);
        }
        if (e < n) {
          double travel = 0;
          for (std::size_t i = e; i < std::min(n, e + horizon); ++i)
            travel = std::max(travel, distance(at(e - 1), at(i)));
          add(e - 1, EventFamily::contact, KeyType::contact, part + "_lift", travel);
        }
      }
    }
  }

  /// Smoothed world speed of point j over the kept frames (length / s).
  std::vector<double> world_speed(std::size_t j, double ft) const {
    const std::size_t first = t.first_frame, n = t.pose_count;
    std::vector<double> speed(n, 0.0), column(n);
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t f = 0; f < n; ++f) column[f] = analysis.frame_points(first + f)[3 * j + a];
      const std::vector<double> c = gaussian_smooth(column, sigma);
      for (std::size_t f = 0; f < n; ++f) {
        const std::size_t lo = f == 0 ? 0 : f - 1, hi = f + 1 == n ? f : f + 1;
        const double v = hi > lo ? (c[hi] - c[lo]) / (static_cast<double>(hi - lo) * ft) : 0.0;
        speed[f] += v * v;
      }
    }
    for (double& v : speed) v = std::sqrt(v);
    return speed;
  }
};

}  // namespace

KeyType key_type_of_event(const std::string& event) {
  auto ends_with = [&](const char* suffix) {
    const std::string x(suffix);
    return event.size() >= x.size() && event.compare(event.size() - x.size(), x.size(), x) == 0;
  };
  if (event == "hold_start" || event == "hold_end") return KeyType::hold;
  if (ends_with("_plant") || ends_with("_lift")) return KeyType::contact;
  if (ends_with("_fastest") || event == "error_split") return KeyType::breakdown;
  return KeyType::extreme;
}

Result<BodyEvents> body_events(const MotionAnalysis& analysis, const PoseTrajectory& trajectory,
                               const BodyEventSettings& settings) {
  const UpDirection up = motion_up(analysis);
  Result<BodyHeight> height = body_height(analysis.tracks, analysis.first_frame, up);
  if (!height) return std::move(height).error();
  const double ft = analysis.header.frame_time;
  BodyEvents out;
  out.body_height = height->height;
  out.stops = find_motion_stops(trajectory, ft, settings.stops());
  Builder b{analysis, trajectory, settings, {}, {}, {}, {}, {}};
  b.bh = height->height;
  b.sigma = smoothing_sigma_frames(settings.sigma_seconds, ft);
  b.edge = static_cast<std::size_t>(std::ceil(3.0 * b.sigma));
  b.horizon = std::max<std::size_t>(1, frames_in(stroke_horizon_seconds, ft));
  if (trajectory.pose_count > 2 * b.edge + 2) {
    b.gv_maxima();
    b.holds_and_dips(out.stops);
    b.strokes(out.stops);
    b.apexes(height->up);
    b.contacts(height->up);
  }
  // GV maxima inside a hold are sway, not an event.
  std::erase_if(b.out,
                [&](const BodyEvent& e) { return e.family == EventFamily::gv_max && out.stops.in_hold(e.index); });
  std::stable_sort(b.out.begin(), b.out.end(), [](const BodyEvent& a, const BodyEvent& c) {
    return a.index != c.index ? a.index < c.index : a.family < c.family;
  });
  out.events = std::move(b.out);
  return out;
}

}  // namespace keypose

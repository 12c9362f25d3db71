#include "keypose/methods/events_method.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "keypose/core/limits.hpp"
#include "keypose/methods/error_splits.hpp"
#include "keypose/methods/holds.hpp"
#include "keypose/methods/method_table.hpp"
#include "keypose/methods/plain_keypose.hpp"

namespace keypose {

double EventsSettings::snap_window_seconds() const { return gaussian_fwhm(smoothing_sigma_seconds); }

namespace {

using S = EventsSettings;

const MethodTable<S>& table() {
  static const MethodTable<S> table{
      "events",
      "keys an animator would set: extremes, contacts, breakdowns and holds of the whole body",
      {
          number<S>("error", &S::error_fraction, greater_than(0), "error_fraction_of_pose_spread",
                    "split while a pose is farther than this from the time-linear interpolation between its keys, "
                    "times the pose spread"),
          whole_number<S>("count", &S::count, at_least(1), "count",
                          "instead of error: at most N keyposes (the hold edges first, then the split's keys)")
              .absent_means("error decides"),
          number<S>("smooth", &S::smoothing_sigma_seconds, greater_than(0), "smoothing_sigma_s",
                    "sigma of the Gaussian smoothing of every signal, seconds; the placing window is its full width at "
                    "half maximum either side"),
          choice<S>("snap", &S::snap,
                    {{"nearest", EventSnap::nearest},
                     {"stops-first", EventSnap::stops_first},
                     {"salient", EventSnap::salient}},
                    "snap",
                    "a key goes to the nearest event in the window (equal ones by family); to the nearest GV maximum, "
                    "hold boundary, pose dip or limb stop there and only without one to the nearest other event; or "
                    "to the most salient"),
          choice<S>("holds", &S::holds, {{"edges", HoldKeys::edges}, {"one", HoldKeys::one}}, "holds",
                    "edges: the first and last frame of every hold are keys; one: a hold is one keypose"),
          choice<S>("events", &S::events, {{"all", EventChoice::all}, {"stops", EventChoice::stops}}, "events",
                    "the events keys go onto: every family, or GV maxima, holds, pose dips and limb stops only"),
          number<S>("edge_hold", &S::edge_hold_seconds, at_least(0), "edge_hold_s",
                    "holds=edges: the edges of holds at least this long (seconds) are keys"),
          number<S>("strong", &S::strong_salience_bh, at_least(0), "strong_salience_bh",
                    "the whole body's apexes and lowest points (the trunk's) at least this salient (body heights) "
                    "are keys of their own, the most salient of those within a placing window of each other; 0: none"),
          recorded<S>("chord", "time"),
          recorded<S>("snap_window_s", [](const S& s) { return s.snap_window_seconds(); }),
          recorded<S>("families",
                      "gv_max, hold_boundary, pose_dip, limb_stop, contact, apex, speed_peak (in this "
                      "order among equally near ones)"),
          recorded<S>("min_prominence_ln_gv", [](const S& s) { return s.body().min_gv_prominence; }),
          recorded<S>("still_body_sizes_per_s", [](const S& s) { return s.body().still_body_sizes_per_second; }),
          recorded<S>("noise_factor", [](const S& s) { return s.body().noise_factor; }),
          recorded<S>("min_apex_bh", [](const S& s) { return s.body().min_apex_bh; }),
          recorded<S>("contact_height_bh", [](const S& s) { return s.body().contact_height_bh; }),
          recorded<S>("contact_speed_bh_per_s", [](const S& s) { return s.body().contact_speed_bh; }),
          recorded<S>("pose_distance", "RMS distance of the 16 body points"),
      },
      [](const S& s) -> std::unique_ptr<KeyposeMethod> { return std::make_unique<EventsMethod>(s); },
      [](const std::string& method, const S&, const MethodParameters& given) -> Status {
        if (given.contains("count") && given.contains("error")) {
          return usage_error(method + ": count and error both given",
                             "give one: the number of keys, or the error that decides it");
        }
        return {};
      }};
  return table;
}

bool is_stop_family(EventFamily f) {
  return f == EventFamily::gv_max || f == EventFamily::hold_boundary || f == EventFamily::pose_dip ||
         f == EventFamily::limb_stop;
}

std::size_t gap(std::size_t a, std::size_t b) { return a > b ? a - b : b - a; }

/// The event a rough key at `index` goes onto, or nullptr. `events` are in index order.
const BodyEvent* placing(const std::vector<const BodyEvent*>& events, std::size_t index, std::size_t window,
                         EventSnap snap) {
  const BodyEvent* best = nullptr;
  const auto from = std::lower_bound(events.begin(), events.end(), index > window ? index - window : 0,
                                     [](const BodyEvent* e, std::size_t i) { return e->index < i; });
  for (auto it = from; it != events.end() && (*it)->index <= index + window; ++it) {
    const BodyEvent* e = *it;
    if (!best) {
      best = e;
      continue;
    }
    const bool nearer = gap(e->index, index) < gap(best->index, index);
    const bool as_near = gap(e->index, index) == gap(best->index, index);
    if (snap == EventSnap::nearest) {
      if (nearer || (as_near && e->family < best->family)) best = e;
    } else if (snap == EventSnap::stops_first) {
      const bool e_stop = is_stop_family(e->family), best_stop = is_stop_family(best->family);
      if ((e_stop && !best_stop) || (e_stop == best_stop && (nearer || (as_near && e->family < best->family))))
        best = e;
    } else if (e->salience > best->salience || (e->salience == best->salience && nearer)) {
      best = e;
    }
  }
  return best;
}

struct Key {
  std::size_t index = 0;
  std::size_t split_index = 0;
  std::size_t rank = 0;  ///< Split order; hold edges come first.
  const BodyEvent* event = nullptr;
  std::size_t merged = 1;
  std::optional<std::pair<std::size_t, std::size_t>> hold;
};

}  // namespace

const MethodDeclaration& EventsMethod::declaration() { return table(); }
std::string EventsMethod::name() const { return table().name(); }
nlohmann::ordered_json EventsMethod::settings() const { return table().record(settings_); }

std::string EventsMethod::label() const {
  return settings_.count ? "Events " + std::to_string(*settings_.count) : std::string("Events (whole body)");
}

std::string EventsMethod::description() const {
  const std::string split = settings_.count
                                ? "at most " + std::to_string(*settings_.count) + " keys"
                                : "error split at " + short_number(settings_.error_fraction) + " x pose spread";
  return "Events: " + split + " (time chord), placed within " + short_number(settings_.snap_window_seconds(), 3) +
         " s on the " +
         (settings_.snap == EventSnap::nearest       ? "nearest"
          : settings_.snap == EventSnap::stops_first ? "nearest (stops first)"
                                                     : "most salient") +
         " extreme, contact, breakdown or hold of the whole body" +
         (settings_.holds == HoldKeys::edges
              ? "; the edges of holds of " + short_number(settings_.edge_hold_seconds) + " s or more are keys"
              : "; a hold is one keypose") +
         (settings_.strong_salience_bh > 0
              ? "; the whole body's rises and falls of " + short_number(settings_.strong_salience_bh) +
                    " body heights or more are keys"
              : std::string());
}

Result<std::vector<Keypose>> EventsMethod::extract(const MotionAnalysis& analysis, const MethodRequest&) const {
  Result<PoseTrajectory> trajectory = pose_trajectory(analysis, name());
  if (!trajectory) return std::move(trajectory).error();
  const PoseTrajectory& t = *trajectory;
  Result<BodyEvents> found = body_events(analysis, t, settings_.body());
  if (!found) return std::move(found).error();
  const BodyEvents& body = *found;
  std::vector<const BodyEvent*> targets;
  for (const BodyEvent& e : body.events) {
    if (settings_.events == EventChoice::all || is_stop_family(e.family)) targets.push_back(&e);
  }
  const double ft = analysis.header.frame_time;
  const auto window = frames_in(settings_.snap_window_seconds(), ft);

  std::vector<Key> keys;
  if (settings_.holds == HoldKeys::edges) {
    std::vector<const BodyEvent*> edges;
    for (const BodyEvent& e : body.events) {
      if (e.family != EventFamily::hold_boundary) continue;
      const auto hold = body.stops.hold_of(e.index);
      if (hold && static_cast<double>(hold->second - hold->first + 1) * ft >= settings_.edge_hold_seconds)
        edges.push_back(&e);
    }
    if (settings_.count && edges.size() > *settings_.count) {
      std::stable_sort(edges.begin(), edges.end(),
                       [](const BodyEvent* a, const BodyEvent* b) { return a->salience > b->salience; });
      edges.resize(*settings_.count);
    }
    for (const BodyEvent* e : edges) keys.push_back({e->index, e->index, 0, e, 1, body.stops.hold_of(e->index)});
  }
  if (settings_.strong_salience_bh > 0) {
    // The whole body's rises and falls large enough to be keys whatever the split finds (a
    // jump's top): the most salient first, none within a placing window of a stronger one.
    std::vector<const BodyEvent*> strong;
    for (const BodyEvent* e : targets) {
      if (e->whole_body && e->salience >= settings_.strong_salience_bh) strong.push_back(e);
    }
    std::stable_sort(strong.begin(), strong.end(),
                     [](const BodyEvent* a, const BodyEvent* b) { return a->salience > b->salience; });
    std::vector<const BodyEvent*> chosen;
    for (const BodyEvent* e : strong) {
      if (settings_.count && keys.size() + chosen.size() >= *settings_.count) break;
      const bool near_stronger = std::any_of(chosen.begin(), chosen.end(),
                                             [&](const BodyEvent* c) { return gap(c->index, e->index) <= window; });
      if (!near_stronger) chosen.push_back(e);
    }
    for (const BodyEvent* e : chosen) keys.push_back({e->index, e->index, 0, e, 1, body.stops.hold_of(e->index)});
  }
  std::optional<std::size_t> splits = settings_.count;
  if (splits) *splits -= keys.size();
  if (!splits || *splits > 0) {
    const double epsilon = settings_.count ? 0.0 : settings_.error_fraction * pose_spread(t);
    for (const ErrorSplit& split : split_by_error(t, epsilon, splits, ChordDistance::time)) {
      Key k{split.index, split.index, split.rank + 1, placing(targets, split.index, window, settings_.snap), 1, {}};
      if (k.event) k.index = k.event->index;
      k.hold = body.stops.hold_of(k.index);
      keys.push_back(k);
    }
  }
  std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.index < b.index; });

  // A key inside a hold goes to the edge of it that is a key and nearer (holds=edges), or the
  // keys of one hold are one (holds=one); keys on one frame are one. The earliest split stands.
  if (settings_.holds == HoldKeys::edges) {
    for (Key& k : keys) {
      if (!k.hold || (k.event && k.event->family == EventFamily::hold_boundary)) continue;
      const Key* nearest = nullptr;
      for (const Key& e : keys) {
        const bool edge = e.rank == 0 && e.event && e.event->family == EventFamily::hold_boundary;
        if (edge && e.hold == k.hold && (!nearest || gap(e.index, k.index) < gap(nearest->index, k.index)))
          nearest = &e;
      }
      if (nearest) k.index = nearest->index, k.event = nearest->event;
    }
    std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.index < b.index; });
  }
  std::vector<Key> kept;
  for (const Key& k : keys) {
    if (!kept.empty()) {
      Key& last = kept.back();
      const bool same =
          last.index == k.index || (settings_.holds == HoldKeys::one && last.hold && k.hold && *last.hold == *k.hold);
      if (same) {
        const std::size_t merged = last.merged + 1;
        if (k.rank < last.rank) last = k;
        last.merged = merged;
        continue;
      }
    }
    kept.push_back(k);
  }

  const std::size_t first = t.first_frame;
  std::vector<Keypose> out;
  for (const Key& k : kept) {
    Keypose p = plain_keypose(analysis, first + k.index);
    p.reason.event = k.event ? k.event->name : "error_split";
    p.reason.kind = k.event ? k.event->type : KeyType::breakdown;
    if (k.event && k.event->family == EventFamily::gv_max) {
      p.kind = KeyposeKind::maximum;
      p.prominence = k.event->gv_prominence;
    }
    if (k.index != k.split_index) p.reason.from_frame = first + k.split_index;
    if (k.hold) {
      p.reason.hold_first = first + k.hold->first;
      p.reason.hold_last = first + k.hold->second;
    }
    p.reason.merged = k.merged;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace keypose

#include "keypose/evaluation/labelling_rules.hpp"

#include <algorithm>
#include <limits>

#include "keypose/evaluation/kinematic_signals.hpp"

namespace keypose {

namespace {

const char* const heel_strike_rule =
    "heel strikes after Zeni et al. 2008: for each foot, local maxima of the ankle's (heel proxy) position "
    "relative to the pelvis along the direction of progression (the pelvis's horizontal displacement over the "
    "trial), on positions smoothed by a Gaussian of sigma 0.02 s; a maximum counts when the foot is ahead of "
    "the pelvis by at least half that foot's largest forward offset in the trial, and at least 0.3 s after the "
    "previous strike of the same foot; maxima at the first or last frame do not count";

}  // namespace

const std::vector<LabellingRule>& labelling_rules() {
  static const std::vector<LabellingRule> rules = {
      {"walk", "walk", true, "moment of heel strike (Table 2, after Perry & Burnfield)", heel_strike_rule,
       label_heel_strikes},
      {"run", "run", true, "moment of heel strike (Table 2, after Perry & Burnfield)", heel_strike_rule,
       label_heel_strikes},
      {"charleston", "charleston", true,
       "foot-up pose, foot-forward pose (including crossed), foot-backward pose and kick (Table 2)",
       "the four poses of Table 2 from each ankle's path (positions smoothed by a Gaussian of sigma 0.02 s), "
       "with a topographic prominence of at least 0.05 body heights (bh) each: foot forward = a local maximum of the "
       "ankle's distance ahead of the pelvis along the facing direction ((left hip - right hip) x up) at least "
       "0.05 bh ahead ('crossed' when the ankle is across the pelvis's midline, 'kick' when the ankle is at least "
       "0.1 bh above its floor level (its 5th percentile height) with the knee straighter than 140 degrees); foot "
       "backward = a local maximum of the distance behind, at least 0.05 bh behind; foot up = a local maximum of the "
       "ankle's height that is not within 0.15 s of a reach of the same foot (the reach names that pose). Events of "
       "the two feet within 0.15 s of each other are one pose, at and named by the farthest reach",
       label_charleston},
      {"soccer-kick", "soccer kick", false, "upright posture, steps for kick, kick and follow-through (Table 2)",
       "kick: the frame of the highest ankle speed of the trial (the kicking foot; ball contact is near the "
       "foot's peak speed); steps: every foot contact before the kick, a contact being the first frame at which "
       "an ankle that moved faster than 0.6 bh/s is back below 0.15 bh/s, and that has travelled at least 0.25 bh horizontally since it was last below 0.15 bh/s (shuffles and weight shifts are no steps; the kicking foot's own swing is the kick); "
       "upright: the last frame before the first step's lift at which every body point moves slower than "
       "0.2 bh/s and the trunk is within 15 degrees of vertical (if no frame is that still, the upright frame whose "
       "fastest body point is slowest); follow-through: the "
       "kicking ankle's highest point between the kick and that foot's next contact",
       label_soccer_kick},
      {"baseball-pitch", "baseball pitch", false,
       "upright posture, completion of leg flexion, leg extended, stride leg planted and follow-through (Table 2)",
       "one pitch per release, a release being a peak of the throwing wrist's speed (the wrist with the highest "
       "peak) of at least 0.6 of the trial's highest, 2 s or more from another; per pitch: completion of leg "
       "flexion = the highest point of a knee in the 1.5 s before the release (that leg is the stride leg); stride "
       "leg planted = the first frame after it at which the stride ankle is slower than 0.15 bh/s; leg extended = "
       "the last frame between flexion and plant at which the stride knee is within 3 degrees of its straightest there; follow-through = the lowest point of "
       "the throwing wrist in the 1 s after the release; upright = among the frames after the previous pitch and "
       "before the leg flexion at which every body point is slower than 0.2 bh/s (or, if none is, the slowest) and the trunk within 15 "
       "degrees of vertical, the last whose stance (horizontal distance of the ankles) is within 0.02 bh of the narrowest (the "
       "feet-together set position, not a pause after a rocker step; the first frame after the previous pitch if none)",
       label_baseball_pitch},
  };
  return rules;
}

const LabellingRule* find_labelling_rule(const std::string& name) {
  for (const LabellingRule& r : labelling_rules()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::vector<std::size_t> upright_frames(const LabellingMotion& motion, const std::vector<double>& point_speed,
                                        std::size_t from, std::size_t before) {
  std::vector<std::size_t> upright, still;
  double slowest = std::numeric_limits<double>::infinity();
  // Smoothing mirrors the signal at the clip's ends, which fakes a standstill there: frames
  // within 3 sigma of either end are left out.
  const auto margin = static_cast<std::size_t>(3 * labelling_smoothing_seconds / motion.frame_time());
  for (std::size_t f = from; f < before; ++f) {
    const bool near_end = f < motion.first_frame + margin || f + margin >= motion.frame_count;
    if (trunk_tilt_degrees(motion, f) > upright_tilt_degrees) continue;
    if (near_end) continue;
    upright.push_back(f);
    slowest = std::min(slowest, point_speed[f]);
    if (point_speed[f] < still_speed_bh * motion.body_height) still.push_back(f);
  }
  if (!still.empty()) return still;
  std::vector<std::size_t> out;
  for (std::size_t f : upright) {
    if (point_speed[f] == slowest) out.push_back(f);
  }
  return out;
}

}  // namespace keypose

#include "experiments/solver_keys.h"

#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "core/text_parse.h"

namespace silmocap {
namespace {

constexpr std::string_view kPrefix = "solver.";

// Scalar parsers (core/text_parse.h): return an empty string on success, else what was expected.
std::string ParseInt(const std::string& text, int* out) {
  return ParseInteger(text, out) ? "" : "not an integer";
}

std::string ParseDouble(const std::string& text, double* out) {
  return ParseFiniteDouble(text, out) ? "" : "not a finite number";
}

std::string ParseBool(const std::string& text, bool* out) {
  return ParseBoolean(text, out) ? "" : "not a boolean (true | false)";
}

// Shortest text that reads back to the same double.
std::string DoubleText(double v) { return fmt::format("{}", v); }

struct Key {
  std::string name;  // without the "solver." prefix
  // Parses and stores; returns "" or what was wrong with the text.
  std::function<std::string(SolverOptions*, const std::string&)> set;
  std::function<std::string(const SolverOptions&)> get;
};

template <typename Member>
Key IntKey(std::string name, Member member) {
  return {std::move(name),
          [member](SolverOptions* o, const std::string& t) { return ParseInt(t, &member(*o)); },
          [member](const SolverOptions& o) {
            return fmt::format("{}", member(const_cast<SolverOptions&>(o)));
          }};
}
template <typename Member>
Key DoubleKey(std::string name, Member member) {
  return {std::move(name),
          [member](SolverOptions* o, const std::string& t) { return ParseDouble(t, &member(*o)); },
          [member](const SolverOptions& o) {
            return DoubleText(member(const_cast<SolverOptions&>(o)));
          }};
}
template <typename Member>
Key BoolKey(std::string name, Member member) {
  return {std::move(name),
          [member](SolverOptions* o, const std::string& t) { return ParseBool(t, &member(*o)); },
          [member](const SolverOptions& o) {
            return std::string(member(const_cast<SolverOptions&>(o)) ? "true" : "false");
          }};
}

#define SILMOCAP_FIELD(path) \
  [](SolverOptions & o) -> auto& { return o.path; }

const std::vector<Key>& Keys() {
  static const std::vector<Key> keys = [] {
    std::vector<Key> k;
    k.push_back({"background.method",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   StatusOr<BackgroundMethod> m = ParseBackgroundMethod(t);
                   if (!m.ok()) return "not a background method (collins | median | mog2 | knn)";
                   o->background.method = *m;
                   return "";
                 },
                 [](const SolverOptions& o) {
                   return std::string(BackgroundMethodName(o.background.method));
                 }});
    k.push_back(IntKey("background.warmup_frames", SILMOCAP_FIELD(background.warmup_frames)));
    k.push_back(
        DoubleKey("background.adaptation_rate", SILMOCAP_FIELD(background.adaptation_rate)));
    k.push_back(
        DoubleKey("background.motion_threshold", SILMOCAP_FIELD(background.motion_threshold)));
    k.push_back(IntKey("background.update_guard_px", SILMOCAP_FIELD(background.update_guard_px)));
    k.push_back(DoubleKey("background.stale_foreground_rate",
                          SILMOCAP_FIELD(background.stale_foreground_rate)));
    k.push_back(BoolKey("background.warmup_spread", SILMOCAP_FIELD(background.warmup_spread)));
    k.push_back(
        BoolKey("background.suppress_shadows", SILMOCAP_FIELD(background.suppress_shadows)));
    k.push_back(DoubleKey("background.shadow_min_brightness",
                          SILMOCAP_FIELD(background.shadow_min_brightness)));
    k.push_back(DoubleKey("background.shadow_max_brightness",
                          SILMOCAP_FIELD(background.shadow_max_brightness)));
    k.push_back(DoubleKey("background.shadow_max_chroma_distance",
                          SILMOCAP_FIELD(background.shadow_max_chroma_distance)));
    k.push_back(
        DoubleKey("background.mog2_var_threshold", SILMOCAP_FIELD(background.mog2_var_threshold)));
    k.push_back(DoubleKey("background.knn_dist2_threshold",
                          SILMOCAP_FIELD(background.knn_dist2_threshold)));
    k.push_back(DoubleKey("silhouette.threshold", SILMOCAP_FIELD(silhouette.threshold)));
    k.push_back(IntKey("silhouette.morph_radius_px", SILMOCAP_FIELD(silhouette.morph_radius_px)));
    k.push_back(BoolKey("silhouette.fill_holes", SILMOCAP_FIELD(silhouette.fill_holes)));
    k.push_back(
        DoubleKey("silhouette.min_area_fraction", SILMOCAP_FIELD(silhouette.min_area_fraction)));
    k.push_back(BoolKey("silhouette.track_previous", SILMOCAP_FIELD(silhouette.track_previous)));
    k.push_back(IntKey("fit2d.normalized_height_px", SILMOCAP_FIELD(fit2d.normalized_height_px)));
    k.push_back(IntKey("fit2d.angle_divisions", SILMOCAP_FIELD(fit2d.angle_divisions)));
    k.push_back(DoubleKey("fit2d.min_step_angle_deg", SILMOCAP_FIELD(fit2d.min_step_angle_deg)));
    k.push_back(
        IntKey("fit2d.foreshortening_divisions", SILMOCAP_FIELD(fit2d.foreshortening_divisions)));
    k.push_back(DoubleKey("fit2d.min_step_ratio", SILMOCAP_FIELD(fit2d.min_step_ratio)));
    k.push_back(IntKey("fit2d.min_corner_distance", SILMOCAP_FIELD(fit2d.min_corner_distance)));
    k.push_back(DoubleKey("fit2d.min_corner_angle_diff_deg",
                          SILMOCAP_FIELD(fit2d.min_corner_angle_diff_deg)));
    k.push_back(DoubleKey("fit2d.limits.neck_min_deg", SILMOCAP_FIELD(fit2d.limits.neck_min_deg)));
    k.push_back(DoubleKey("fit2d.limits.neck_max_deg", SILMOCAP_FIELD(fit2d.limits.neck_max_deg)));
    k.push_back(
        DoubleKey("fit2d.limits.waist_min_deg", SILMOCAP_FIELD(fit2d.limits.waist_min_deg)));
    k.push_back(
        DoubleKey("fit2d.limits.waist_max_deg", SILMOCAP_FIELD(fit2d.limits.waist_max_deg)));
    k.push_back(DoubleKey("fit2d.limits.hip_min_deg", SILMOCAP_FIELD(fit2d.limits.hip_min_deg)));
    k.push_back(DoubleKey("fit2d.limits.hip_max_deg", SILMOCAP_FIELD(fit2d.limits.hip_max_deg)));
    k.push_back(DoubleKey("fit2d.torso_depth_ratio", SILMOCAP_FIELD(fit2d.torso_depth_ratio)));
    k.push_back(BoolKey("fit2d.use_bitpacked", SILMOCAP_FIELD(fit2d.use_bitpacked)));
    k.push_back(IntKey("fit2d.min_arm_curve_rows", SILMOCAP_FIELD(fit2d.min_arm_curve_rows)));
    k.push_back(
        DoubleKey("fit2d.max_merged_leg_fraction", SILMOCAP_FIELD(fit2d.max_merged_leg_fraction)));
    k.push_back(IntKey("fit2d.refine_passes", SILMOCAP_FIELD(fit2d.refine_passes)));
    k.push_back(DoubleKey("fit2d.refine_step_deg", SILMOCAP_FIELD(fit2d.refine_step_deg)));
    k.push_back(
        DoubleKey("fit2d.refine_translation_px", SILMOCAP_FIELD(fit2d.refine_translation_px)));
    k.push_back(BoolKey("fit2d.orientation_prior", SILMOCAP_FIELD(fit2d.orientation_prior)));
    k.push_back(
        BoolKey("fit2d.torso_width_from_rows", SILMOCAP_FIELD(fit2d.torso_width_from_rows)));
    // The lift's body is Table 1 scaled to a height (the paper assumes Table 1's proportions).
    k.push_back({"lift3d.body_height_m",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   double h = 0.0;
                   std::string e = ParseDouble(t, &h);
                   if (!e.empty()) return e;
                   if (!(h > 0.0)) return "must be > 0";
                   o->lift3d.body = Table1Body(h, o->lift3d.body.torso_depth_ratio);
                   return "";
                 },
                 [](const SolverOptions& o) { return DoubleText(o.lift3d.body.Height()); }});
    k.push_back(
        DoubleKey("lift3d.torso_depth_ratio", SILMOCAP_FIELD(lift3d.body.torso_depth_ratio)));
    k.push_back(DoubleKey("lift3d.in_plane_ratio", SILMOCAP_FIELD(lift3d.in_plane_ratio)));
    k.push_back({"lift3d.scale_source",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   StatusOr<ScaleSource> s = ParseScaleSource(t);
                   if (!s.ok()) return "not a scale source (observed_height | taylor_minimum)";
                   o->lift3d.scale_source = *s;
                   return "";
                 },
                 [](const SolverOptions& o) {
                   return std::string(ScaleSourceName(o.lift3d.scale_source));
                 }});
    k.push_back({"keyframes",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   StatusOr<KeyframeOptions> s = ParseKeyframeSpec(t);
                   if (!s.ok()) return s.status().message();
                   o->keyframes = *s;
                   return "";
                 },
                 [](const SolverOptions& o) { return KeyframeSpecString(o.keyframes); }});
    k.push_back({"interpolation",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   StatusOr<InterpolationMode> m = ParseInterpolationMode(t);
                   if (!m.ok()) return "not an interpolation mode (linear | slerp)";
                   o->interpolation = *m;
                   return "";
                 },
                 [](const SolverOptions& o) {
                   return std::string(InterpolationModeName(o.interpolation));
                 }});
    k.push_back(
        DoubleKey("tracking.max_jump_fraction", SILMOCAP_FIELD(tracking.max_jump_fraction)));
    k.push_back(IntKey("tracking.max_missed_frames", SILMOCAP_FIELD(tracking.max_missed_frames)));
    k.push_back(IntKey("tracking.ghost_frames", SILMOCAP_FIELD(tracking.ghost_frames)));
    k.push_back(DoubleKey("tracking.static_motion_fraction",
                          SILMOCAP_FIELD(tracking.static_motion_fraction)));
    k.push_back({"performer",
                 [](SolverOptions* o, const std::string& t) -> std::string {
                   const Status s = ParsePerformerSpec(t, &o->performer);
                   return s.ok() ? "" : s.message();
                 },
                 [](const SolverOptions& o) { return PerformerSpecString(o.performer); }});
    k.push_back(IntKey("performer.min_track_frames", SILMOCAP_FIELD(performer.min_track_frames)));
    k.push_back(
        DoubleKey("performer.min_upright_ratio", SILMOCAP_FIELD(performer.min_upright_ratio)));
    k.push_back(
        DoubleKey("performer.min_travel_heights", SILMOCAP_FIELD(performer.min_travel_heights)));
    k.push_back(BoolKey("performer.skip_merged", SILMOCAP_FIELD(performer.skip_merged)));
    return k;
  }();
  return keys;
}

#undef SILMOCAP_FIELD

}  // namespace

Status SetSolverOption(SolverOptions* options, const std::string& key, const std::string& value) {
  const std::string name = key.rfind(kPrefix, 0) == 0 ? key.substr(kPrefix.size()) : key;
  for (const Key& k : Keys()) {
    if (k.name != name) continue;
    SolverOptions candidate = *options;
    const std::string error = k.set(&candidate, value);
    if (!error.empty()) return InvalidArgument("solver.{} = '{}': {}", name, value, error);
    SILMOCAP_RETURN_IF_ERROR(candidate.Validate());
    *options = candidate;
    return Status::Ok();
  }
  return InvalidArgument("unknown key 'solver.{}'", name);
}

std::vector<std::pair<std::string, std::string>> ListSolverOptions(const SolverOptions& options) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Key& k : Keys()) out.emplace_back(std::string(kPrefix) + k.name, k.get(options));
  return out;
}

}  // namespace silmocap

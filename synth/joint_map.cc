#include "synth/joint_map.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <yaml-cpp/yaml.h>

#include "core/file_io.h"
#include "core/yaml_checks.h"
#include "synth/joint_namings.h"

namespace silmocap {
namespace {

constexpr std::string_view kEndSuffix = "/end";

std::string JointNameList() {
  std::string s;
  for (int i = 0; i < kNumJoints; ++i) {
    if (i > 0) s += ", ";
    s += JointName(JointAt(i));
  }
  return s;
}

// "mobu (MotionBuilder/HumanIK ...), 12 of 14 joints; no match for left_elbow (no joint
// 'LeftForeArm'; closest in the clip: 'LeftFore_Arm2', 'LeftArm', 'LeftHand'), ..."
std::string DescribeMismatch(const NamingMatch& m, const BvhClip& clip) {
  constexpr int kClosest = 3;
  std::string s = fmt::format("{} ({}), {} of {} joints matched",
                              m.naming->name,
                              m.naming->description,
                              m.matched,
                              kNumClickedJoints);
  if (!m.prefix.empty()) s += fmt::format(" (prefix '{}' ignored)", m.prefix);
  s += "; no match for ";
  bool first = true;
  for (int i = 0; i < kNumClickedJoints; ++i) {
    if (m.problem[i].empty()) continue;
    std::string closest;
    for (const std::string& name : ClosestJointNames(clip, m.naming->candidates[i], kClosest)) {
      closest += fmt::format("{}'{}'", closest.empty() ? "" : ", ", name);
    }
    s += fmt::format("{}{} ({}; closest in the clip: {})",
                     first ? "" : ", ",
                     JointName(JointAt(i)),
                     m.problem[i],
                     closest);
    first = false;
  }
  return s;
}

// The map of a complete naming match, with the line that tells the user what was chosen.
JointMap BoundMap(const NamingMatch& m, const std::string& clip_name, const std::string& spec) {
  JointMap map;
  map.name = m.naming->name;
  map.source = m.source;
  map.selection = fmt::format("{}: joint map {}{} ({})",
                              clip_name,
                              spec == map.name ? "" : spec + " -> ",
                              map.name,
                              m.naming->description);
  if (!m.prefix.empty()) map.selection += fmt::format(", prefix '{}' ignored", m.prefix);
  map.selection += ":";
  for (int i = 0; i < kNumClickedJoints; ++i) {
    map.selection += fmt::format(" {}={}", JointName(JointAt(i)), m.source[i]);
  }
  return map;
}

}  // namespace

StatusOr<JointMap> BuiltinJointMap(std::string_view name) {
  const JointNaming* naming = FindNaming(name);
  if (naming == nullptr) {
    return InvalidArgument(
        "unknown built-in joint map '{}': expected one of {}", name, NamingNames());
  }
  JointMap m;
  m.name = naming->name;
  for (int i = 0; i < kNumClickedJoints; ++i) m.source[i] = naming->candidates[i].front();
  return m;
}

StatusOr<JointMap> ParseJointMap(const std::string& text, const std::string& filename) {
  YAML::Node root;
  SILMOCAP_RETURN_IF_ERROR(LoadYamlChecked(text, filename, &root));
  if (!root.IsMap()) {
    return DataLoss("{}:{}: expected a mapping 'model_joint: source_joint', found {}",
                    filename,
                    root.Mark().line + 1,
                    root.IsNull() ? "an empty document" : "no mapping");
  }
  JointMap map;
  map.name = filename;
  std::array<bool, kNumJoints> seen{};
  for (const auto& kv : root) {
    const int line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar())
      return DataLoss("{}:{}: expected a model joint name as key", filename, line);
    const std::string key = kv.first.Scalar();
    const std::optional<Joint> joint = JointFromName(key);
    if (!joint) {
      return DataLoss("{}:{}: unknown model joint '{}' (expected one of {})",
                      filename,
                      line,
                      key,
                      JointNameList());
    }
    if (seen[Index(*joint)]) return DataLoss("{}:{}: '{}' mapped twice", filename, line, key);
    if (!kv.second.IsScalar() || kv.second.Scalar().empty()) {
      return DataLoss("{}:{}: {}: expected a source joint name",
                      filename,
                      kv.second.Mark().line >= 0 ? kv.second.Mark().line + 1 : line,
                      key);
    }
    seen[Index(*joint)] = true;
    map.source[Index(*joint)] = kv.second.Scalar();
    map.line[Index(*joint)] = line;
  }
  for (int i = 0; i < kNumClickedJoints; ++i) {
    if (!seen[i]) {
      return DataLoss("{}: missing key '{}' (every joint but pelvis must be mapped)",
                      filename,
                      JointName(JointAt(i)));
    }
  }
  return map;
}

StatusOr<JointMap> LoadJointMapFile(const std::string& path) {
  StatusOr<std::string> text = ReadFileToString(path);
  if (!text.ok()) {
    if (text.status().code() == StatusCode::kNotFound) {
      return NotFound(
          "joint map '{}': cannot open file (built-in maps: auto, {})", path, NamingNames());
    }
    return text.status();
  }
  return ParseJointMap(*text, path);
}

StatusOr<ResolvedJointMap> ResolveJointMap(const JointMap& map,
                                           const BvhClip& clip,
                                           const std::string& clip_name) {
  ResolvedJointMap r;
  for (int i = 0; i < kNumJoints; ++i) {
    std::string name = map.source[i];
    r.joint[i] = -1;
    if (name.empty()) {
      if (JointAt(i) == Joint::kPelvis) continue;
      return Internal("joint map '{}' has no entry for {}", map.name, JointName(JointAt(i)));
    }
    const bool end =
        name.size() > kEndSuffix.size() &&
        name.compare(name.size() - kEndSuffix.size(), kEndSuffix.size(), kEndSuffix) == 0;
    if (end) name.resize(name.size() - kEndSuffix.size());
    const std::string where = map.line[i] > 0 ? fmt::format("{}:{}", map.name, map.line[i])
                                              : fmt::format("joint map '{}'", map.name);
    const std::optional<int> j = clip.FindJoint(name);
    if (!j) {
      return NotFound("{}: {}: source joint '{}' not found in {}",
                      where,
                      JointName(JointAt(i)),
                      name,
                      clip_name);
    }
    if (end && !clip.joints[*j].has_end_site) {
      return NotFound("{}: {}: source joint '{}' has no End Site in {}",
                      where,
                      JointName(JointAt(i)),
                      name,
                      clip_name);
    }
    r.joint[i] = *j;
    r.end_site[i] = end;
  }
  return r;
}

StatusOr<JointMap> SelectJointMap(const std::string& spec,
                                  const BvhClip& clip,
                                  const std::string& clip_name) {
  if (spec == "auto") {
    std::vector<NamingMatch> matches;
    for (const JointNaming& naming : BuiltinNamings()) matches.push_back(MatchNaming(naming, clip));
    for (const NamingMatch& m : matches) {
      if (!m.complete()) continue;
      // A second naming that also fits but binds other joints is worth a word: the user may
      // want it instead.
      std::string others;
      for (const NamingMatch& o : matches) {
        if (&o != &m && o.complete() && o.source != m.source) others += " " + o.naming->name;
      }
      JointMap map = BoundMap(m, clip_name, "auto");
      if (!others.empty()) {
        map.selection += fmt::format(" (also fits:{}; pass it as the joint map to use it)", others);
      }
      return map;
    }
    const auto best = std::max_element(
        matches.begin(), matches.end(), [](const NamingMatch& a, const NamingMatch& b) {
          return a.matched < b.matched;  // max_element keeps the first of equals
        });
    return NotFound(
        "{}: joint map 'auto': no built-in naming fits this skeleton (tried {}); closest is {}; "
        "give a mapping file (format in synth/joint_map.h, templates in data/mocap/maps/)",
        clip_name,
        NamingNames(),
        DescribeMismatch(*best, clip));
  }
  if (const JointNaming* naming = FindNaming(spec)) {
    const NamingMatch m = MatchNaming(*naming, clip);
    if (!m.complete()) {
      return NotFound("{}: joint map '{}' does not fit this skeleton: {}",
                      clip_name,
                      spec,
                      DescribeMismatch(m, clip));
    }
    return BoundMap(m, clip_name, spec);
  }
  if (spec.empty())
    return InvalidArgument("joint map '': expected auto, {} or a file", NamingNames());
  return LoadJointMapFile(spec);
}

std::array<glm::dvec3, kNumJoints> MappedJointPositions(const BvhGlobalPose& pose,
                                                        const ResolvedJointMap& map) {
  std::array<glm::dvec3, kNumJoints> p{};
  for (int i = 0; i < kNumJoints; ++i) {
    if (map.joint[i] < 0) continue;
    p[i] = map.end_site[i] ? pose.end_site[map.joint[i]] : pose.position[map.joint[i]];
  }
  if (map.joint[Index(Joint::kPelvis)] < 0) {
    p[Index(Joint::kPelvis)] = 0.5 * (p[Index(Joint::kLeftHip)] + p[Index(Joint::kRightHip)]);
  }
  return p;
}

double SourceTorsoAndLegLength(const BvhClip& clip, const ResolvedJointMap& map) {
  const auto p = MappedJointPositions(BvhForwardKinematics(clip, BvhRestPose(clip)), map);
  auto d = [&](Joint a, Joint b) { return glm::length(p[Index(a)] - p[Index(b)]); };
  const double left_leg =
      d(Joint::kLeftHip, Joint::kLeftKnee) + d(Joint::kLeftKnee, Joint::kLeftAnkle);
  const double right_leg =
      d(Joint::kRightHip, Joint::kRightKnee) + d(Joint::kRightKnee, Joint::kRightAnkle);
  return d(Joint::kPelvis, Joint::kNeck) + 0.5 * (left_leg + right_leg);
}

StatusOr<SkeletonPose> RetargetJoints(const std::array<glm::dvec3, kNumJoints>& p,
                                      double scale,
                                      const std::string& where) {
  SkeletonPose pose;
  for (int s = 0; s < kNumSegments; ++s) {
    const Segment seg = SegmentAt(s);
    const glm::dvec3 d = p[Index(DistalJoint(seg))] - p[Index(ProximalJoint(seg))];
    const double len = glm::length(d);
    if (!(len > 1e-9) || !std::isfinite(len)) {
      return DataLoss("{}: segment {}: source joints for {} and {} coincide",
                      where,
                      SegmentName(seg),
                      JointName(ProximalJoint(seg)),
                      JointName(DistalJoint(seg)));
    }
    pose.direction[s] = d / len;
  }
  // torso_left: the hips' and the shoulders' right->left unit vectors, averaged (either alone is
  // noisy: hips swing in walking, shoulders shrug), then made perpendicular to the torso axis as
  // the model requires (core/pose.h).
  const glm::dvec3 up = pose.direction[Index(Segment::kTorso)];
  glm::dvec3 left(0.0);
  for (auto [l, r] : {std::pair{Joint::kLeftHip, Joint::kRightHip},
                      std::pair{Joint::kLeftShoulder, Joint::kRightShoulder}}) {
    const glm::dvec3 v = p[Index(l)] - p[Index(r)];
    if (glm::length(v) > 1e-9) left += glm::normalize(v);
  }
  left -= glm::dot(left, up) * up;
  if (!(glm::length(left) > 1e-9)) {
    return DataLoss("{}: the hips and shoulders give no left direction across the torso", where);
  }
  pose.torso_left = glm::normalize(left);
  pose.pelvis = p[Index(Joint::kPelvis)] * scale;
  return pose;
}

}  // namespace silmocap

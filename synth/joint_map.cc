#include "synth/joint_map.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <yaml-cpp/yaml.h>

namespace silmocap {
namespace {

constexpr std::string_view kEndSuffix = "/end";

// Source names per model joint in Joint order: head_top, neck, left/right shoulder, elbow, wrist,
// hip, knee, ankle; the pelvis is left empty (midpoint of the hips).
JointMap MakeMap(std::string name, std::array<std::string, kNumJoints> source) {
  JointMap m;
  m.name = std::move(name);
  m.source = std::move(source);
  return m;
}

JointMap CmuMap() {
  // CMU's lowerneck sits at the base of the neck below the clavicles; Neck is at shoulder height,
  // which is where the model's neck joint (the shoulders' level, core/pose.h) belongs.
  return MakeMap("cmu",
                 {"Head/end",
                  "Neck",
                  "LeftShoulder",
                  "RightShoulder",
                  "LeftElbow",
                  "RightElbow",
                  "LeftWrist",
                  "RightWrist",
                  "LeftHip",
                  "RightHip",
                  "LeftKnee",
                  "RightKnee",
                  "LeftAnkle",
                  "RightAnkle",
                  ""});
}

JointMap SecondLifeMap() {
  // The Second Life skeleton's head joint has only the eyes below it (no End Site on the head),
  // so the head segment runs neck -> head joint: the direction of the upper neck, which the rigid
  // head follows.
  return MakeMap("secondlife",
                 {"head",
                  "neck",
                  "lShldr",
                  "rShldr",
                  "lForeArm",
                  "rForeArm",
                  "lHand",
                  "rHand",
                  "lThigh",
                  "rThigh",
                  "lShin",
                  "rShin",
                  "lFoot",
                  "rFoot",
                  ""});
}

std::string JointNameList() {
  std::string s;
  for (int i = 0; i < kNumJoints; ++i) {
    if (i > 0) s += ", ";
    s += JointName(JointAt(i));
  }
  return s;
}

}  // namespace

StatusOr<JointMap> BuiltinJointMap(std::string_view name) {
  if (name == "cmu") return CmuMap();
  if (name == "secondlife") return SecondLifeMap();
  return InvalidArgument("unknown built-in joint map '{}': expected cmu or secondlife", name);
}

StatusOr<JointMap> ParseJointMap(const std::string& text, const std::string& filename) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return DataLoss("{}:{}: YAML syntax error: {}", filename, e.mark.line + 1, e.msg);
  }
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
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return NotFound("joint map '{}': cannot open file (built-in maps: auto, cmu, secondlife)",
                    path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ParseJointMap(ss.str(), path);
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
    for (const JointMap& m : {CmuMap(), SecondLifeMap()}) {
      if (ResolveJointMap(m, clip, clip_name).ok()) return m;
    }
    return NotFound(
        "{}: joint map 'auto': the skeleton matches neither the cmu nor the secondlife "
        "joint names; give a mapping file (see synth/joint_map.h)",
        clip_name);
  }
  if (spec == "cmu" || spec == "secondlife") return BuiltinJointMap(spec);
  if (spec.empty())
    return InvalidArgument("joint map '': expected auto, cmu, secondlife or a file");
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

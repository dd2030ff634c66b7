#include "synth/joint_namings.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <optional>
#include <utility>

#include <fmt/format.h>

namespace silmocap {
namespace {

constexpr std::string_view kEndSuffix = "/end";

bool IsSeparator(char c) {
  return c == '_' || c == '-' || c == '.' || c == ' ' || c == ':' || c == '|' || c == '\t';
}

// One naming from per-joint templates, "$" standing for the side token (Left / l / L / ...).
struct NamingTemplate {
  const char* name;
  const char* description;
  const char* left;
  const char* right;
  std::vector<std::string> head_top, neck, shoulder, elbow, wrist, hip, knee, ankle;
};

std::vector<std::string> Sided(const std::vector<std::string>& templates, const char* side) {
  std::vector<std::string> out;
  for (std::string t : templates) {
    const size_t at = t.find('$');
    if (at != std::string::npos) t.replace(at, 1, side);
    out.push_back(t);
  }
  return out;
}

JointNaming Expand(const NamingTemplate& t) {
  JointNaming n;
  n.name = t.name;
  n.description = t.description;
  auto set = [&](Joint j, std::vector<std::string> names) {
    n.candidates[Index(j)] = std::move(names);
  };
  set(Joint::kHeadTop, t.head_top);
  set(Joint::kNeck, t.neck);
  set(Joint::kLeftShoulder, Sided(t.shoulder, t.left));
  set(Joint::kRightShoulder, Sided(t.shoulder, t.right));
  set(Joint::kLeftElbow, Sided(t.elbow, t.left));
  set(Joint::kRightElbow, Sided(t.elbow, t.right));
  set(Joint::kLeftWrist, Sided(t.wrist, t.left));
  set(Joint::kRightWrist, Sided(t.wrist, t.right));
  set(Joint::kLeftHip, Sided(t.hip, t.left));
  set(Joint::kRightHip, Sided(t.hip, t.right));
  set(Joint::kLeftKnee, Sided(t.knee, t.left));
  set(Joint::kRightKnee, Sided(t.knee, t.right));
  set(Joint::kLeftAnkle, Sided(t.ankle, t.left));
  set(Joint::kRightAnkle, Sided(t.ankle, t.right));
  return n;
}

std::vector<JointNaming> MakeNamings() {
  // The model's neck joint sits at shoulder height (core/pose.h), so where a skeleton has two
  // neck joints the upper one is preferred (CMU's Neck above lowerneck, HumanIK's Neck1 above
  // Neck). Head top: a head-top joint or the head's End Site; the Second Life head has only the
  // eyes below it, so its head segment runs neck -> head, the direction the rigid head follows.
  const std::vector<NamingTemplate> templates = {
      {"cmu",
       "CMU BVH release (LeftHip, LeftKnee, LeftAnkle, LeftShoulder, LeftElbow, LeftWrist)",
       "Left",
       "Right",
       {"Head/end"},
       {"Neck"},
       {"$Shoulder"},
       {"$Elbow"},
       {"$Wrist"},
       {"$Hip"},
       {"$Knee"},
       {"$Ankle"}},
      {"asf",
       "CMU ASF bone names (lfemur, ltibia, lfoot, lhumerus, lradius, lwrist, upperneck)",
       "l",
       "r",
       {"head/end"},
       {"upperneck", "neck"},
       {"$humerus"},
       {"$radius"},
       {"$wrist"},
       {"$femur"},
       {"$tibia"},
       {"$foot"}},
      {"mobu",
       "MotionBuilder/HumanIK, Mixamo (LeftUpLeg, LeftLeg, LeftFoot, LeftArm, LeftForeArm, "
       "LeftHand)",
       "Left",
       "Right",
       {"HeadTop_End", "Head/end", "Head"},
       {"Neck1", "Neck"},
       {"$Arm"},
       {"$ForeArm"},
       {"$Hand"},
       {"$UpLeg"},
       {"$Leg"},
       {"$Foot"}},
      {"biovision",
       "Biovision (LeftHip, LeftKnee, LeftAnkle, LeftUpArm, LeftLowArm, LeftHand)",
       "Left",
       "Right",
       {"Head/end"},
       {"Neck"},
       {"$UpArm"},
       {"$LowArm"},
       {"$Hand"},
       {"$Hip", "$UpLeg"},
       {"$Knee", "$LowLeg"},
       {"$Ankle", "$Foot"}},
      {"secondlife",
       "Second Life (lThigh, lShin, lFoot, lShldr, lForeArm, lHand)",
       "l",
       "r",
       {"head/end", "head"},
       {"neck"},
       {"$Shldr"},
       {"$ForeArm"},
       {"$Hand"},
       {"$Thigh"},
       {"$Shin"},
       {"$Foot"}},
      {"biped",
       "3ds Max Biped (Bip01 L Thigh, L Calf, L Foot, L UpperArm, L Forearm, L Hand)",
       "L",
       "R",
       {"HeadNub", "Head/end"},
       {"Neck"},
       {"$ UpperArm"},
       {"$ Forearm"},
       {"$ Hand"},
       {"$ Thigh"},
       {"$ Calf"},
       {"$ Foot"}},
      {"unreal",
       "Unreal mannequin (thigh_l, calf_l, foot_l, upperarm_l, lowerarm_l, hand_l)",
       "l",
       "r",
       {"head/end", "head"},
       {"neck_01", "neck"},
       {"upperarm_$"},
       {"lowerarm_$"},
       {"hand_$"},
       {"thigh_$"},
       {"calf_$"},
       {"foot_$"}},
  };
  std::vector<JointNaming> out;
  for (const NamingTemplate& t : templates) out.push_back(Expand(t));
  return out;
}

// Text after the last ':' or '|' (a namespace or DAG path).
std::string_view WithoutNamespace(std::string_view name) {
  const size_t at = name.find_last_of(":|");
  return at == std::string_view::npos ? name : name.substr(at + 1);
}

// The key a clip joint is compared by: namespace and common prefix removed, normalised.
std::string JointKey(std::string_view name, std::string_view prefix) {
  std::string_view s = name;
  if (!prefix.empty() && s.substr(0, prefix.size()) == prefix) {
    s.remove_prefix(prefix.size());
  } else {
    s = WithoutNamespace(s);
  }
  return NormalizeJointName(s);
}

bool IsAncestor(const BvhClip& clip, int ancestor, int joint) {
  for (int j = clip.joints[joint].parent; j >= 0; j = clip.joints[j].parent) {
    if (j == ancestor) return true;
  }
  return false;
}

int Levenshtein(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Splits "NAME/end" into NAME and the End Site flag.
std::string_view BaseName(std::string_view candidate, bool* end_site) {
  *end_site = candidate.size() > kEndSuffix.size() &&
              candidate.substr(candidate.size() - kEndSuffix.size()) == kEndSuffix;
  return *end_site ? candidate.substr(0, candidate.size() - kEndSuffix.size()) : candidate;
}

// The clip joint for one candidate name, or why there is none.
struct CandidateResult {
  int joint = -1;
  std::string problem;
};

CandidateResult FindCandidate(const BvhClip& clip,
                              const std::vector<std::string>& keys,
                              std::string_view candidate) {
  bool end = false;
  const std::string_view base = BaseName(candidate, &end);
  CandidateResult r;
  if (const std::optional<int> exact = clip.FindJoint(base)) {
    r.joint = *exact;
  } else {
    const std::string key = NormalizeJointName(base);
    std::vector<int> hits;
    for (int j = 0; j < static_cast<int>(keys.size()); ++j) {
      if (keys[j] == key) hits.push_back(j);
    }
    if (hits.size() > 1) {
      r.problem = fmt::format("'{}' is ambiguous ('{}', '{}')",
                              base,
                              clip.joints[hits[0]].name,
                              clip.joints[hits[1]].name);
      return r;
    }
    if (hits.empty()) {
      r.problem = fmt::format("no joint '{}'", base);
      return r;
    }
    r.joint = hits[0];
  }
  if (end && !clip.joints[r.joint].has_end_site) {
    const std::string& found = clip.joints[r.joint].name;
    r.problem = found == base ? fmt::format("'{}' has no End Site", found)
                              : fmt::format("'{}' (for '{}') has no End Site", found, base);
    r.joint = -1;
  }
  return r;
}

// Marks `distal` unmatched unless `proximal` is its ancestor (both matched).
void CheckBelow(const BvhClip& clip,
                const std::array<int, kNumJoints>& joint,
                Joint proximal,
                Joint distal,
                NamingMatch* m) {
  const int p = joint[Index(proximal)], d = joint[Index(distal)];
  if (p < 0 || d < 0 || !m->problem[Index(distal)].empty()) return;
  if (IsAncestor(clip, p, d)) return;
  m->problem[Index(distal)] = fmt::format(
      "'{}' is not below '{}' in the hierarchy", clip.joints[d].name, clip.joints[p].name);
}

}  // namespace

const std::vector<JointNaming>& BuiltinNamings() {
  static const std::vector<JointNaming> namings = MakeNamings();
  return namings;
}

const JointNaming* FindNaming(std::string_view name) {
  for (const JointNaming& n : BuiltinNamings()) {
    if (n.name == name) return &n;
  }
  return nullptr;
}

std::string NamingNames() {
  std::string s;
  for (const JointNaming& n : BuiltinNamings()) s += (s.empty() ? "" : ", ") + n.name;
  return s;
}

std::string NormalizeJointName(std::string_view name) {
  std::string out;
  out.reserve(name.size());
  for (char c : name) {
    if (IsSeparator(c)) continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

std::string IgnoredJointPrefix(const BvhClip& clip) {
  if (clip.joints.size() < 2) return "";
  // A namespace every joint shares.
  const std::string& first = clip.joints[0].name;
  const size_t ns = first.find_last_of(":|");
  if (ns != std::string::npos) {
    const std::string_view space(first.data(), ns + 1);
    const bool shared = std::all_of(clip.joints.begin(), clip.joints.end(), [&](const BvhJoint& j) {
      return j.name.size() > space.size() && std::string_view(j.name).substr(0, ns + 1) == space;
    });
    if (shared) return std::string(space);
  }
  // The longest common prefix, cut back to a separator boundary in every name.
  size_t common = first.size();
  for (const BvhJoint& j : clip.joints) {
    size_t k = 0;
    while (k < common && k < j.name.size() && j.name[k] == first[k]) ++k;
    common = k;
  }
  for (size_t len = common; len > 0; --len) {
    const bool boundary =
        IsSeparator(first[len - 1]) ||
        std::all_of(clip.joints.begin(), clip.joints.end(), [&](const BvhJoint& j) {
          return j.name.size() == len || IsSeparator(j.name[len]);
        });
    if (!boundary) continue;
    // Separators right after the prefix go with it ("Bip01" + " ").
    size_t end = len;
    while (std::all_of(clip.joints.begin(), clip.joints.end(), [&](const BvhJoint& j) {
      return j.name.size() > end && IsSeparator(j.name[end]);
    })) {
      ++end;
    }
    return first.substr(0, end);
  }
  return "";
}

NamingMatch MatchNaming(const JointNaming& naming, const BvhClip& clip) {
  NamingMatch m;
  m.naming = &naming;
  m.prefix = IgnoredJointPrefix(clip);
  std::vector<std::string> keys;
  keys.reserve(clip.joints.size());
  for (const BvhJoint& j : clip.joints) keys.push_back(JointKey(j.name, m.prefix));

  std::array<int, kNumJoints> joint;
  joint.fill(-1);
  for (int i = 0; i < kNumClickedJoints; ++i) {
    for (const std::string& candidate : naming.candidates[i]) {
      const CandidateResult r = FindCandidate(clip, keys, candidate);
      if (r.joint < 0) {
        // The first candidate's reason is the one worth reporting.
        if (m.problem[i].empty()) m.problem[i] = r.problem;
        continue;
      }
      bool end = false;
      BaseName(candidate, &end);
      joint[i] = r.joint;
      m.source[i] = clip.joints[r.joint].name + (end ? std::string(kEndSuffix) : "");
      m.problem[i].clear();
      break;
    }
  }
  for (auto [l, r] : {std::pair{Joint::kLeftShoulder, Joint::kRightShoulder},
                      std::pair{Joint::kLeftElbow, Joint::kRightElbow},
                      std::pair{Joint::kLeftWrist, Joint::kRightWrist},
                      std::pair{Joint::kLeftHip, Joint::kRightHip},
                      std::pair{Joint::kLeftKnee, Joint::kRightKnee},
                      std::pair{Joint::kLeftAnkle, Joint::kRightAnkle}}) {
    if (joint[Index(l)] >= 0 && joint[Index(l)] == joint[Index(r)]) {
      m.problem[Index(r)] = fmt::format("'{}' is also the {}", m.source[Index(r)], JointName(l));
    }
  }
  CheckBelow(clip, joint, Joint::kNeck, Joint::kHeadTop, &m);
  for (auto [a, b, c] : {std::tuple{Joint::kLeftShoulder, Joint::kLeftElbow, Joint::kLeftWrist},
                         std::tuple{Joint::kRightShoulder, Joint::kRightElbow, Joint::kRightWrist},
                         std::tuple{Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftAnkle},
                         std::tuple{Joint::kRightHip, Joint::kRightKnee, Joint::kRightAnkle}}) {
    CheckBelow(clip, joint, a, b, &m);
    CheckBelow(clip, joint, b, c, &m);
  }
  m.matched = 0;
  for (int i = 0; i < kNumClickedJoints; ++i) {
    if (!m.problem[i].empty()) m.source[i].clear();
    m.matched += m.source[i].empty() ? 0 : 1;
  }
  return m;
}

std::vector<std::string> ClosestJointNames(const BvhClip& clip,
                                           const std::vector<std::string>& wanted,
                                           int count) {
  const std::string prefix = IgnoredJointPrefix(clip);
  std::vector<std::pair<int, int>> scored;  // (distance, joint)
  for (int j = 0; j < static_cast<int>(clip.joints.size()); ++j) {
    const std::string key = JointKey(clip.joints[j].name, prefix);
    int best = 1 << 30;
    for (const std::string& w : wanted) {
      bool end = false;
      best = std::min(best, Levenshtein(key, NormalizeJointName(BaseName(w, &end))));
    }
    scored.emplace_back(best, j);
  }
  std::stable_sort(
      scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (int k = 0; k < count && k < static_cast<int>(scored.size()); ++k) {
    out.push_back(clip.joints[scored[k].second].name);
  }
  return out;
}

}  // namespace silmocap

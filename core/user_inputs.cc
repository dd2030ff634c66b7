#include "core/user_inputs.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/file_io.h"
#include "core/frame_records.h"
#include "core/yaml_checks.h"

namespace silmocap {
namespace {

// "where:LINE: path: message". yaml-cpp marks are 0-based; users count lines from 1.
Status YamlError(const std::string& where,
                 const YAML::Node& node,
                 const std::string& path,
                 const std::string& message) {
  const YAML::Mark mark = node.Mark();
  std::string location = where;
  if (!mark.is_null()) location += fmt::format(":{}", mark.line + 1);
  return DataLoss("{}: {}: {}", location, path, message);
}

// A scalar that must be a number. yaml-cpp's as<double>() accepts "nan"/".inf"; reject those
// because a joint at infinity is never what a user meant.
StatusOr<double> ParseFiniteDouble(const YAML::Node& node,
                                   const std::string& where,
                                   const std::string& path) {
  if (!node.IsScalar()) return YamlError(where, node, path, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    return YamlError(where, node, path, fmt::format("'{}' is not a finite number", node.Scalar()));
  }
  return value;
}

// A joint coordinate: finite and within kMaxUserPixel of the origin. The image size is not known
// here (the solve checks the joint against it); this bound keeps values such as 1e300 out of
// every later computation.
StatusOr<double> ParsePixel(const YAML::Node& node,
                            const std::string& where,
                            const std::string& path) {
  SILMOCAP_ASSIGN_OR_RETURN(const double v, ParseFiniteDouble(node, where, path));
  if (std::abs(v) > kMaxUserPixel) {
    return YamlError(
        where,
        node,
        path,
        fmt::format("{} is outside [{}, {}] pixels", v, -kMaxUserPixel, kMaxUserPixel));
  }
  return v;
}

StatusOr<KeyframeInput> ParseEntry(const YAML::Node& node,
                                   const std::string& where,
                                   const std::string& path) {
  if (!node.IsMap()) return YamlError(where, node, path, "expected a mapping with 'frame'");
  KeyframeInput entry;
  bool has_frame = false;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& value = kv.second;
    const std::string key_path = path + "." + key;
    if (key == "frame") {
      int frame = 0;
      if (!value.IsScalar() || !YAML::convert<int>::decode(value, frame)) {
        return YamlError(
            where,
            value,
            key_path,
            fmt::format("'{}' is not an integer", value.IsScalar() ? value.Scalar() : ""));
      }
      if (frame < 0) {
        return YamlError(where, value, key_path, fmt::format("{} must be >= 0", frame));
      }
      entry.frame = frame;
      has_frame = true;
    } else if (key == "orientation") {
      if (!value.IsScalar())
        return YamlError(where, value, key_path, "expected an orientation name");
      StatusOr<BodyOrientation> o = ParseOrientation(value.Scalar());
      if (!o.ok()) return YamlError(where, value, key_path, o.status().message());
      entry.orientation = *o;
    } else if (key == "directions") {
      if (!value.IsMap())
        return YamlError(where, value, key_path, "expected a mapping segment: toward|away");
      for (const auto& d : value) {
        const std::string name = d.first.as<std::string>();
        const std::string d_path = key_path + "." + name;
        const std::optional<Segment> segment = SegmentFromName(name);
        if (!segment) return YamlError(where, d.first, d_path, "unknown segment");
        // The paper's head has one DOF (its image angle) and shares the torso's tilt (Sec. 3.1).
        if (*segment == Segment::kHead) {
          return YamlError(where,
                           d.first,
                           d_path,
                           "the head has no direction of its own (it follows the torso)");
        }
        if (!d.second.IsScalar())
          return YamlError(where, d.second, d_path, "expected toward or away");
        StatusOr<DepthDirection> dir = ParseDepthDirection(d.second.Scalar());
        if (!dir.ok()) return YamlError(where, d.second, d_path, dir.status().message());
        entry.direction[Index(*segment)] = *dir;
      }
    } else if (key == "joints") {
      if (!value.IsMap())
        return YamlError(where, value, key_path, "expected a mapping joint: [x, y]");
      for (const auto& j : value) {
        const std::string name = j.first.as<std::string>();
        const std::string j_path = key_path + "." + name;
        const std::optional<Joint> joint = JointFromName(name);
        if (!joint) return YamlError(where, j.first, j_path, "unknown joint");
        if (!j.second.IsSequence() || j.second.size() != 2) {
          return YamlError(where, j.second, j_path, "expected [x, y] in pixels");
        }
        SILMOCAP_ASSIGN_OR_RETURN(const double x, ParsePixel(j.second[0], where, j_path + "[0]"));
        SILMOCAP_ASSIGN_OR_RETURN(const double y, ParsePixel(j.second[1], where, j_path + "[1]"));
        entry.joints_px[*joint] = glm::dvec2(x, y);
      }
    } else {
      return YamlError(where, kv.first, key_path, "unknown key");
    }
  }
  if (!has_frame) return YamlError(where, node, path + ".frame", "missing (required)");
  return entry;
}

}  // namespace

std::string_view DepthDirectionName(DepthDirection d) {
  return d == DepthDirection::kToward ? "toward" : "away";
}

StatusOr<DepthDirection> ParseDepthDirection(std::string_view name) {
  if (name == "toward") return DepthDirection::kToward;
  if (name == "away") return DepthDirection::kAway;
  return InvalidArgument("unknown depth direction '{}' (expected toward | away)", name);
}

int KeyframeInput::CountInputs() const {
  int n = orientation.has_value() ? 1 : 0;
  for (const auto& d : direction) n += d.has_value() ? 1 : 0;
  return n + static_cast<int>(joints_px.size());
}

void UserInputs::Add(const KeyframeInput& entry) {
  auto it = std::lower_bound(
      entries_.begin(), entries_.end(), entry.frame, [](const KeyframeInput& e, int frame) {
        return e.frame < frame;
      });
  if (it == entries_.end() || it->frame != entry.frame) {
    entries_.insert(it, entry);
    return;
  }
  // Merge: every value stated in the later entry replaces the earlier one; values it does not
  // state are kept.
  if (entry.orientation) it->orientation = entry.orientation;
  for (int i = 0; i < kNumSegments; ++i) {
    if (entry.direction[i]) it->direction[i] = entry.direction[i];
  }
  for (const auto& [joint, px] : entry.joints_px) it->joints_px[joint] = px;
}

EffectiveInputs UserInputs::At(int frame) const {
  EffectiveInputs out;
  out.direction.fill(DepthDirection::kToward);
  for (const KeyframeInput& e : entries_) {
    if (e.frame > frame) break;
    if (e.orientation) out.orientation = *e.orientation;
    for (int i = 0; i < kNumSegments; ++i) {
      if (e.direction[i]) out.direction[i] = *e.direction[i];
    }
    // Joint positions are not carried forward: an occluded joint is occluded in one frame only.
    if (e.frame == frame) out.joints_px = e.joints_px;
  }
  return out;
}

std::optional<BodyOrientation> UserInputs::OrientationAt(int frame) const {
  std::optional<BodyOrientation> out;
  for (const KeyframeInput& e : entries_) {
    if (e.frame > frame) break;
    if (e.orientation) out = e.orientation;
  }
  return out;
}

int UserInputs::CountInputs() const {
  int n = 0;
  for (const KeyframeInput& e : entries_) n += e.CountInputs();
  return n;
}

StatusOr<UserInputs> UserInputs::FromYamlString(const std::string& text, const std::string& where) {
  YAML::Node root;
  // Also rejects a key given twice (two `joints:` in one entry, the second silently winning).
  SILMOCAP_RETURN_IF_ERROR(LoadYamlChecked(text, where, &root));
  UserInputs inputs;
  if (root.IsNull()) return inputs;  // an empty file states nothing: all defaults
  if (!root.IsMap()) return YamlError(where, root, "(root)", "expected a mapping with 'keyframes'");
  try {
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (key != "keyframes") return YamlError(where, kv.first, key, "unknown key");
      const YAML::Node& list = kv.second;
      if (list.IsNull()) continue;
      if (!list.IsSequence())
        return YamlError(where, list, key, "expected a list of key-frame entries");
      for (size_t i = 0; i < list.size(); ++i) {
        SILMOCAP_ASSIGN_OR_RETURN(KeyframeInput entry,
                                  ParseEntry(list[i], where, fmt::format("keyframes[{}]", i)));
        inputs.Add(entry);
      }
    }
  } catch (const YAML::Exception& e) {
    return DataLoss("{}:{}: {}", where, e.mark.line + 1, e.msg);
  }
  return inputs;
}

StatusOr<UserInputs> UserInputs::ReadYaml(const std::string& path) {
  StatusOr<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.status();
  return FromYamlString(*text, path);
}

std::string UserInputs::ToYamlString() const {
  // Hand-written rather than YAML::Emitter so the layout matches the documented format and
  // numbers are printed shortest-round-trip ({} in fmt), which makes write -> read lossless.
  std::string out = "keyframes:\n";
  if (entries_.empty()) return "keyframes: []\n";
  for (const KeyframeInput& e : entries_) {
    out += fmt::format("  - frame: {}\n", e.frame);
    if (e.orientation) out += fmt::format("    orientation: {}\n", OrientationName(*e.orientation));
    bool any_direction = false;
    for (int i = 0; i < kNumSegments; ++i) {
      if (!e.direction[i]) continue;
      if (!any_direction) out += "    directions:\n";
      any_direction = true;
      out += fmt::format(
          "      {}: {}\n", SegmentName(SegmentAt(i)), DepthDirectionName(*e.direction[i]));
    }
    if (!e.joints_px.empty()) {
      out += "    joints:\n";
      for (const auto& [joint, px] : e.joints_px) {
        out += fmt::format("      {}: [{}, {}]\n", JointName(joint), px.x, px.y);
      }
    }
  }
  return out;
}

Status UserInputs::WriteYaml(const std::string& path) const {
  return WriteFileAtomic(path, ToYamlString());
}

}  // namespace silmocap

#include "core/frame_records.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/file_io.h"

namespace silmocap {
namespace {

using nlohmann::json;

json Vec2(const glm::dvec2& v) { return json::array({v.x, v.y}); }
json Vec3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

json Joints2d(const std::array<glm::dvec2, kNumJoints>& j) {
  json o = json::object();
  for (int i = 0; i < kNumJoints; ++i) o[std::string(JointName(JointAt(i)))] = Vec2(j[i]);
  return o;
}
json Joints3d(const std::array<glm::dvec3, kNumJoints>& j) {
  json o = json::object();
  for (int i = 0; i < kNumJoints; ++i) o[std::string(JointName(JointAt(i)))] = Vec3(j[i]);
  return o;
}
json Params(const PoseParams& p) { return json(p.v); }

// Field access with error messages naming the key.
Status Need(const json& o, const char* key, const std::string& where) {
  if (!o.is_object() || !o.contains(key)) return DataLoss("{}: missing key '{}'", where, key);
  return Status::Ok();
}

Status ReadNumberArray(
    const json& a, size_t n, double* out, const std::string& where, const std::string& key) {
  if (!a.is_array() || a.size() != n) {
    return DataLoss("{}: '{}' must be an array of {} numbers", where, key, n);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!a[i].is_number()) return DataLoss("{}: '{}'[{}] is not a number", where, key, i);
    out[i] = a[i].get<double>();
  }
  return Status::Ok();
}

Status ReadJoints2d(const json& o,
                    std::array<glm::dvec2, kNumJoints>* out,
                    const std::string& where) {
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string name(JointName(JointAt(i)));
    if (!o.is_object() || !o.contains(name))
      return DataLoss("{}: joints2d lacks '{}'", where, name);
    double v[2];
    SILMOCAP_RETURN_IF_ERROR(ReadNumberArray(o[name], 2, v, where, "joints2d." + name));
    (*out)[i] = {v[0], v[1]};
  }
  return Status::Ok();
}

Status ReadJoints3d(const json& o,
                    std::array<glm::dvec3, kNumJoints>* out,
                    const std::string& where) {
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string name(JointName(JointAt(i)));
    if (!o.is_object() || !o.contains(name))
      return DataLoss("{}: joints3d lacks '{}'", where, name);
    double v[3];
    SILMOCAP_RETURN_IF_ERROR(ReadNumberArray(o[name], 3, v, where, "joints3d." + name));
    (*out)[i] = {v[0], v[1], v[2]};
  }
  return Status::Ok();
}

template <typename T, typename F>
StatusOr<std::vector<T>> ReadLines(const std::string& path, F parse) {
  // A regular file within the size cap (a device such as /dev/zero has no line end to stop at).
  SILMOCAP_ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  std::vector<T> out;
  int n = 0;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::string where = path;
    where += ':';
    where += std::to_string(n);
    auto r = parse(line, where);
    if (!r.ok()) return r.status();
    out.push_back(std::move(r).value());
  }
  return out;
}

}  // namespace

std::string_view NearerEndName(NearerEnd e) {
  return e == NearerEnd::kProximal ? "proximal" : "distal";
}

StatusOr<NearerEnd> ParseNearerEnd(std::string_view name) {
  if (name == "proximal") return NearerEnd::kProximal;
  if (name == "distal") return NearerEnd::kDistal;
  return InvalidArgument("nearer_end '{}': must be proximal or distal", name);
}

std::string_view FrameStatusName(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNoPerformer:
      return "no_performer";
    case FrameStatus::kInterpolated:
      return "interpolated";
    case FrameStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

StatusOr<FrameStatus> ParseFrameStatus(std::string_view name) {
  for (FrameStatus s : {FrameStatus::kOk,
                        FrameStatus::kNoPerformer,
                        FrameStatus::kInterpolated,
                        FrameStatus::kFailed}) {
    if (name == FrameStatusName(s)) return s;
  }
  return DataLoss("status '{}': expected ok, no_performer, interpolated or failed", name);
}

std::string ToJsonLine(const FrameTruth& t) {
  json o;
  o["frame"] = t.frame;
  o["params"] = Params(t.params);
  o["joints2d"] = Joints2d(t.joints2d);
  o["joints3d"] = Joints3d(t.joints3d);
  json segs = json::object();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentTruth& s = t.segments[i];
    segs[std::string(SegmentName(SegmentAt(i)))] = {
        {"angle_deg", s.angle_deg},
        {"nearer_end", std::string(NearerEndName(s.nearer_end))},
        {"foreshortening", s.foreshortening},
        {"visible_fraction", s.visible_fraction}};
  }
  o["segments"] = segs;
  o["orientation"] = std::string(OrientationName(t.orientation));
  o["scale"] = t.scale;
  return o.dump();
}

std::string ToJsonLine(const SolvedFrame& f) {
  json o;
  o["frame"] = f.frame;
  o["status"] = std::string(FrameStatusName(f.status));
  o["keyframe"] = f.keyframe;
  if (f.refined) o["refined"] = true;
  o["joints2d"] = Joints2d(f.joints2d);
  o["joints3d"] = Joints3d(f.joints3d);
  o["params"] = Params(f.params);
  json segs = json::object();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentEstimate& s = f.segments[i];
    segs[std::string(SegmentName(SegmentAt(i)))] = {
        {"angle_deg", s.angle_deg}, {"foreshortening", s.foreshortening}, {"occluded", s.occluded}};
  }
  o["segments"] = segs;
  o["fit_score"] = f.fit_score;
  o["scale"] = f.scale;
  o["time_ms"] = f.time_ms;
  return o.dump();
}

StatusOr<FrameTruth> ParseFrameTruth(const std::string& line, const std::string& where) {
  json o = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (o.is_discarded()) return DataLoss("{}: not valid JSON", where);
  FrameTruth t;
  for (const char* key :
       {"frame", "params", "joints2d", "joints3d", "segments", "orientation", "scale"}) {
    SILMOCAP_RETURN_IF_ERROR(Need(o, key, where));
  }
  if (!o["frame"].is_number_integer()) return DataLoss("{}: 'frame' must be an integer", where);
  t.frame = o["frame"].get<int>();
  SILMOCAP_RETURN_IF_ERROR(
      ReadNumberArray(o["params"], PoseParams::kSize, t.params.v.data(), where, "params"));
  SILMOCAP_RETURN_IF_ERROR(ReadJoints2d(o["joints2d"], &t.joints2d, where));
  SILMOCAP_RETURN_IF_ERROR(ReadJoints3d(o["joints3d"], &t.joints3d, where));
  for (int i = 0; i < kNumSegments; ++i) {
    const std::string name(SegmentName(SegmentAt(i)));
    const json& segs = o["segments"];
    if (!segs.is_object() || !segs.contains(name))
      return DataLoss("{}: segments lacks '{}'", where, name);
    const json& s = segs[name];
    for (const char* key : {"angle_deg", "nearer_end", "foreshortening", "visible_fraction"}) {
      SILMOCAP_RETURN_IF_ERROR(Need(s, key, where + " segments." + name));
    }
    if (!s["angle_deg"].is_number() || !s["foreshortening"].is_number() ||
        !s["visible_fraction"].is_number() || !s["nearer_end"].is_string()) {
      return DataLoss("{}: segments.{} has a value of the wrong type", where, name);
    }
    t.segments[i].angle_deg = s["angle_deg"].get<double>();
    t.segments[i].foreshortening = s["foreshortening"].get<double>();
    t.segments[i].visible_fraction = s["visible_fraction"].get<double>();
    auto ne = ParseNearerEnd(s["nearer_end"].get<std::string>());
    if (!ne.ok()) return ne.status().WithContext(where);
    t.segments[i].nearer_end = *ne;
  }
  if (!o["orientation"].is_string()) return DataLoss("{}: 'orientation' must be a string", where);
  auto orient = ParseOrientation(o["orientation"].get<std::string>());
  if (!orient.ok()) return orient.status().WithContext(where);
  t.orientation = *orient;
  if (!o["scale"].is_number()) return DataLoss("{}: 'scale' must be a number", where);
  t.scale = o["scale"].get<double>();
  return t;
}

StatusOr<SolvedFrame> ParseSolvedFrame(const std::string& line, const std::string& where) {
  json o = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (o.is_discarded()) return DataLoss("{}: not valid JSON", where);
  SolvedFrame f;
  for (const char* key : {"frame", "status", "keyframe", "joints2d", "joints3d", "params"}) {
    SILMOCAP_RETURN_IF_ERROR(Need(o, key, where));
  }
  if (!o["frame"].is_number_integer() || !o["status"].is_string() || !o["keyframe"].is_boolean()) {
    return DataLoss("{}: 'frame', 'status' or 'keyframe' has the wrong type", where);
  }
  f.frame = o["frame"].get<int>();
  StatusOr<FrameStatus> status = ParseFrameStatus(o["status"].get<std::string>());
  if (!status.ok()) return status.status().WithContext(where);
  f.status = *status;
  f.keyframe = o["keyframe"].get<bool>();
  if (o.contains("refined")) {
    if (!o["refined"].is_boolean()) return DataLoss("{}: 'refined' is not a boolean", where);
    f.refined = o["refined"].get<bool>();
  }
  SILMOCAP_RETURN_IF_ERROR(ReadJoints2d(o["joints2d"], &f.joints2d, where));
  SILMOCAP_RETURN_IF_ERROR(ReadJoints3d(o["joints3d"], &f.joints3d, where));
  SILMOCAP_RETURN_IF_ERROR(
      ReadNumberArray(o["params"], PoseParams::kSize, f.params.v.data(), where, "params"));
  if (o.contains("segments") && o["segments"].is_object()) {
    for (int i = 0; i < kNumSegments; ++i) {
      const std::string name(SegmentName(SegmentAt(i)));
      if (!o["segments"].contains(name)) continue;
      const json& s = o["segments"][name];
      if (s.contains("angle_deg") && s["angle_deg"].is_number())
        f.segments[i].angle_deg = s["angle_deg"].get<double>();
      if (s.contains("foreshortening") && s["foreshortening"].is_number())
        f.segments[i].foreshortening = s["foreshortening"].get<double>();
      if (s.contains("occluded") && s["occluded"].is_boolean())
        f.segments[i].occluded = s["occluded"].get<bool>();
    }
  }
  if (o.contains("fit_score") && o["fit_score"].is_number())
    f.fit_score = o["fit_score"].get<double>();
  if (o.contains("scale") && o["scale"].is_number()) f.scale = o["scale"].get<double>();
  if (o.contains("time_ms") && o["time_ms"].is_number()) f.time_ms = o["time_ms"].get<double>();
  return f;
}

StatusOr<std::vector<FrameTruth>> ReadTruthFile(const std::string& path) {
  return ReadLines<FrameTruth>(path, ParseFrameTruth);
}

StatusOr<std::vector<SolvedFrame>> ReadPosesFile(const std::string& path) {
  return ReadLines<SolvedFrame>(path, ParseSolvedFrame);
}

}  // namespace silmocap

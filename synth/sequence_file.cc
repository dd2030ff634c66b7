#include "synth/sequence_file.h"

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/frame_records.h"

namespace silmocap {
namespace {

using Json = nlohmann::json;

// A typed field reader that remembers the file and reports "file: key.path: expected X".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const Json* At(const Json& j, const std::string& path) const {
    const Json* node = &j;
    size_t from = 0;
    while (from <= path.size()) {
      const size_t dot = path.find('.', from);
      const std::string name = path.substr(from, dot == std::string::npos ? dot : dot - from);
      if (!node->is_object() || !node->contains(name)) return nullptr;
      node = &(*node)[name];
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    return node;
  }

  Status Number(const Json& j, const std::string& path, double* out) const {
    const Json* n = At(j, path);
    if (n == nullptr || !n->is_number()) return DataLoss("{}: {}: expected a number", file_, path);
    *out = n->get<double>();
    return Status::Ok();
  }

  template <typename Int>
  Status Integer(const Json& j, const std::string& path, Int* out) const {
    const Json* n = At(j, path);
    if (n == nullptr || !n->is_number_integer()) {
      return DataLoss("{}: {}: expected an integer", file_, path);
    }
    *out = n->get<Int>();
    return Status::Ok();
  }

  Status Text(const Json& j, const std::string& path, std::string* out) const {
    const Json* n = At(j, path);
    if (n == nullptr || !n->is_string()) return DataLoss("{}: {}: expected a string", file_, path);
    *out = n->get<std::string>();
    return Status::Ok();
  }

  Status Vec(const Json& j, const std::string& path, int size, double* out) const {
    const Json* n = At(j, path);
    if (n == nullptr || !n->is_array() || static_cast<int>(n->size()) != size) {
      return DataLoss("{}: {}: expected {} numbers", file_, path, size);
    }
    for (int i = 0; i < size; ++i) {
      if (!(*n)[i].is_number()) return DataLoss("{}: {}: expected {} numbers", file_, path, size);
      out[i] = (*n)[i].get<double>();
    }
    return Status::Ok();
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

Status ReadCamera(const Reader& r, const Json& j, RenderedSequence* s) {
  std::string type;
  SILMOCAP_RETURN_IF_ERROR(r.Text(j, "camera.type", &type));
  StatusOr<CameraType> t = ParseCameraType(type);
  if (!t.ok()) return DataLoss("{}: camera.type: {}", r.file(), t.status().message());
  Camera& c = s->camera;
  c.type = *t;
  SILMOCAP_RETURN_IF_ERROR(r.Integer(j, "camera.width_px", &c.width_px));
  SILMOCAP_RETURN_IF_ERROR(r.Integer(j, "camera.height_px", &c.height_px));
  double principal[2];
  SILMOCAP_RETURN_IF_ERROR(r.Vec(j, "camera.principal_px", 2, principal));
  c.principal_px = {principal[0], principal[1]};
  if (c.type == CameraType::kOrthographic) {
    SILMOCAP_RETURN_IF_ERROR(r.Number(j, "camera.scale_px_per_m", &c.scale_px_per_m));
  } else {
    SILMOCAP_RETURN_IF_ERROR(r.Number(j, "camera.focal_px", &c.focal_px));
  }
  const Json* rot = r.At(j, "camera.camera_from_world.rotation");
  if (rot == nullptr || !rot->is_array() || rot->size() != 3) {
    return DataLoss("{}: camera.camera_from_world.rotation: expected 3 rows", r.file());
  }
  for (int row = 0; row < 3; ++row) {
    const Json& jr = (*rot)[row];
    if (!jr.is_array() || jr.size() != 3) {
      return DataLoss(
          "{}: camera.camera_from_world.rotation[{}]: expected 3 numbers", r.file(), row);
    }
    for (int col = 0; col < 3; ++col) {
      if (!jr[col].is_number()) {
        return DataLoss(
            "{}: camera.camera_from_world.rotation[{}]: expected 3 numbers", r.file(), row);
      }
      c.camera_from_world_rotation[col][row] = jr[col].get<double>();  // glm is column-major
    }
  }
  double tr[3];
  SILMOCAP_RETURN_IF_ERROR(r.Vec(j, "camera.camera_from_world.translation", 3, tr));
  c.camera_from_world_translation = {tr[0], tr[1], tr[2]};
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "camera.azimuth_deg", &s->azimuth_deg));
  Status valid = c.Validate();
  if (!valid.ok()) return DataLoss("{}: camera: {}", r.file(), valid.message());
  return Status::Ok();
}

Status ReadBody(const Reader& r, const Json& j, RenderedSequence* s) {
  BodyDimensions& b = s->body;
  for (int i = 0; i < kNumSegments; ++i) {
    const std::string seg = std::string(SegmentName(SegmentAt(i)));
    SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.segments." + seg + ".length_m", &b.length_m[i]));
    SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.segments." + seg + ".diameter_m", &b.diameter_m[i]));
  }
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.torso_depth_ratio", &b.torso_depth_ratio));
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.shoulder_offset_m", &b.shoulder_offset_m));
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.hip_offset_m", &b.hip_offset_m));
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "body.perturb", &s->body_perturb));
  Status valid = b.Validate();
  if (!valid.ok()) return DataLoss("{}: body: {}", r.file(), valid.message());
  return Status::Ok();
}

std::string FrameFile(const std::string& dir, const char* sub, int frame) {
  return (std::filesystem::path(dir) / sub / fmt::format("{:06d}.png", frame)).string();
}

}  // namespace

std::string RenderedSequence::FramesDir() const {
  return (std::filesystem::path(dir) / "frames").string();
}
std::string RenderedSequence::MaskPath(int frame) const { return FrameFile(dir, "masks", frame); }
std::string RenderedSequence::PartsPath(int frame) const { return FrameFile(dir, "parts", frame); }
std::string RenderedSequence::TruthPath() const {
  return (std::filesystem::path(dir) / "truth.jsonl").string();
}

StatusOr<RenderedSequence> ReadRenderedSequence(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / "sequence.json").string();
  SILMOCAP_ASSIGN_OR_RETURN(const std::string text, ReadFileToString(file));
  const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return DataLoss("{}: not a JSON object", file);
  const Reader r(file);
  RenderedSequence s;
  s.dir = dir;
  SILMOCAP_RETURN_IF_ERROR(r.Integer(j, "frames", &s.frames));
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "fps", &s.fps));
  if (s.frames < 1) return DataLoss("{}: frames = {}: must be >= 1", file, s.frames);
  if (!(s.fps > 0.0)) return DataLoss("{}: fps = {}: must be > 0", file, s.fps);
  SILMOCAP_RETURN_IF_ERROR(ReadCamera(r, j, &s));
  SILMOCAP_RETURN_IF_ERROR(ReadBody(r, j, &s));
  SILMOCAP_RETURN_IF_ERROR(r.Integer(j, "seed", &s.seed));
  SILMOCAP_RETURN_IF_ERROR(r.Text(j, "source.path", &s.source_path));
  SILMOCAP_RETURN_IF_ERROR(r.Text(j, "source.joint_map", &s.source_joint_map));
  SILMOCAP_RETURN_IF_ERROR(r.Number(j, "source.source_fps", &s.source_fps));
  SILMOCAP_RETURN_IF_ERROR(r.Integer(j, "source.source_frames", &s.source_frames));
  return s;
}

}  // namespace silmocap

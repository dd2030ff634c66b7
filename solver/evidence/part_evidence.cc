#include "solver/evidence/part_evidence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include "core/file_io.h"

namespace silmocap {
namespace {

constexpr int kOutputChannels = kNumPartLabels + kNumJoints;
// A description is a few kilobytes; anything larger is not one.
constexpr int64_t kMaxDescriptionBytes = int64_t{1} << 20;

// What the description file says about the model's input and output.
struct ModelDescription {
  int input_size_px = 0;
  double crop_margin = 0.0;
  bool uses_silhouette = false;
  int map_size = 0;
  // The second output, the body's orientation class (description version 2's
  // output.orientations); version 1 models have none.
  bool has_orientation = false;
};

// The output layers' names (scripts/train_parts' export).
constexpr const char* kMapsOutput = "maps";
constexpr const char* kOrientationOutput = "orientation";

std::vector<std::string> ExpectedPartNames() {
  std::vector<std::string> names = {"background"};
  for (int s = 0; s < kNumSegments; ++s) names.emplace_back(SegmentName(SegmentAt(s)));
  return names;
}

std::vector<std::string> ExpectedOrientationNames() {
  std::vector<std::string> names;
  for (int o = 0; o < kNumOrientations; ++o) {
    names.emplace_back(OrientationName(static_cast<BodyOrientation>(o)));
  }
  return names;
}

std::vector<std::string> ExpectedJointNames() {
  std::vector<std::string> names;
  for (int j = 0; j < kNumJoints; ++j) names.emplace_back(JointName(JointAt(j)));
  return names;
}

// The description's checks that need its JSON; `where` is its path. nlohmann's exceptions (a
// missing key, a wrong type) become errors naming the file.
StatusOr<ModelDescription> ParseDescription(const std::string& text, const std::string& where) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("format", "") != "silmocap-part-evidence-model") {
      return DataLoss("{}: format: expected \"silmocap-part-evidence-model\"", where);
    }
    ModelDescription d;
    const nlohmann::json& in = j.at("input");
    d.input_size_px = in.at("size_px").get<int>();
    d.crop_margin = in.at("crop_margin").get<double>();
    const auto channels = in.at("channels").get<std::vector<std::string>>();
    const std::vector<std::string> rgb = {"r", "g", "b"};
    const std::vector<std::string> rgbs = {"r", "g", "b", "silhouette"};
    if (channels != rgb && channels != rgbs) {
      return DataLoss("{}: input.channels: expected [r, g, b] or [r, g, b, silhouette]", where);
    }
    d.uses_silhouette = channels == rgbs;
    const nlohmann::json& out = j.at("output");
    d.map_size = out.at("map_size").get<int>();
    if (out.at("parts").get<std::vector<std::string>>() != ExpectedPartNames()) {
      return DataLoss("{}: output.parts: expected background and the 10 segments in order", where);
    }
    if (out.at("joints").get<std::vector<std::string>>() != ExpectedJointNames()) {
      return DataLoss("{}: output.joints: expected the 15 joints of the body model in order",
                      where);
    }
    if (out.contains("orientations")) {
      if (out.at("orientations").get<std::vector<std::string>>() != ExpectedOrientationNames()) {
        return DataLoss(
            "{}: output.orientations: expected the 6 orientation classes of core/orientation.h "
            "in order",
            where);
      }
      d.has_orientation = true;
    }
    if (d.input_size_px < 8 || d.input_size_px > 1024 || d.map_size < 1 ||
        d.input_size_px % d.map_size != 0) {
      return DataLoss(
          "{}: input.size_px {} and output.map_size {}: expected a size in [8, 1024] "
          "that map_size divides",
          where,
          d.input_size_px,
          d.map_size);
    }
    if (!(d.crop_margin >= 0.0 && d.crop_margin <= 2.0)) {
      return DataLoss("{}: input.crop_margin {}: must be in [0, 2]", where, d.crop_margin);
    }
    return d;
  } catch (const nlohmann::json::exception& e) {
    return DataLoss("{}: {}", where, e.what());
  }
}

// Bilinear sample of one map channel at crop point `crop_xy`, between cell centres, clamped to
// the outer cells (as cv::resize's border).
double SampleMap(const float* map, int size, double stride, const glm::dvec2& crop_xy) {
  const double qx = crop_xy.x / stride - 0.5;
  const double qy = crop_xy.y / stride - 0.5;
  const double fx0 = std::floor(qx);
  const double fy0 = std::floor(qy);
  const double ax = qx - fx0;
  const double ay = qy - fy0;
  const auto clamp = [size](double v) { return std::clamp(static_cast<int>(v), 0, size - 1); };
  const int x0 = clamp(fx0), x1 = clamp(fx0 + 1), y0 = clamp(fy0), y1 = clamp(fy0 + 1);
  const auto at = [map, size](int x, int y) { return static_cast<double>(map[y * size + x]); };
  return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x1, y0)) +
         ay * ((1 - ax) * at(x0, y1) + ax * at(x1, y1));
}

bool InsideCrop(const PartCrop& crop, const glm::dvec2& crop_xy) {
  return crop_xy.x >= 0.0 && crop_xy.y >= 0.0 && crop_xy.x < crop.size_px &&
         crop_xy.y < crop.size_px;
}

// The vertex of the parabola through (-1, a), (0, b), (1, c), in [-0.5, 0.5]; 0 when flat.
double ParabolaPeak(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (curvature >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

JointPeak FindPeak(const float* map, int size, double stride, const PartCrop& crop) {
  const int best = static_cast<int>(std::max_element(map, map + size * size) - map);
  const int x = best % size, y = best / size;
  const auto at = [map, size](int cx, int cy) {
    return static_cast<double>(
        map[std::clamp(cy, 0, size - 1) * size + std::clamp(cx, 0, size - 1)]);
  };
  const double dx = ParabolaPeak(at(x - 1, y), at(x, y), at(x + 1, y));
  const double dy = ParabolaPeak(at(x, y - 1), at(x, y), at(x, y + 1));
  JointPeak peak;
  peak.image_xy = crop.ImageFromCrop(glm::dvec2(x + 0.5 + dx, y + 0.5 + dy) * stride);
  peak.confidence = at(x, y);
  return peak;
}

}  // namespace

struct PartEvidenceModel::Impl {
  std::string path;
  ModelDescription description;
  cv::dnn::Net net;
  cv::Mat blob;  // 1 x C x S x S float, reused between frames
};

std::string ResolvePartModelPath(const std::string& model_path) {
  std::error_code ec;
  if (model_path.empty() || std::filesystem::path(model_path).is_absolute() ||
      std::filesystem::exists(model_path, ec)) {
    return model_path;
  }
  const std::filesystem::path alt = std::filesystem::path(SILMOCAP_SOURCE_DIR) / model_path;
  return std::filesystem::exists(alt, ec) ? alt.string() : model_path;
}

std::string PartEvidenceDescriptionPath(const std::string& model_path) {
  return std::filesystem::path(model_path).replace_extension(".json").string();
}

PartEvidenceModel::PartEvidenceModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PartEvidenceModel::PartEvidenceModel(PartEvidenceModel&&) noexcept = default;
PartEvidenceModel& PartEvidenceModel::operator=(PartEvidenceModel&&) noexcept = default;
PartEvidenceModel::~PartEvidenceModel() = default;

const std::string& PartEvidenceModel::path() const { return impl_->path; }
int PartEvidenceModel::input_size_px() const { return impl_->description.input_size_px; }
double PartEvidenceModel::crop_margin() const { return impl_->description.crop_margin; }
bool PartEvidenceModel::uses_silhouette() const { return impl_->description.uses_silhouette; }
bool PartEvidenceModel::has_orientation() const { return impl_->description.has_orientation; }
int PartEvidenceModel::map_size() const { return impl_->description.map_size; }

StatusOr<PartEvidenceModel> PartEvidenceModel::Load(const std::string& given_path) {
  if (given_path.empty() || given_path == "none") {
    return InvalidArgument("part evidence model '{}': no model to load", given_path);
  }
  const std::string model_path = ResolvePartModelPath(given_path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(model_path, ec)) {
    return NotFound("part evidence model {}: no such file", model_path);
  }
  const std::string description_path = PartEvidenceDescriptionPath(model_path);
  StatusOr<std::string> text = ReadFileToString(description_path, kMaxDescriptionBytes);
  if (!text.ok()) {
    return Status(
        text.status().code(),
        fmt::format(
            "part evidence model {}: its description: {}", model_path, text.status().message()));
  }
  SILMOCAP_ASSIGN_OR_RETURN(const ModelDescription description,
                            ParseDescription(*text, description_path));
  auto impl = std::make_unique<Impl>();
  impl->path = model_path;
  impl->description = description;
  try {
    impl->net = cv::dnn::readNetFromONNX(model_path);
  } catch (const cv::Exception& e) {
    return DataLoss("part evidence model {}: OpenCV cannot read it: {}", model_path, e.what());
  }
  if (impl->net.empty())
    return DataLoss("part evidence model {}: OpenCV read no network", model_path);
  impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  PartEvidenceModel model(std::move(impl));
  // A blank crop through the network: the shape check, and the layers' one-time set-up done here
  // rather than on the first frame.
  const int channels = description.uses_silhouette ? 4 : 3;
  const std::vector<uint8_t> blank(
      static_cast<size_t>(description.input_size_px) * description.input_size_px * channels, 0);
  PartCrop crop;
  crop.size_px = crop.side_px = description.input_size_px;
  StatusOr<PartEvidence> probe = model.RunOnCrop(crop, blank);
  if (!probe.ok()) {
    return Status(probe.status().code(),
                  fmt::format("{} (the model does not match its description {})",
                              probe.status().message(),
                              description_path));
  }
  return model;
}

StatusOr<PartEvidence> PartEvidenceModel::Run(const ImageRgb8& image,
                                              const PixelBox& box,
                                              const ImageGray8* silhouette) {
  const ModelDescription& d = impl_->description;
  if (d.uses_silhouette && silhouette == nullptr) {
    return InvalidArgument(
        "part evidence model {}: takes the solver's silhouette as a fourth "
        "channel, and none was given",
        impl_->path);
  }
  SILMOCAP_ASSIGN_OR_RETURN(const PartCrop crop,
                            CropAroundBox(box, d.input_size_px, d.crop_margin));
  SILMOCAP_ASSIGN_OR_RETURN(const std::vector<uint8_t> pixels,
                            CropPixels(crop, image, d.uses_silhouette ? silhouette : nullptr));
  return RunOnCrop(crop, pixels);
}

StatusOr<PartEvidence> PartEvidenceModel::RunOnCrop(const PartCrop& crop,
                                                    const std::vector<uint8_t>& pixels) {
  const ModelDescription& d = impl_->description;
  const int channels = d.uses_silhouette ? 4 : 3;
  const int size = d.input_size_px;
  const int plane = size * size;
  if (crop.size_px != size || pixels.size() != static_cast<size_t>(plane) * channels) {
    return InvalidArgument(
        "part evidence model {}: a crop of {} bytes at {} px, expected {} px "
        "with {} channels",
        impl_->path,
        pixels.size(),
        crop.size_px,
        size,
        channels);
  }
  // Interleaved bytes -> planar floats 0..255 (the network normalises its input itself).
  const int dims[] = {1, channels, size, size};
  impl_->blob.create(4, dims, CV_32F);
  auto* blob = impl_->blob.ptr<float>();
  for (int i = 0; i < plane; ++i) {
    for (int c = 0; c < channels; ++c) blob[c * plane + i] = pixels[i * channels + c];
  }
  cv::Mat out, orientation;
  try {
    impl_->net.setInput(impl_->blob);
    if (d.has_orientation) {
      std::vector<cv::Mat> outs;
      impl_->net.forward(outs, std::vector<cv::String>{kMapsOutput, kOrientationOutput});
      out = outs[0];
      orientation = outs[1];
    } else {
      out = impl_->net.forward();
    }
  } catch (const cv::Exception& e) {
    return DataLoss("part evidence model {}: the network failed on a {}x{}x{} crop: {}",
                    impl_->path,
                    channels,
                    size,
                    size,
                    e.what());
  }
  const int m = d.map_size;
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != kOutputChannels || out.size[2] != m ||
      out.size[3] != m || out.type() != CV_32F) {
    std::string shape;
    for (int i = 0; i < out.dims; ++i) shape += fmt::format("{}{}", i ? "x" : "", out.size[i]);
    return DataLoss(
        "part evidence model {}: output {}, expected 1x{}x{}x{} (11 part logits and 15 "
        "joint heatmaps on its description's map_size)",
        impl_->path,
        shape,
        kOutputChannels,
        m,
        m);
  }
  PartEvidence e;
  e.crop = crop;
  e.map_size = m;
  if (d.has_orientation) {
    if (orientation.total() != kNumOrientations || orientation.type() != CV_32F) {
      return DataLoss("part evidence model {}: output `{}` has {} values, expected {}",
                      impl_->path,
                      kOrientationOutput,
                      orientation.total(),
                      kNumOrientations);
    }
    const auto* o = orientation.ptr<float>();
    const float top = *std::max_element(o, o + kNumOrientations);
    std::array<double, kNumOrientations> p{};
    double sum = 0.0;
    for (int k = 0; k < kNumOrientations; ++k) sum += p[k] = std::exp(o[k] - top);
    for (double& v : p) v /= sum;
    e.orientation = p;
  }
  const int cells = m * m;
  const auto* logits = out.ptr<float>();
  e.part_probabilities.resize(static_cast<size_t>(kNumPartLabels) * cells);
  for (int i = 0; i < cells; ++i) {
    float top = logits[i];
    for (int k = 1; k < kNumPartLabels; ++k) top = std::max(top, logits[k * cells + i]);
    float sum = 0.0f;
    for (int k = 0; k < kNumPartLabels; ++k) {
      const float p = std::exp(logits[k * cells + i] - top);
      e.part_probabilities[k * cells + i] = p;
      sum += p;
    }
    for (int k = 0; k < kNumPartLabels; ++k) e.part_probabilities[k * cells + i] /= sum;
  }
  const float* heat = logits + static_cast<size_t>(kNumPartLabels) * cells;
  e.joint_heatmaps.assign(heat, heat + static_cast<size_t>(kNumJoints) * cells);
  const double stride = static_cast<double>(size) / m;
  for (int j = 0; j < kNumJoints; ++j) {
    e.peaks[j] =
        FindPeak(e.joint_heatmaps.data() + static_cast<size_t>(j) * cells, m, stride, crop);
  }
  return e;
}

double PartEvidence::PartProbability(int label, const glm::dvec2& image_xy) const {
  SILMOCAP_CHECK(label >= 0 && label < kNumPartLabels);
  const glm::dvec2 c = crop.CropFromImage(image_xy);
  if (!InsideCrop(crop, c)) return label == 0 ? 1.0 : 0.0;
  const double stride = static_cast<double>(crop.size_px) / map_size;
  return SampleMap(part_probabilities.data() + static_cast<size_t>(label) * map_size * map_size,
                   map_size,
                   stride,
                   c);
}

double PartEvidence::JointHeat(Joint joint, const glm::dvec2& image_xy) const {
  const glm::dvec2 c = crop.CropFromImage(image_xy);
  if (!InsideCrop(crop, c)) return 0.0;
  const double stride = static_cast<double>(crop.size_px) / map_size;
  return SampleMap(joint_heatmaps.data() + static_cast<size_t>(Index(joint)) * map_size * map_size,
                   map_size,
                   stride,
                   c);
}

ImageGray8 PartEvidence::PartLabels(int width, int height) const {
  ImageGray8 out(width, height);
  const int x0 = std::max(0, crop.origin_x), y0 = std::max(0, crop.origin_y);
  const int x1 = std::min(width, crop.origin_x + crop.side_px);
  const int y1 = std::min(height, crop.origin_y + crop.side_px);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      int best = 0;
      double best_p = PartProbability(0, p);
      for (int k = 1; k < kNumPartLabels; ++k) {
        const double q = PartProbability(k, p);
        if (q > best_p) {
          best = k;
          best_p = q;
        }
      }
      out.at(x, y) = static_cast<uint8_t>(best);
    }
  }
  return out;
}

}  // namespace silmocap

// The committed part model (data/models/parts/): loading, its errors, its agreement with
// PyTorch and its determinism. Its accuracy on rendered test-suite frames is
// tests/part_evidence_e2e_test.cc.
#include "solver/evidence/part_evidence.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "core/option_table.h"

namespace silmocap {
namespace {

namespace fs = std::filesystem;

const std::string kModel = std::string(SILMOCAP_SOURCE_DIR) + "/data/models/parts/parts.onnx";

// A private folder holding a copy of the committed model, and its description as given.
fs::path ModelCopy(const std::string& name, const std::string& description) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("silmocap_part_evidence_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kModel, dir / "parts.onnx");
  if (!description.empty()) {
    std::ofstream(dir / "parts.json") << description;
  }
  return dir / "parts.onnx";
}

nlohmann::json Description() {
  return nlohmann::json::parse(ReadFileToString(PartEvidenceDescriptionPath(kModel)).value());
}

// The reference crop train_parts saved with the model, and the crop it stands for.
std::vector<uint8_t> ReferenceCrop(const nlohmann::json& d, PartCrop* crop) {
  const fs::path dir = fs::path(kModel).parent_path();
  const nlohmann::json& ref = d.at("reference");
  const ImageRgb8 rgb = ReadImageRgb((dir / ref.at("rgb").get<std::string>()).string()).value();
  const bool sil = d.at("input").at("channels").size() == 4;
  ImageGray8 silhouette;
  if (sil)
    silhouette = ReadImageGray((dir / ref.at("silhouette").get<std::string>()).string()).value();
  crop->size_px = crop->side_px = rgb.width;
  return CropPixels(*crop, rgb, sil ? &silhouette : nullptr).value();
}

TEST(PartEvidenceModel, LoadsTheCommittedModel) {
  StatusOr<PartEvidenceModel> model = PartEvidenceModel::Load(kModel);
  ASSERT_TRUE(model.ok()) << model.status().message();
  EXPECT_GE(model->input_size_px(), 64);
  EXPECT_GT(model->map_size(), 0);
  EXPECT_EQ(model->input_size_px() % model->map_size(), 0);
}

TEST(PartEvidenceModel, AMissingModelIsAnErrorNamingTheFile) {
  const StatusOr<PartEvidenceModel> model = PartEvidenceModel::Load("/no/such/dir/parts.onnx");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), StatusCode::kNotFound);
  EXPECT_NE(model.status().message().find("/no/such/dir/parts.onnx"), std::string::npos)
      << model.status().message();
}

TEST(PartEvidenceModel, AMissingDescriptionIsAnErrorNamingIt) {
  const fs::path model = ModelCopy("no_description", "");
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find((model.parent_path() / "parts.json").string()),
            std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, AFileOpenCvCannotReadIsAnErrorNamingIt) {
  const fs::path model = ModelCopy("corrupt", Description().dump());
  std::ofstream(model, std::ios::binary | std::ios::trunc) << "not an ONNX model";
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(loaded.status().message().find(model.string()), std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, AnOutputOfAnotherShapeIsAnErrorNamingTheFile) {
  nlohmann::json d = Description();
  d["output"]["map_size"] = d["output"]["map_size"].get<int>() / 2;
  const fs::path model = ModelCopy("wrong_map", d.dump());
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find(model.string()), std::string::npos);
  EXPECT_NE(loaded.status().message().find("expected 1x26x"), std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, AnInputOfAnotherShapeIsAnErrorNamingTheFile) {
  nlohmann::json d = Description();
  const bool four = d["input"]["channels"].size() == 4;
  d["input"]["channels"] =
      four ? nlohmann::json({"r", "g", "b"}) : nlohmann::json({"r", "g", "b", "silhouette"});
  const fs::path model = ModelCopy("wrong_channels", d.dump());
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find(model.string()), std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, ADescriptionWithOtherJointsIsAnErrorNamingIt) {
  nlohmann::json d = Description();
  std::swap(d["output"]["joints"][4], d["output"]["joints"][5]);  // the elbows swapped
  const fs::path model = ModelCopy("wrong_joints", d.dump());
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("parts.json: output.joints"), std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, MatchesPyTorchOnTheReferenceCrop) {
  const nlohmann::json d = Description();
  PartCrop crop;
  const std::vector<uint8_t> pixels = ReferenceCrop(d, &crop);
  PartEvidenceModel model = PartEvidenceModel::Load(kModel).value();
  const StatusOr<PartEvidence> e = model.RunOnCrop(crop, pixels);
  ASSERT_TRUE(e.ok()) << e.status().message();
  const int cells = e->map_size * e->map_size;
  const nlohmann::json& samples = d.at("reference").at("samples");
  ASSERT_GE(samples.size(), 100u);
  for (const nlohmann::json& s : samples) {
    // [channel, row, column, PyTorch's value]: channels 0..10 part probabilities, then heatmaps.
    const int c = s[0], y = s[1], x = s[2];
    const double expected = s[3];
    const double got = c < kNumPartLabels
                           ? e->part_probabilities[c * cells + y * e->map_size + x]
                           : e->joint_heatmaps[(c - kNumPartLabels) * cells + y * e->map_size + x];
    EXPECT_NEAR(got, expected, 1e-4) << "channel " << c << " at (" << x << ", " << y << ")";
  }
}

TEST(PartEvidenceModel, PeaksMatchPyTorchsOnTheReferenceCrop) {
  const nlohmann::json d = Description();
  PartCrop crop;  // origin 0, scale 1: crop pixels are image pixels
  const std::vector<uint8_t> pixels = ReferenceCrop(d, &crop);
  PartEvidenceModel model = PartEvidenceModel::Load(kModel).value();
  const PartEvidence e = model.RunOnCrop(crop, pixels).value();
  const nlohmann::json& peaks = d.at("reference").at("peaks");
  ASSERT_EQ(peaks.size(), static_cast<size_t>(kNumJoints));
  for (int j = 0; j < kNumJoints; ++j) {
    // [x, y, confidence] from train_parts' own peak search (argmax, then a parabola per axis).
    EXPECT_NEAR(e.peaks[j].image_xy.x, peaks[j][0].get<double>(), 0.01) << JointName(JointAt(j));
    EXPECT_NEAR(e.peaks[j].image_xy.y, peaks[j][1].get<double>(), 0.01) << JointName(JointAt(j));
    EXPECT_NEAR(e.peaks[j].confidence, peaks[j][2].get<double>(), 1e-4) << JointName(JointAt(j));
    EXPECT_NEAR(e.JointHeat(JointAt(j), e.peaks[j].image_xy), e.peaks[j].confidence, 0.1);
  }
}

TEST(PartEvidenceModel, OrientationMatchesPyTorchsOnTheReferenceCrop) {
  const nlohmann::json d = Description();
  PartCrop crop;
  const std::vector<uint8_t> pixels = ReferenceCrop(d, &crop);
  PartEvidenceModel model = PartEvidenceModel::Load(kModel).value();
  ASSERT_TRUE(model.has_orientation()) << "the committed model has the orientation head";
  const PartEvidence e = model.RunOnCrop(crop, pixels).value();
  ASSERT_TRUE(e.orientation.has_value());
  const nlohmann::json& expected = d.at("reference").at("orientation");
  ASSERT_EQ(expected.size(), static_cast<size_t>(kNumOrientations));
  double sum = 0.0;
  for (int k = 0; k < kNumOrientations; ++k) {
    EXPECT_NEAR((*e.orientation)[k], expected[k].get<double>(), 1e-4)
        << OrientationName(static_cast<BodyOrientation>(k));
    sum += (*e.orientation)[k];
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(PartEvidenceModel, ADescriptionWithOtherOrientationsIsAnErrorNamingIt) {
  nlohmann::json d = Description();
  std::swap(d["output"]["orientations"][0], d["output"]["orientations"][1]);
  const fs::path model = ModelCopy("wrong_orientations", d.dump());
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(model.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("parts.json: output.orientations"), std::string::npos)
      << loaded.status().message();
}

TEST(PartEvidenceModel, TheSameFrameGivesTheSameBytes) {
  const nlohmann::json d = Description();
  PartCrop crop;
  const std::vector<uint8_t> pixels = ReferenceCrop(d, &crop);
  PartEvidenceModel a = PartEvidenceModel::Load(kModel).value();
  PartEvidenceModel b = PartEvidenceModel::Load(kModel).value();
  const PartEvidence first = a.RunOnCrop(crop, pixels).value();
  const PartEvidence again = a.RunOnCrop(crop, pixels).value();
  const PartEvidence other = b.RunOnCrop(crop, pixels).value();
  EXPECT_EQ(first.part_probabilities, again.part_probabilities);
  EXPECT_EQ(first.joint_heatmaps, again.joint_heatmaps);
  EXPECT_EQ(first.part_probabilities, other.part_probabilities);
  EXPECT_EQ(first.joint_heatmaps, other.joint_heatmaps);
}

TEST(PartEvidenceModel, RunTakesTheSilhouetteOnlyWhenTheModelUsesIt) {
  PartEvidenceModel model = PartEvidenceModel::Load(kModel).value();
  const ImageRgb8 image(320, 240);
  const StatusOr<PartEvidence> e = model.Run(image, {100, 40, 60, 150}, nullptr);
  if (model.uses_silhouette()) {
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.status().message().find("silhouette"), std::string::npos);
  } else {
    ASSERT_TRUE(e.ok()) << e.status().message();
    EXPECT_EQ(e->crop.size_px, model.input_size_px());
  }
  const ImageGray8 wrong_size(100, 100);
  if (model.uses_silhouette()) {
    EXPECT_FALSE(model.Run(image, {100, 40, 60, 150}, &wrong_size).ok());
  }
  EXPECT_FALSE(model.Run(image, {100, 40, 0, 150}, nullptr).ok());  // an empty box
}

TEST(PartEvidence, MapsAreInImageCoordinatesThroughTheCrop) {
  PartEvidence e;
  e.crop.origin_x = 100;
  e.crop.origin_y = 50;
  e.crop.side_px = 40;
  e.crop.size_px = 8;
  e.map_size = 4;  // 4 x 4 cells of 2 crop px = 10 image px
  e.part_probabilities.assign(kNumPartLabels * 16, 0.0f);
  e.joint_heatmaps.assign(kNumJoints * 16, 0.0f);
  for (int i = 0; i < 16; ++i) e.part_probabilities[i] = 1.0f;  // background everywhere ...
  e.part_probabilities[5] = 0.0f;                               // ... but cell (1, 1): head
  e.part_probabilities[16 + 5] = 1.0f;
  // The centre of cell (1, 1) is image (115, 65).
  EXPECT_DOUBLE_EQ(e.PartProbability(1, {115.0, 65.0}), 1.0);
  EXPECT_DOUBLE_EQ(e.PartProbability(1, {120.0, 65.0}), 0.5);  // half-way to cell (2, 1)
  EXPECT_DOUBLE_EQ(e.PartProbability(0, {99.0, 65.0}), 1.0);   // outside the crop
  EXPECT_DOUBLE_EQ(e.PartProbability(1, {99.0, 65.0}), 0.0);
  const ImageGray8 labels = e.PartLabels(200, 100);
  EXPECT_EQ(labels.at(115, 65), 1);
  EXPECT_EQ(labels.at(105, 55), 0);
  EXPECT_EQ(labels.at(150, 65), 0);
}

TEST(PartEvidenceModel, TheDefaultModelIsFoundFromAnyWorkingDirectory) {
  // The default names the committed model relative to the repository root; from elsewhere it is
  // read from there, and a path that exists as given is taken as given.
  const PartEvidenceOptions o;
  const fs::path here = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const std::string resolved = ResolvePartModelPath(o.model);
  const StatusOr<PartEvidenceModel> loaded = PartEvidenceModel::Load(o.model);
  fs::current_path(here);
  EXPECT_EQ(fs::weakly_canonical(resolved), fs::weakly_canonical(kModel));
  EXPECT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(ResolvePartModelPath(kModel), kModel);
  EXPECT_EQ(ResolvePartModelPath("no/such/model.onnx"), "no/such/model.onnx");
}

TEST(PartEvidenceOptions, TheKeyIsSolverSequencePartEvidence) {
  PartEvidenceOptions o;
  EXPECT_TRUE(o.enabled()) << "on by default: the committed model";
  EXPECT_TRUE(PartEvidenceOptionsTable().Set(&o, "solver.sequence.part_evidence", "none").ok());
  EXPECT_FALSE(o.enabled());
  EXPECT_TRUE(PartEvidenceOptionsTable().Set(&o, "solver.sequence.part_evidence", kModel).ok());
  EXPECT_TRUE(o.enabled());
  EXPECT_TRUE(o.Validate().ok());
  const Status empty = PartEvidenceOptionsTable().Set(&o, "solver.sequence.part_evidence", "");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.message().find("solver.sequence.part_evidence"), std::string::npos);
}

}  // namespace
}  // namespace silmocap

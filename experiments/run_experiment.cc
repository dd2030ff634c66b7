#include "experiments/run_experiment.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/body_model.h"
#include "core/frame_records.h"
#include "core/image_io.h"
#include "core/progress.h"
#include "eval/metrics.h"
#include "eval/simulated_user.h"
#include "experiments/build_info.h"
#include "experiments/taylor_baseline.h"
#include "solver/frame_source.h"
#include "solver/lift3d.h"
#include "solver/solve_pipeline.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string SourceOr(const std::string& source_dir) {
  return source_dir.empty() ? SourceDir() : source_dir;
}

// A render folder is complete when its last-written file exists (the renderer writes
// sequence.json after all frames); the cache only ever holds folders renamed into place whole.
bool RenderComplete(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "truth.jsonl", ec) && fs::exists(dir / "sequence.json", ec);
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string CsvNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }

struct MethodRun {
  std::string name;
  std::vector<SolvedFrame> solved;
  InputCounts counts;
  UserInputs inputs;  // what the (simulated) user stated; written as inputs_<name>.yaml
  SequenceMetrics metrics;
  double lift_ms = 0.0;  // wall time of the 3D stage for this method
};

Json MethodJson(const MethodRun& m) {
  Json j;
  j["inputs"] = m.counts.total;
  j["inputs_breakdown"] = {{"orientation", m.counts.orientation},
                           {"directions", m.counts.directions},
                           {"joints", m.counts.joints}};
  for (const auto& [key, value] : Flatten(m.metrics)) {
    if (key == "inputs") continue;  // already the headline count above
    j[key] = NumberOrNull(value);
  }
  return j;
}

std::string SummaryMarkdown(const ExperimentConfig& config,
                            const std::vector<MethodRun>& methods,
                            int frames,
                            int keyframes,
                            const std::string& config_hash) {
  std::string md = fmt::format("# {}\n\n", config.name);
  md += fmt::format("Clip `{}` frames `{}`, {} frames, {} key frames; config hash `{}`.\n\n",
                    config.render.motion.path,
                    GetConfigValue(config, "motion.frames").value(),
                    frames,
                    keyframes,
                    config_hash);
  md +=
      "| method | inputs | 2D err median (% height) | MPJAE mean (deg) | MPJAE key frames (deg) "
      "| PA-MPJPE mean (% height) | PCK@0.05 |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const MethodRun& m : methods) {
    md += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.3f} |\n",
                      m.name,
                      m.counts.total,
                      m.metrics.all.joint2d_err_pct_height.median,
                      m.metrics.all.mpjae_deg.mean,
                      m.metrics.keyframes.mpjae_deg.mean,
                      m.metrics.all.pa_mpjpe_pct_height.mean,
                      m.metrics.all.pck_005);
  }
  if (config.paper.ours || config.paper.taylor) {
    md += fmt::format("\nThe paper (Sec. 4): ours {} inputs, Taylor {} inputs.\n",
                      config.paper.ours ? fmt::format("{}", *config.paper.ours) : "-",
                      config.paper.taylor ? fmt::format("{}", *config.paper.taylor) : "-");
  }
  return md;
}

}  // namespace

Status RunOptions::Validate() const {
  if (out_dir.empty()) return InvalidArgument("run: out_dir = \"\": must name a folder");
  return Status::Ok();
}

std::string ResolveDataPath(const std::string& path, const std::string& source_dir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  const fs::path alt = fs::path(SourceOr(source_dir)) / path;
  if (fs::exists(alt, ec)) return alt.string();
  return path;
}

StatusOr<std::string> EnsureRender(const ExperimentConfig& config,
                                   const std::string& cache_dir,
                                   const std::string& source_dir,
                                   bool show_progress,
                                   bool* was_cached) {
  const std::string source = SourceOr(source_dir);
  const fs::path root =
      cache_dir.empty() ? fs::path(source) / "results" / "cache" : fs::path(cache_dir);
  const fs::path final_dir = root / RenderHash(config);
  if (was_cached != nullptr) *was_cached = true;
  if (RenderComplete(final_dir)) return final_dir.string();
  if (was_cached != nullptr) *was_cached = false;
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) return Internal("render cache {}: cannot create: {}", root.string(), ec.message());
  // A private temporary folder per process: concurrent sweeps may render the same hash.
  const fs::path tmp = root / fmt::format("{}.tmp.{}", final_dir.filename().string(), getpid());
  fs::remove_all(tmp, ec);
  RenderOptions render = config.render;
  render.motion.path = ResolveDataPath(render.motion.path, source);
  if (!render.background.empty() && render.background != "procedural") {
    render.background = ResolveDataPath(render.background, source);
  }
  std::unique_ptr<Progress> bar;
  if (show_progress) bar = std::make_unique<Progress>("render " + config.name, 0);
  StatusOr<RenderSummary> rendered = RenderSequence(
      render,
      tmp.string(),
      [&bar](int done, int /*total*/) {
        if (bar) bar->Update(done);
      },
      Provenance());
  if (bar) bar->Finish();
  if (!rendered.ok()) {
    fs::remove_all(tmp, ec);
    return rendered.status();
  }
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    // Another process renamed the same render into place first: keep theirs, drop ours.
    fs::remove_all(tmp, ec);
    if (!RenderComplete(final_dir)) {
      return Internal("render cache {}: could not move the render into place", final_dir.string());
    }
  }
  return final_dir.string();
}

StatusOr<RunResult> RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  SILMOCAP_RETURN_IF_ERROR(config.Validate());
  const std::string source = SourceOr(options.source_dir);
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return Internal("run: cannot create {}: {}", options.out_dir, ec.message());

  RunResult result;
  result.out_dir = options.out_dir;
  SILMOCAP_ASSIGN_OR_RETURN(
      result.render_dir,
      EnsureRender(
          config, options.cache_dir, source, options.show_progress, &result.render_cached));
  const fs::path render_dir(result.render_dir);
  SILMOCAP_ASSIGN_OR_RETURN(std::vector<FrameTruth> truth,
                            ReadTruthFile((render_dir / "truth.jsonl").string()));
  // The body the renderer drew: the truth the metrics measure against.
  const BodyDimensions true_body = RenderBody(config.render);

  const SolverOptions& solver = config.solver;

  // 2D pass once, scoring each silhouette against the true mask as it streams by.
  SILMOCAP_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> source_frames,
                            FrameSource::Open((render_dir / "frames").string()));
  std::vector<MaskScores> mask_scores;
  Status observer_status;
  std::unique_ptr<Progress> bar;
  if (options.show_progress) {
    bar = std::make_unique<Progress>("solve " + config.name, static_cast<int64_t>(truth.size()));
  }
  StatusOr<std::vector<Frame2d>> frames2d_or = Solve2dSequence(
      *source_frames,
      solver,
      [&bar](int done) {
        if (bar) bar->Update(done);
      },
      [&](int frame, const ImageGray8& silhouette, const Frame2d&) {
        if (!observer_status.ok()) return;
        StatusOr<ImageGray8> mask =
            ReadImageGray((render_dir / "masks" / fmt::format("{:06d}.png", frame)).string());
        if (!mask.ok()) {
          observer_status = mask.status();
          return;
        }
        // A frame without a performer comes with an empty (0x0) silhouette: it found nothing,
        // which scores as an all-background mask of the frame's size.
        StatusOr<MaskScores> scores =
            silhouette.width == 0 && silhouette.height == 0
                ? CompareMasks(ImageGray8(mask->width, mask->height), *mask)
                : CompareMasks(silhouette, *mask);
        if (!scores.ok()) {
          observer_status = scores.status();
          return;
        }
        mask_scores.push_back(*scores);
      });
  if (bar) bar->Finish();
  if (!frames2d_or.ok()) return frames2d_or.status();
  SILMOCAP_RETURN_IF_ERROR(observer_status);
  std::vector<Frame2d> frames2d = std::move(frames2d_or).value();
  if (frames2d.size() != truth.size()) {
    return DataLoss("render {}: {} frames but {} truth records",
                    render_dir.string(),
                    frames2d.size(),
                    truth.size());
  }
  const std::vector<int> keyframe_indices = SelectKeyframes(frames2d, config.keyframes);
  if (keyframe_indices.empty()) {
    return FailedPrecondition("run {}: no key frame has a performer (keyframes = {})",
                              config.name,
                              KeyframeSpecString(config.keyframes));
  }
  std::vector<int> key_frames;
  for (int i : keyframe_indices) key_frames.push_back(frames2d[i].frame);

  SimulatedUserOptions user;
  user.foreshortening_threshold = config.user.foreshortening_threshold;
  user.occlusion_tolerance = config.user.occlusion_tolerance;
  // The user's orientation and direction statements depend only on the truth at the key frames.
  InputCounts statement_counts;
  SILMOCAP_ASSIGN_OR_RETURN(
      UserInputs statements,
      SimulateUserWithoutCorrections(truth, key_frames, user, &statement_counts));
  // Fit2dOptions::orientation_prior: the orientation the user states (known only now, after the
  // key frames) is applied to the finished 2D fits, as Solve2dSequence does for `solve --inputs`.
  for (Frame2d& f : frames2d) {
    if (f.status == "ok")
      ApplyOrientationPrior(statements.OrientationAt(f.frame), solver.fit2d, &f.pose);
  }
  MetricsOptions metrics_options;
  metrics_options.foreshortening_threshold = config.user.foreshortening_threshold;

  std::vector<MethodRun> methods(3);
  methods[0].name = "ours_auto";
  methods[1].name = "ours";
  methods[2].name = "taylor";

  // ours_auto: orientation + directions only (Sec. 3.4), automatic 2D joints everywhere.
  {
    auto t0 = std::chrono::steady_clock::now();
    UserInputs inputs = statements;
    methods[0].counts = statement_counts;
    SILMOCAP_ASSIGN_OR_RETURN(methods[0].solved,
                              Lift3dSequence(frames2d, keyframe_indices, inputs, solver));
    methods[0].inputs = std::move(inputs);
    methods[0].lift_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  // ours: the simulated user also corrects joints the automatic 2D pass got wrong (Sec. 4,
  // "highly occluded parts"). The user judges the automatic joints with the sides the solver
  // gives them (PerformerSidedForLift, from the user's orientation and directions, the same as
  // ours_auto's): a person corrects the model the solver shows. Judging them with the true sides
  // instead left uncorrected joints on the other side once the lift relabelled them (in the
  // profile classes the estimated yaw can fall on the other side of 90 degrees).
  {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<Pose2d> automatic;
    automatic.reserve(keyframe_indices.size());
    for (int i : keyframe_indices) {
      if (frames2d[i].status == "ok") {
        StatusOr<Pose2d> sided = PerformerSidedForLift(
            frames2d[i].pose, statements.At(frames2d[i].frame), solver.lift3d);
        if (sided.ok()) {
          automatic.push_back(std::move(*sided));
          continue;
        }
      }
      // No pose the lift would use (no performer, or a degenerate fit; the lift skips or fails
      // this key frame): the user is scored on the fit as it is, with the true sides.
      const FrameTruth& t = truth[i];
      automatic.push_back(
          ToPerformerSided(frames2d[i].pose, t.orientation, t.params.torso_yaw_deg()));
    }
    SILMOCAP_ASSIGN_OR_RETURN(
        UserInputs inputs,
        SimulateUser(truth, key_frames, automatic, true_body, user, &methods[1].counts));
    SILMOCAP_ASSIGN_OR_RETURN(methods[1].solved,
                              Lift3dSequence(frames2d, keyframe_indices, inputs, solver));
    methods[1].inputs = std::move(inputs);
    methods[1].lift_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  // taylor: clicks on every key frame, same lift and interpolation.
  {
    auto t0 = std::chrono::steady_clock::now();
    TaylorClickOptions clicks;
    clicks.click_noise_px = config.user.click_noise_px;
    clicks.seed = config.user.seed;
    clicks.foreshortening_threshold = config.user.foreshortening_threshold;
    SILMOCAP_ASSIGN_OR_RETURN(
        TaylorBaselineResult taylor,
        RunTaylorBaseline(frames2d, keyframe_indices, truth, true_body, clicks, solver));
    methods[2].solved = std::move(taylor.solved);
    methods[2].counts = taylor.counts;
    methods[2].inputs = std::move(taylor.inputs);
    methods[2].lift_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  const int baseline_inputs = methods[2].counts.total;
  for (MethodRun& m : methods) {
    SILMOCAP_ASSIGN_OR_RETURN(m.metrics,
                              ComputeSequenceMetrics(truth, m.solved, true_body, metrics_options));
    if (m.name != "taylor") AddSilhouetteScores(mask_scores, &m.metrics);
    SetUserInputs(m.counts, baseline_inputs, &m.metrics);
  }

  // ---- Outputs (each file atomic). ----
  const fs::path out(options.out_dir);
  const std::string config_hash = ConfigHash(config);
  SILMOCAP_RETURN_IF_ERROR(
      WriteResolvedConfig(config, source, (out / "config.resolved.yaml").string()));

  std::string csv;
  {
    const std::vector<std::pair<std::string, double>> header =
        Flatten(methods[0].metrics.frames.at(0));
    csv = "method,status";
    for (const auto& [k, v] : header) csv += "," + k;
    csv += "\n";
    for (const MethodRun& m : methods) {
      for (const FrameMetrics& f : m.metrics.frames) {
        csv += m.name + "," + f.status;
        for (const auto& [k, v] : Flatten(f)) csv += "," + CsvNumber(v);
        csv += "\n";
      }
    }
  }
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic((out / "frames.csv").string(), csv));

  Json summary;
  summary["name"] = config.name;
  summary["config_hash"] = config_hash;
  summary["frames"] = static_cast<int>(truth.size());
  summary["keyframes"] = static_cast<int>(keyframe_indices.size());
  summary["keyframe_list"] = key_frames;
  summary["input_ratio"] = NumberOrNull(
      baseline_inputs > 0 ? static_cast<double>(methods[1].counts.total) / baseline_inputs : NAN);
  if (config.paper.ours || config.paper.taylor) {
    Json paper;
    if (config.paper.ours) paper["ours"] = *config.paper.ours;
    if (config.paper.taylor) paper["taylor"] = *config.paper.taylor;
    if (config.paper.ours && config.paper.taylor && *config.paper.taylor > 0) {
      paper["input_ratio"] = static_cast<double>(*config.paper.ours) / *config.paper.taylor;
    }
    summary["paper"] = paper;
  }
  Json methods_json;
  for (const MethodRun& m : methods) {
    Json mj = MethodJson(m);
    // Solver time per frame of the method: the shared 2D pass (not for the baseline, whose 2D
    // input is the user's clicks) plus this method's lift, over all frames.
    double time_2d_ms = 0.0;
    for (const Frame2d& f : frames2d) time_2d_ms += f.time_ms;
    const double n = std::max<size_t>(1, frames2d.size());
    mj["time_ms_per_frame"] = ((m.name == "taylor" ? 0.0 : time_2d_ms) + m.lift_ms) / n;
    methods_json[m.name] = mj;
  }
  summary["methods"] = methods_json;
  summary["render_hash"] = RenderHash(config);
  summary["time_total_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SILMOCAP_RETURN_IF_ERROR(
      WriteFileAtomic((out / "summary.json").string(), summary.dump(2) + "\n"));
  // The simulated users' inputs, in the file format a real user writes (`solve --inputs`), so a
  // run's input counts can be inspected and replayed.
  for (const MethodRun& m : methods) {
    SILMOCAP_RETURN_IF_ERROR(m.inputs.WriteYaml((out / ("inputs_" + m.name + ".yaml")).string()));
  }
  SILMOCAP_RETURN_IF_ERROR(
      WriteFileAtomic((out / "summary.md").string(),
                      SummaryMarkdown(config,
                                      methods,
                                      static_cast<int>(truth.size()),
                                      static_cast<int>(keyframe_indices.size()),
                                      config_hash)));

  // Solver outputs of `ours` (poses.jsonl, motion.bvh; overlays on request).
  SILMOCAP_RETURN_IF_ERROR(source_frames->Rewind());
  // The rendered rate (after resampling and step) is in sequence.json; fall back to the config.
  double fps =
      config.render.motion.fps > 0 ? config.render.motion.fps / config.render.motion.step : 25.0;
  if (StatusOr<std::string> seq = ReadFileToString((render_dir / "sequence.json").string());
      seq.ok()) {
    const Json j = Json::parse(*seq, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("fps") && j["fps"].is_number() && j["fps"].get<double>() > 0) {
      fps = j["fps"].get<double>();
    }
  }
  SILMOCAP_RETURN_IF_ERROR(WriteSolveOutputs(*source_frames,
                                             frames2d,
                                             methods[1].solved,
                                             solver,
                                             fps,
                                             out.string(),
                                             options.write_overlays));

  result.frames = static_cast<int>(truth.size());
  result.keyframes = static_cast<int>(keyframe_indices.size());
  for (const MethodRun& m : methods) {
    result.methods.push_back(
        {m.name, m.counts.total, m.metrics.all.mpjae_deg.mean, m.metrics.keyframes.mpjae_deg.mean});
  }
  result.input_ratio =
      summary["input_ratio"].is_null() ? NAN : summary["input_ratio"].get<double>();
  return result;
}

}  // namespace silmocap

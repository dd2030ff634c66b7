// `silmocap solve INPUT --out DIR ...`: the paper's method on a video or a folder of frames.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/frame_records.h"
#include "core/progress.h"
#include "core/user_inputs.h"
#include "experiments/build_info.h"
#include "experiments/commands.h"
#include "experiments/solver_keys.h"
#include "solver/solve_pipeline.h"
#include "solver/tracked_solve.h"

namespace silmocap {
namespace {

struct SolveArgs {
  std::string input;
  std::string out_dir;
  std::string inputs_file;
  std::string keyframes;
  std::string performer;
  std::vector<std::string> sets;
  bool no_overlays = false;
  double fps = 0.0;
};

// The BVH's frame rate: --fps, else the video's own (OpenCV's container value, only used as a
// rate, never to count frames), else 25 for a folder of frames.
double ResolveFps(const SolveArgs& args) {
  if (args.fps > 0.0) return args.fps;
  if (std::filesystem::is_directory(args.input)) return 25.0;
  const double fps = VideoFrameRate(args.input);
  return fps > 0.0 ? fps : 25.0;
}

// solve.json: what was run, with which options, from which tree (no timings, so that equal
// inputs give a byte-identical file).
nlohmann::ordered_json SolveJson(const SolveArgs& args,
                                 const SolverOptions& options,
                                 double fps,
                                 size_t frames) {
  nlohmann::ordered_json j;
  j["input"] = args.input;
  j["inputs_file"] = args.inputs_file;
  j["fps"] = fps;
  j["frames"] = frames;
  nlohmann::ordered_json opts;
  for (const auto& [k, v] : ListSolverOptions(options)) opts[k] = v;
  j["options"] = opts;
  j["git_revision"] = GitRevision(SourceDir());
  nlohmann::ordered_json libs;
  for (const auto& [name, version] : LibraryVersions()) libs[name] = version;
  j["libraries"] = libs;
  return j;
}

// --performer all: each performer into DIR/performers/ID/, the tracks into solve.json.
Status FinishAllPerformers(const SolveArgs& args,
                           FrameSource& source,
                           const TrackedSolve2d& tracked,
                           const SolverOptions& options,
                           double fps) {
  SILMOCAP_RETURN_IF_ERROR(WriteAllPerformers(source, tracked, options, fps, args.out_dir));
  nlohmann::ordered_json j = SolveJson(args, options, fps, tracked.track_frames.size());
  j["input_notes"] = source.notes();
  j["tracking"] = nlohmann::ordered_json::parse(TrackingReportJson(tracked, options.performer));
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic(
      (std::filesystem::path(args.out_dir) / "solve.json").string(), j.dump(2) + "\n"));
  std::printf("silmocap solve: %zu frames, %zu performers -> %s/performers/\n",
              tracked.track_frames.size(),
              tracked.performers.size(),
              args.out_dir.c_str());
  return Status::Ok();
}

Status RunSolve(const SolveArgs& args) {
  SolverOptions options;
  if (!args.keyframes.empty())
    SILMOCAP_RETURN_IF_ERROR(SetSolverOption(&options, "keyframes", args.keyframes));
  if (!args.performer.empty())
    SILMOCAP_RETURN_IF_ERROR(
        SetSolverOption(&options, "performer", args.performer).WithContext("--performer"));
  for (const std::string& kv : args.sets) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) return InvalidArgument("--set '{}': expected key=value", kv);
    SILMOCAP_RETURN_IF_ERROR(SetSolverOption(&options, kv.substr(0, eq), kv.substr(eq + 1)));
  }
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  UserInputs inputs;
  if (!args.inputs_file.empty()) {
    SILMOCAP_ASSIGN_OR_RETURN(inputs, UserInputs::ReadYaml(args.inputs_file));
  }
  if (args.fps < 0.0)
    return InvalidArgument("--fps = {}: must be > 0 (or 0 = automatic)", args.fps);
  SILMOCAP_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> source, FrameSource::Open(args.input));
  const double fps = ResolveFps(args);

  const bool all = options.performer.mode == PerformerMode::kAll;
  if (all && inputs.CountInputs() > 0) {
    return InvalidArgument(
        "--inputs {}: user inputs describe one performer; with --performer all there are "
        "several (solve one with --performer ID to use them)",
        args.inputs_file);
  }
  TrackedSolve2d tracked;
  {
    Progress progress("solve 2D (tracking, fit)", 0);
    // The user's orientation statements are the 2D fit's prior (Fit2dOptions::orientation_prior).
    SILMOCAP_ASSIGN_OR_RETURN(
        tracked,
        SolveTracked2d(
            *source, options, [&](int done) { progress.Update(done); }, &inputs));
    progress.Finish();
  }
  // Skipped files, a truncated video: known once the input has been read.
  for (const std::string& note : source->notes()) std::fprintf(stderr, "%s\n", note.c_str());
  std::error_code dir_ec;
  std::filesystem::create_directories(args.out_dir, dir_ec);
  SILMOCAP_RETURN_IF_ERROR(
      WriteTracksJsonl(tracked, (std::filesystem::path(args.out_dir) / "tracks.jsonl").string()));
  if (all) return FinishAllPerformers(args, *source, tracked, options, fps);
  const std::vector<Frame2d> frames = tracked.performers[0].frames;
  std::vector<int> keys = SelectKeyframes(frames, options.keyframes);
  // The inputs must name frames of this input; a frame where the user placed joints is
  // reconstructed as a key frame (otherwise those joints would go unused without a word).
  for (const KeyframeInput& entry : inputs.entries()) {
    if (entry.frame < 0 || entry.frame >= static_cast<int>(frames.size())) {
      return OutOfRange("{}: an entry for frame {} is outside the input (frames 0..{})",
                        args.inputs_file,
                        entry.frame,
                        static_cast<int>(frames.size()) - 1);
    }
    if (!entry.joints_px.empty() && frames[entry.frame].status == "ok") keys.push_back(entry.frame);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  SILMOCAP_ASSIGN_OR_RETURN(const std::vector<SolvedFrame> solved,
                            Lift3dSequence(frames, keys, inputs, options));
  SILMOCAP_RETURN_IF_ERROR(
      WriteSolveOutputs(*source, frames, solved, options, fps, args.out_dir, !args.no_overlays));

  int no_performer = 0;
  double fit_ms = 0.0;
  for (const Frame2d& f : frames) {
    no_performer += f.status == "no_performer" ? 1 : 0;
    fit_ms += f.time_ms;
  }
  // solve.json: what was run, with which options, from which tree (no timings, so that equal
  // inputs give a byte-identical file).
  nlohmann::ordered_json j;
  j["input"] = args.input;
  j["inputs_file"] = args.inputs_file;
  j["user_inputs"] = inputs.CountInputs();
  j["fps"] = fps;
  j["frames"] = frames.size();
  j["no_performer_frames"] = no_performer;
  j["input_notes"] = source->notes();
  j["tracking"] = nlohmann::ordered_json::parse(TrackingReportJson(tracked, options.performer));
  j["keyframes"] = keys;
  nlohmann::ordered_json opts;
  for (const auto& [k, v] : ListSolverOptions(options)) opts[k] = v;
  j["options"] = opts;
  j["git_revision"] = GitRevision(SourceDir());
  nlohmann::ordered_json libs;
  for (const auto& [name, version] : LibraryVersions()) libs[name] = version;
  j["libraries"] = libs;
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic(
      (std::filesystem::path(args.out_dir) / "solve.json").string(), j.dump(2) + "\n"));
  std::printf(
      "silmocap solve: %zu frames (%d without performer), %zu key frames, 2D pass %.1f ms/frame -> "
      "%s\n",
      frames.size(),
      no_performer,
      keys.size(),
      frames.empty() ? 0.0 : fit_ms / frames.size(),
      args.out_dir.c_str());
  return Status::Ok();
}

}  // namespace

void AddSolveCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd = app.add_subcommand(
      "solve", "3D motion from a single-view video or a folder of frames (the paper's method)");
  cmd->add_option("input", args->input, "video file or folder of frames")->required();
  cmd->add_option("--out", args->out_dir, "output directory")->required();
  cmd->add_option("--inputs", args->inputs_file, "user inputs (YAML, see core/user_inputs.h)");
  cmd->add_option("--keyframes", args->keyframes, "every:K | list:A,B,... | auto[:W]");
  cmd->add_option("--performer",
                  args->performer,
                  "auto (longest-lived upright moving track) | ID | X,Y (track under that pixel) "
                  "| all (every track of performer.min_track_frames frames, into "
                  "DIR/performers/ID/)");
  cmd->add_option(
      "--set", args->sets, "solver option key=value (repeatable), e.g. fit2d.angle_divisions=8");
  cmd->add_flag("--no-overlays", args->no_overlays, "skip overlays/ and contact_sheet.png");
  cmd->add_option("--fps", args->fps, "BVH frame rate (default: the video's, 25 for a folder)");
  cmd->callback([args, exit_code]() {
    Status s = RunSolve(*args);
    if (!s.ok()) {
      std::fprintf(stderr, "silmocap solve: %s\n", s.message().c_str());
      *exit_code = 2;
      return;
    }
    *exit_code = 0;
  });
}

}  // namespace silmocap

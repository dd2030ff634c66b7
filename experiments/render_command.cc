// `silmocap render`: renders a BVH clip with the cylinder body into DIR (synth/render_sequence.h).
// Every argument is taken as text and parsed here, so that any bad value (including a number
// that does not parse) gives "silmocap render: <message>" on stderr and exit code 2, instead of
// a generic parser error.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/progress.h"
#include "core/text_parse.h"
#include "experiments/build_info.h"
#include "experiments/commands.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace {

struct RenderArgs {
  std::string motion;
  std::string out;
  std::string frames;
  std::string fps;
  std::string camera = "orthographic";
  std::string size = "640x480";
  std::string background = "procedural";
  std::string noise = "0";
  std::string seed = "1";
  std::string azimuth = "90";
  std::string perturb = "0";
  std::string flicker = "0";
  std::string supersampling = "1";
  std::string threads = "0";
  bool shadow = false;
};

Status ParseDouble(const std::string& flag, const std::string& text, double* out) {
  if (!ParseFiniteDouble(text, out)) return InvalidArgument("{} '{}': not a number", flag, text);
  return Status::Ok();
}

template <typename Int>
Status ParseInt(const std::string& flag, const std::string& text, Int* out) {
  if (!ParseInteger(text, out)) return InvalidArgument("{} '{}': not an integer", flag, text);
  return Status::Ok();
}

// "WxH" with both in [1, 16384].
Status ParseSize(const std::string& text, int* w, int* h) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) {
    return InvalidArgument("--size '{}': expected WxH, e.g. 640x480", text);
  }
  if (!ParseInt("--size", text.substr(0, x), w).ok() ||
      !ParseInt("--size", text.substr(x + 1), h).ok()) {
    return InvalidArgument("--size '{}': expected WxH with integer W and H, e.g. 640x480", text);
  }
  if (*w < 1 || *h < 1 || *w > 16384 || *h > 16384) {
    return InvalidArgument("--size '{}': width and height must be in [1, 16384]", text);
  }
  return Status::Ok();
}

StatusOr<RenderOptions> ToOptions(const RenderArgs& a) {
  RenderOptions o;
  if (a.motion.empty()) return InvalidArgument("--motion: a BVH file is required");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(a.motion, ec)) {
    return NotFound("--motion {}: no such file", a.motion);
  }
  if (a.out.empty()) return InvalidArgument("--out: an output directory is required");
  o.motion.path = a.motion;
  if (!a.frames.empty()) {
    SILMOCAP_RETURN_IF_ERROR(
        ParseFrameRange(a.frames, &o.motion.start, &o.motion.end, &o.motion.step)
            .WithContext("--frames"));
  }
  if (!a.fps.empty()) {
    SILMOCAP_RETURN_IF_ERROR(ParseDouble("--fps", a.fps, &o.motion.fps));
    if (!(o.motion.fps > 0.0)) return InvalidArgument("--fps {}: must be > 0", a.fps);
  }
  auto type = ParseCameraType(a.camera);
  if (!type.ok()) return type.status().WithContext("--camera");
  o.camera.type = *type;
  SILMOCAP_RETURN_IF_ERROR(ParseSize(a.size, &o.camera.width_px, &o.camera.height_px));
  o.background = a.background == "procedural" ? std::string() : a.background;
  if (!o.background.empty() && !std::filesystem::is_regular_file(o.background, ec)) {
    return NotFound("--background {}: no such file (or use 'procedural')", a.background);
  }
  SILMOCAP_RETURN_IF_ERROR(ParseDouble("--noise", a.noise, &o.noise_sigma));
  SILMOCAP_RETURN_IF_ERROR(ParseInt("--seed", a.seed, &o.seed));
  o.provenance = Provenance();
  SILMOCAP_RETURN_IF_ERROR(ParseDouble("--azimuth", a.azimuth, &o.camera.azimuth_deg));
  SILMOCAP_RETURN_IF_ERROR(ParseDouble("--perturb", a.perturb, &o.body_perturb));
  SILMOCAP_RETURN_IF_ERROR(ParseDouble("--flicker", a.flicker, &o.flicker));
  SILMOCAP_RETURN_IF_ERROR(ParseInt("--supersampling", a.supersampling, &o.supersampling));
  SILMOCAP_RETURN_IF_ERROR(ParseInt("--threads", a.threads, &o.threads));
  o.shadow = a.shadow;
  SILMOCAP_RETURN_IF_ERROR(o.Validate());
  return o;
}

int RunRender(const RenderArgs& args) {
  auto options = ToOptions(args);
  if (!options.ok()) {
    std::fprintf(stderr, "silmocap render: %s\n", options.status().message().c_str());
    return 2;
  }
  std::unique_ptr<Progress> progress;
  auto on_frame = [&](int done, int total) {
    if (!progress) progress = std::make_unique<Progress>("render", total);
    progress->Update(done);
  };
  auto summary = RenderSequence(*options, args.out, on_frame);
  if (progress) progress->Finish();
  if (!summary.ok()) {
    std::fprintf(stderr, "silmocap render: %s\n", summary.status().message().c_str());
    return 2;
  }
  for (const std::string& note : summary->notes) std::fprintf(stderr, "%s\n", note.c_str());
  const std::string& d = summary->out_dir;
  std::printf(
      "silmocap render: %d frames at %.3g fps in %.1f s -> frames %s/frames/, masks %s/masks/, "
      "parts %s/parts/; ground truth %s/truth.jsonl and %s/sequence.json\n",
      summary->frames,
      summary->fps,
      summary->seconds,
      d.c_str(),
      d.c_str(),
      d.c_str(),
      d.c_str(),
      d.c_str());
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render", "Render a BVH clip with the 10-cylinder body: frames, masks, parts, ground truth");
  cmd->add_option("--motion", args->motion, "BVH motion file (e.g. data/mocap/131_01.bvh)");
  cmd->add_option("--out", args->out, "output directory");
  cmd->add_option(
      "--frames", args->frames, "START:END:STEP at the (resampled) rate, END exclusive");
  cmd->add_option("--fps", args->fps, "resample the clip to this rate first");
  cmd->add_option("--camera", args->camera, "orthographic | perspective")->capture_default_str();
  cmd->add_option("--size", args->size, "image size WxH")->capture_default_str();
  cmd->add_option("--background", args->background, "image file or 'procedural'")
      ->capture_default_str();
  cmd->add_option("--noise", args->noise, "Gaussian sensor noise sigma (8-bit levels)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of noise, flicker, texture, body perturbation")
      ->capture_default_str();
  cmd->add_option("--azimuth",
                  args->azimuth,
                  "camera azimuth (deg): 0 = in front of the performer, 90 = at their left")
      ->capture_default_str();
  cmd->add_option("--perturb", args->perturb, "body proportion perturbation fraction [0, 0.5)")
      ->capture_default_str();
  cmd->add_option("--flicker", args->flicker, "per-frame illumination gain jitter [0, 0.5]")
      ->capture_default_str();
  cmd->add_option("--supersampling", args->supersampling, "colour rays per pixel per axis [1, 4]")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str();
  cmd->add_flag("--shadow", args->shadow, "cast the body's shadow on the ground / backdrop");
  cmd->callback([args, exit_code]() { *exit_code = RunRender(*args); });
}

}  // namespace silmocap

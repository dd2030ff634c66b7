#include "experiments/config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>

#include <yaml-cpp/yaml.h>

#include "core/camera.h"
#include "core/frame_records.h"
#include "core/text_parse.h"
#include "experiments/build_info.h"
#include "experiments/solver_keys.h"
#include "synth/motion_source.h"

namespace silmocap {
namespace {

// ---- Scalar parsing: every failure says what was expected (the caller adds key and value). ----

Status ParseDouble(const std::string& text, double* out) {
  if (!ParseFiniteDouble(text, out)) return InvalidArgument("expected a finite number");
  return Status::Ok();
}

Status ParseInt(const std::string& text, int* out) {
  if (!ParseInteger(text, out)) return InvalidArgument("expected a 32-bit integer");
  return Status::Ok();
}

Status ParseBool(const std::string& text, bool* out) {
  if (!ParseBoolean(text, out)) return InvalidArgument("expected true or false");
  return Status::Ok();
}

std::string FormatDouble(double v) { return fmt::format("{}", v); }

// ---- The key registry: one row per config key, in canonical (resolved-file) order. ----

struct KeyDef {
  const char* key;
  std::function<std::string(const ExperimentConfig&)> get;
  // Returns the violated constraint (without key and value) on error.
  std::function<Status(ExperimentConfig*, const std::string&)> set;
};

Status RequireRange(bool ok, const char* constraint) {
  return ok ? Status::Ok() : InvalidArgument("{}", constraint);
}

KeyDef DoubleKey(const char* key,
                 std::function<double&(ExperimentConfig*)> ref,
                 std::function<double(const ExperimentConfig&)> read,
                 std::function<bool(double)> valid,
                 const char* constraint) {
  return KeyDef{key,
                [read](const ExperimentConfig& c) { return FormatDouble(read(c)); },
                [ref, valid, constraint](ExperimentConfig* c, const std::string& text) {
                  double v = 0;
                  SILMOCAP_RETURN_IF_ERROR(ParseDouble(text, &v));
                  SILMOCAP_RETURN_IF_ERROR(RequireRange(valid(v), constraint));
                  ref(c) = v;
                  return Status::Ok();
                }};
}

// Shorthand for a double member reached through an accessor lambda.
#define SILMOCAP_DOUBLE_KEY(NAME, EXPR, VALID, CONSTRAINT)    \
  DoubleKey(                                                  \
      NAME,                                                   \
      [](ExperimentConfig* c) -> double& { return c->EXPR; }, \
      [](const ExperimentConfig& c) { return c.EXPR; },       \
      [](double v) { return VALID; },                         \
      CONSTRAINT)

KeyDef IntKey(const char* key,
              std::function<int&(ExperimentConfig*)> ref,
              std::function<int(const ExperimentConfig&)> read,
              std::function<bool(int)> valid,
              const char* constraint) {
  return KeyDef{key,
                [read](const ExperimentConfig& c) { return fmt::format("{}", read(c)); },
                [ref, valid, constraint](ExperimentConfig* c, const std::string& text) {
                  int v = 0;
                  SILMOCAP_RETURN_IF_ERROR(ParseInt(text, &v));
                  SILMOCAP_RETURN_IF_ERROR(RequireRange(valid(v), constraint));
                  ref(c) = v;
                  return Status::Ok();
                }};
}

KeyDef SeedKey(const char* key,
               std::function<uint64_t&(ExperimentConfig*)> ref,
               std::function<uint64_t(const ExperimentConfig&)> read) {
  return KeyDef{key,
                [read](const ExperimentConfig& c) { return fmt::format("{}", read(c)); },
                [ref](ExperimentConfig* c, const std::string& text) {
                  long long v = 0;
                  if (!ParseInteger(text, &v)) return InvalidArgument("expected an integer");
                  SILMOCAP_RETURN_IF_ERROR(RequireRange(v >= 0, "must be an integer >= 0"));
                  ref(c) = static_cast<uint64_t>(v);
                  return Status::Ok();
                }};
}

const std::vector<KeyDef>& Registry() {
  static const std::vector<KeyDef> keys = [] {
    std::vector<KeyDef> k;
    k.push_back({"name",
                 [](const ExperimentConfig& c) { return c.name; },
                 [](ExperimentConfig* c, const std::string& v) {
                   SILMOCAP_RETURN_IF_ERROR(RequireRange(!v.empty(), "must not be empty"));
                   c->name = v;
                   return Status::Ok();
                 }});
    k.push_back({"motion.path",
                 [](const ExperimentConfig& c) { return c.render.motion.path; },
                 [](ExperimentConfig* c, const std::string& v) {
                   SILMOCAP_RETURN_IF_ERROR(RequireRange(!v.empty(), "must name a BVH file"));
                   c->render.motion.path = v;
                   return Status::Ok();
                 }});
    k.push_back({"motion.frames",
                 [](const ExperimentConfig& c) {
                   const MotionOptions& m = c.render.motion;
                   return m.end < 0 ? fmt::format("{}::{}", m.start, m.step)
                                    : fmt::format("{}:{}:{}", m.start, m.end, m.step);
                 },
                 [](ExperimentConfig* c, const std::string& v) {
                   MotionOptions& m = c->render.motion;
                   return ParseFrameRange(v, &m.start, &m.end, &m.step);
                 }});
    k.push_back(SILMOCAP_DOUBLE_KEY("motion.fps",
                                    render.motion.fps,
                                    v >= 0.0 && v <= 1000.0,
                                    "must be in [0, 1000] (0 = the clip's own rate)"));
    k.push_back({"motion.joint_map",
                 [](const ExperimentConfig& c) { return c.render.motion.joint_map; },
                 [](ExperimentConfig* c, const std::string& v) {
                   SILMOCAP_RETURN_IF_ERROR(
                       RequireRange(!v.empty(), "must be auto, cmu, secondlife or a mapping file"));
                   c->render.motion.joint_map = v;
                   return Status::Ok();
                 }});
    k.push_back({"render.camera",
                 [](const ExperimentConfig& c) {
                   return std::string(CameraTypeName(c.render.camera.type));
                 },
                 [](ExperimentConfig* c, const std::string& v) {
                   StatusOr<CameraType> t = ParseCameraType(v);
                   if (!t.ok()) return InvalidArgument("must be orthographic or perspective");
                   c->render.camera.type = *t;
                   return Status::Ok();
                 }});
    k.push_back(SILMOCAP_DOUBLE_KEY("render.azimuth_deg",
                                    render.camera.azimuth_deg,
                                    v >= -360.0 && v <= 360.0,
                                    "must be in [-360, 360]"));
    k.push_back(SILMOCAP_DOUBLE_KEY(
        "render.distance_m", render.camera.distance_m, v > 0.5, "must be > 0.5"));
    k.push_back(SILMOCAP_DOUBLE_KEY(
        "render.fill", render.camera.fill, v > 0.0 && v <= 1.0, "must be in (0, 1]"));
    k.push_back({"render.background",
                 [](const ExperimentConfig& c) { return c.render.background; },
                 [](ExperimentConfig* c, const std::string& v) {
                   c->render.background = v;
                   return Status::Ok();
                 }});
    k.push_back({"render.size",
                 [](const ExperimentConfig& c) {
                   return fmt::format("{}x{}", c.render.camera.width_px, c.render.camera.height_px);
                 },
                 [](ExperimentConfig* c, const std::string& v) {
                   const size_t x = v.find('x');
                   int w = 0, h = 0;
                   if (x == std::string::npos || !ParseInt(v.substr(0, x), &w).ok() ||
                       !ParseInt(v.substr(x + 1), &h).ok()) {
                     return InvalidArgument("expected WIDTHxHEIGHT, e.g. 640x480");
                   }
                   SILMOCAP_RETURN_IF_ERROR(
                       RequireRange(w >= 32 && w <= 8192 && h >= 32 && h <= 8192,
                                    "width and height must be in [32, 8192]"));
                   c->render.camera.width_px = w;
                   c->render.camera.height_px = h;
                   return Status::Ok();
                 }});
    k.push_back(SILMOCAP_DOUBLE_KEY("render.noise",
                                    render.noise_sigma,
                                    v >= 0.0 && v <= 128.0,
                                    "must be in [0, 128] (8-bit levels)"));
    k.push_back(
        {"render.shadow",
         [](const ExperimentConfig& c) { return std::string(c.render.shadow ? "true" : "false"); },
         [](ExperimentConfig* c, const std::string& v) {
           return ParseBool(v, &c->render.shadow);
         }});
    k.push_back(SILMOCAP_DOUBLE_KEY(
        "render.flicker", render.flicker, v >= 0.0 && v <= 0.5, "must be in [0, 0.5]"));
    k.push_back(IntKey(
        "render.supersampling",
        [](ExperimentConfig* c) -> int& { return c->render.supersampling; },
        [](const ExperimentConfig& c) { return c.render.supersampling; },
        [](int v) { return v >= 1 && v <= 4; },
        "must be in [1, 4]"));
    k.push_back(SeedKey(
        "render.seed",
        [](ExperimentConfig* c) -> uint64_t& { return c->render.seed; },
        [](const ExperimentConfig& c) { return c.render.seed; }));
    k.push_back(SILMOCAP_DOUBLE_KEY("body.height_m",
                                    render.body_height_m,
                                    v >= 0.5 && v <= 2.5,
                                    "must be in [0.5, 2.5] (metres)"));
    k.push_back(SILMOCAP_DOUBLE_KEY(
        "body.perturb", render.body_perturb, v >= 0.0 && v < 0.5, "must be in [0, 0.5)"));
    k.push_back({"keyframes",
                 [](const ExperimentConfig& c) { return c.keyframes; },
                 [](ExperimentConfig* c, const std::string& v) {
                   StatusOr<KeyframeOptions> parsed = ParseKeyframeSpec(v);
                   if (!parsed.ok()) {
                     return InvalidArgument("{} (expected every:K, list:A,B,... or auto[:W])",
                                            parsed.status().message());
                   }
                   c->keyframes = KeyframeSpecString(*parsed);
                   return Status::Ok();
                 }});
    k.push_back(SILMOCAP_DOUBLE_KEY("user.click_noise_px",
                                    user.click_noise_px,
                                    v >= 0.0 && v <= 100.0,
                                    "must be in [0, 100] (pixels)"));
    k.push_back(SILMOCAP_DOUBLE_KEY("user.occlusion_tolerance",
                                    user.occlusion_tolerance,
                                    v > 0.0 && v <= 10.0,
                                    "must be in (0, 10] (fraction of the segment length)"));
    k.push_back(SILMOCAP_DOUBLE_KEY("user.foreshortening_threshold",
                                    user.foreshortening_threshold,
                                    v > 0.0 && v <= 1.0,
                                    "must be in (0, 1]"));
    k.push_back(SeedKey(
        "user.seed",
        [](ExperimentConfig* c) -> uint64_t& { return c->user.seed; },
        [](const ExperimentConfig& c) { return c.user.seed; }));
    return k;
  }();
  return keys;
}

const KeyDef* FindKey(const std::string& key) {
  for (const KeyDef& d : Registry()) {
    if (key == d.key) return &d;
  }
  return nullptr;
}

constexpr const char* kSolverPrefix = "solver.";
constexpr const char* kPaperPrefix = "paper.";

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Applies a YAML document's mapping recursively. `where` is the file name for messages.
Status ApplyNode(ExperimentConfig* config,
                 const YAML::Node& node,
                 const std::string& prefix,
                 const std::string& where) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const int line = it->first.Mark().line + 1;
    const std::string name = it->first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (prefix.empty() && name == "provenance") continue;  // written by WriteResolvedConfig
    const YAML::Node value = it->second;  // a handle copy; a reference would dangle
    if (value.IsMap()) {
      SILMOCAP_RETURN_IF_ERROR(ApplyNode(config, value, key, where));
      continue;
    }
    if (!value.IsScalar()) {
      // Either a known key given a list/null, or an unknown key: say which.
      const bool known = FindKey(key) != nullptr || StartsWith(key, kSolverPrefix) ||
                         StartsWith(key, kPaperPrefix);
      if (!known) return InvalidArgument("{}:{}: {}: unknown key", where, line, key);
      return InvalidArgument("{}:{}: {}: expected a single value (scalar), got {}",
                             where,
                             line,
                             key,
                             value.IsSequence() ? "a list" : "nothing");
    }
    Status s = SetConfigValue(config, key, value.Scalar());
    if (!s.ok()) return Status(s.code(), fmt::format("{}:{}: {}", where, line, s.message()));
  }
  return Status::Ok();
}

// Solver keys (everything under solver.), as the solver's own key table reports them.
std::vector<std::pair<std::string, std::string>> SolverValues(const SolverOptions& options) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : ListSolverOptions(options)) {
    out.emplace_back(StartsWith(key, kSolverPrefix) ? key : std::string(kSolverPrefix) + key,
                     value);
  }
  return out;
}

// A small ordered tree of dotted keys, so the emitted YAML keeps the registry's canonical order
// (the config hash depends on it).
struct KeyTree {
  std::string value;  // leaves only
  std::vector<std::pair<std::string, KeyTree>> children;
  KeyTree& Child(const std::string& name) {
    for (auto& [n, t] : children) {
      if (n == name) return t;
    }
    children.emplace_back(name, KeyTree{});
    return children.back().second;
  }
};

void EmitTree(const KeyTree& tree, YAML::Emitter* out) {
  *out << YAML::BeginMap;
  for (const auto& [name, child] : tree.children) {
    *out << YAML::Key << name << YAML::Value;
    if (child.children.empty()) {
      *out << child.value;
    } else {
      EmitTree(child, out);
    }
  }
  *out << YAML::EndMap;
}

std::string EmitNested(const std::vector<std::pair<std::string, std::string>>& values) {
  KeyTree root;
  for (const auto& [key, value] : values) {
    KeyTree* node = &root;
    size_t from = 0;
    while (true) {
      const size_t dot = key.find('.', from);
      node =
          &node->Child(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    node->value = value;
  }
  YAML::Emitter out;
  EmitTree(root, &out);
  return std::string(out.c_str()) + "\n";
}

}  // namespace

Status SetConfigValue(ExperimentConfig* config, const std::string& key, const std::string& value) {
  if (StartsWith(key, kSolverPrefix)) {
    // The solver's key table names the key, the value and the constraint itself.
    return SetSolverOption(&config->solver, key, value);
  }
  if (key == "paper.ours" || key == "paper.taylor") {
    int v = 0;
    Status s = ParseInt(value, &v);
    if (s.ok() && v < 0) s = InvalidArgument("must be an integer >= 0");
    if (!s.ok()) return InvalidArgument("{} = {}: {}", key, value, s.message());
    (key == "paper.ours" ? config->paper.ours : config->paper.taylor) = v;
    return Status::Ok();
  }
  const KeyDef* def = FindKey(key);
  if (def == nullptr) return InvalidArgument("{}: unknown key", key);
  Status s = def->set(config, value);
  if (!s.ok()) return Status(s.code(), fmt::format("{} = {}: {}", key, value, s.message()));
  return Status::Ok();
}

std::vector<std::pair<std::string, std::string>> ListConfigValues(const ExperimentConfig& config) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const KeyDef& d : Registry()) out.emplace_back(d.key, d.get(config));
  for (auto& kv : SolverValues(config.solver)) out.push_back(std::move(kv));
  if (config.paper.ours) out.emplace_back("paper.ours", fmt::format("{}", *config.paper.ours));
  if (config.paper.taylor)
    out.emplace_back("paper.taylor", fmt::format("{}", *config.paper.taylor));
  return out;
}

StatusOr<std::string> GetConfigValue(const ExperimentConfig& config, const std::string& key) {
  for (const auto& [k, v] : ListConfigValues(config)) {
    if (k == key) return v;
  }
  return NotFound("{}: unknown key", key);
}

StatusOr<ExperimentConfig> LoadConfigString(const std::string& text, const std::string& where) {
  ExperimentConfig config;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return DataLoss("{}:{}: malformed YAML: {}", where, e.mark.line + 1, e.msg);
  }
  if (root.IsNull()) return config;
  if (!root.IsMap()) {
    return InvalidArgument(
        "{}:{}: expected a mapping of config keys at the top level", where, root.Mark().line + 1);
  }
  try {
    SILMOCAP_RETURN_IF_ERROR(ApplyNode(&config, root, "", where));
  } catch (const YAML::Exception& e) {
    return DataLoss("{}:{}: {}", where, e.mark.line + 1, e.msg);
  }
  Status s = config.render.Validate();
  if (!s.ok()) return s.WithContext(where);
  s = config.solver.Validate();
  if (!s.ok()) return s.WithContext(where);
  return config;
}

StatusOr<ExperimentConfig> LoadConfigFile(const std::string& path) {
  StatusOr<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.status();
  return LoadConfigString(*text, path);
}

Status ApplyOverride(ExperimentConfig* config, const std::string& key_equals_value) {
  const size_t eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0) {
    return InvalidArgument("--set {}: expected key=value", key_equals_value);
  }
  const std::string key = key_equals_value.substr(0, eq);
  const std::string value = key_equals_value.substr(eq + 1);
  Status s = SetConfigValue(config, key, value);
  if (!s.ok()) return s.WithContext("--set " + key_equals_value);
  // Cross-field constraints (e.g. the solver's own Validate) apply to the result of the override.
  s = config->solver.Validate();
  if (!s.ok()) return s.WithContext("--set " + key_equals_value);
  return Status::Ok();
}

Status ApplyOverrides(ExperimentConfig* config, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) SILMOCAP_RETURN_IF_ERROR(ApplyOverride(config, o));
  return Status::Ok();
}

std::string ConfigToYaml(const ExperimentConfig& config) {
  return EmitNested(ListConfigValues(config));
}

std::string HashText(const std::string& text) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64 offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string ConfigHash(const ExperimentConfig& config) { return HashText(ConfigToYaml(config)); }

std::string RenderHash(const ExperimentConfig& config) {
  std::string text;
  for (const auto& [k, v] : ListConfigValues(config)) {
    if (StartsWith(k, "motion.") || StartsWith(k, "render.") || StartsWith(k, "body.")) {
      text += k + "=" + v + "\n";
    }
  }
  return HashText(text);
}

std::string ResolvedConfigYaml(const ExperimentConfig& config, const std::string& source_dir) {
  std::vector<std::pair<std::string, std::string>> prov;
  prov.reserve(16);
  prov.emplace_back(std::string("provenance.git_revision"), GitRevision(source_dir));
  prov.emplace_back("provenance.config_hash", ConfigHash(config));
  prov.emplace_back("provenance.render_hash", RenderHash(config));
  prov.emplace_back("provenance.seeds.render", fmt::format("{}", config.render.seed));
  prov.emplace_back("provenance.seeds.user", fmt::format("{}", config.user.seed));
  for (const auto& [lib, version] : LibraryVersions()) {
    prov.emplace_back("provenance.libraries." + lib, version);
  }
  return ConfigToYaml(config) + EmitNested(prov);
}

Status WriteResolvedConfig(const ExperimentConfig& config,
                           const std::string& source_dir,
                           const std::string& path) {
  return WriteFileAtomic(path, ResolvedConfigYaml(config, source_dir));
}

}  // namespace silmocap

#include "core/bvh.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/file_io.h"
#include "core/text_parse.h"

namespace silmocap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Hard limits against hostile files (a real mocap skeleton has < 100 joints and <= 6 channels
// per joint, CMU's longest clips a few 10^4 frames); exceeding them is a DataLoss error naming
// the limit, never an unbounded allocation. The frame storage also grows only as values arrive,
// so a short file that declares many frames allocates no more than its text can fill.
constexpr int kMaxJoints = 1000;
constexpr long kMaxFrames = 10L * 1000L * 1000L;   // 10^7: 23 hours at 120 frames/s
constexpr long kMaxValues = 100L * 1000L * 1000L;  // 10^8 doubles: 800 MB
// Frame time range (seconds): 10 kHz to one frame a minute. Outside it the clip is broken, and a
// value such as 1e-300 later turns into an infinite rate (and an undefined integer conversion).
constexpr double kMinFrameTimeS = 1e-4;
constexpr double kMaxFrameTimeS = 60.0;

// A whitespace-separated word of the file and the (1-based) line it is on.
struct Token {
  std::string_view text;
  int line = 0;
  bool eof() const { return text.empty(); }
};

std::string Quote(const Token& t) {
  if (t.eof()) return "end of file";
  return fmt::format("'{}'", t.text);
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits the text into words, skipping `#` comments (to the end of the line) and counting lines.
// Also gives access to whole lines, which the MOTION section needs (a frame is one line).
class Lexer {
 public:
  Lexer(std::string_view text, const std::string& filename) : text_(text), filename_(filename) {}

  // Next word, or an empty token at the end of the text.
  Token Next() {
    if (has_pending_) {
      has_pending_ = false;
      return pending_;
    }
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (IsSpace(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
    const size_t begin = pos_;
    while (pos_ < text_.size() && !IsSpace(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return Token{text_.substr(begin, pos_ - begin), line_};
  }

  // Makes the next Next() return `t` again.
  void PushBack(const Token& t) {
    pending_ = t;
    has_pending_ = true;
  }

  // Next word if it is on the same line as the previous one (empty token otherwise).
  Token NextOnLine() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
    if (pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == '#') return Token{{}, line_};
    return Next();
  }

  // The rest of the current line (without the line end), then moves to the next line.
  std::string_view RestOfLine() {
    const size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view s = text_.substr(begin, pos_ - begin);
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
    return s;
  }
  // Line number of the line RestOfLine() would return.
  int line() const { return line_; }
  bool AtEnd() const { return pos_ >= text_.size(); }
  size_t RemainingBytes() const { return text_.size() - pos_; }

  Status Error(int line, const std::string& what) const {
    return DataLoss("{}:{}: {}", filename_, line, what);
  }
  Status Expected(const std::string& what, const Token& found) const {
    return Error(found.line, fmt::format("expected {}, found {}", what, Quote(found)));
  }

 private:
  std::string_view text_;
  const std::string& filename_;
  size_t pos_ = 0;
  int line_ = 1;
  Token pending_;
  bool has_pending_ = false;
};

// Whole words as numbers (core/text_parse.h: locale-independent; a leading '+' and a bare leading
// '.', as in CMU's ".0083333" frame time, are accepted).
bool ParseDouble(std::string_view s, double* out) { return ParseFiniteDouble(s, out); }
bool ParseInt(std::string_view s, long* out) { return ParseInteger(s, out); }

Status ReadVector(Lexer& lex, const char* what, glm::dvec3* v) {
  for (int i = 0; i < 3; ++i) {
    const Token t = lex.Next();
    if (!ParseDouble(t.text, &(*v)[i])) {
      return lex.Expected(fmt::format("a number ({} component {} of 3)", what, i + 1), t);
    }
  }
  return Status::Ok();
}

Status Expect(Lexer& lex, std::string_view word, const std::string& context) {
  const Token t = lex.Next();
  if (t.text != word) return lex.Expected(fmt::format("'{}'{}", word, context), t);
  return Status::Ok();
}

// A joint's name is the rest of its line (a few exporters write names with spaces); a trailing
// '{' on the same line is left for the caller.
StatusOr<std::string> ReadJointName(Lexer& lex, const char* keyword, int keyword_line) {
  std::string name;
  for (Token t = lex.NextOnLine(); !t.eof(); t = lex.NextOnLine()) {
    if (t.text == "{") {
      if (name.empty()) {
        return lex.Error(t.line,
                         fmt::format("expected a joint name after {}, found '{{'", keyword));
      }
      lex.PushBack(t);  // "ROOT Hips {" on one line
      break;
    }
    if (!name.empty()) name += ' ';
    name += t.text;
  }
  if (name.empty()) {
    return lex.Error(keyword_line,
                     fmt::format("expected a joint name after {}, found end of line", keyword));
  }
  return name;
}

// HIERARCHY section, iteratively (a stack of open joints) so that deeply nested hostile input
// cannot overflow the call stack.
Status ParseHierarchy(Lexer& lex, BvhClip* clip) {
  SILMOCAP_RETURN_IF_ERROR(Expect(lex, "HIERARCHY", " at the start of a BVH file"));
  Token t = lex.Next();
  if (t.text != "ROOT") return lex.Expected("'ROOT'", t);
  SILMOCAP_ASSIGN_OR_RETURN(std::string root_name, ReadJointName(lex, "ROOT", t.line));
  SILMOCAP_RETURN_IF_ERROR(Expect(lex, "{", fmt::format(" after ROOT {}", root_name)));
  clip->joints.push_back(BvhJoint{root_name, -1, {}, {}, 0, false, {}});

  struct Open {
    int joint;
    bool has_offset = false;
    bool has_channels = false;
  };
  std::vector<Open> stack = {{0}};
  while (!stack.empty()) {
    Open& open = stack.back();
    BvhJoint& joint = clip->joints[open.joint];
    t = lex.Next();
    if (t.text == "OFFSET") {
      if (open.has_offset)
        return lex.Error(t.line, fmt::format("second OFFSET in joint {}", joint.name));
      SILMOCAP_RETURN_IF_ERROR(ReadVector(lex, "OFFSET", &joint.offset));
      open.has_offset = true;
    } else if (t.text == "CHANNELS") {
      if (open.has_channels) {
        return lex.Error(t.line, fmt::format("second CHANNELS in joint {}", joint.name));
      }
      const Token n_tok = lex.Next();
      long n = 0;
      if (!ParseInt(n_tok.text, &n) || n < 0 || n > 6) {
        return lex.Expected("a channel count from 0 to 6 after CHANNELS", n_tok);
      }
      joint.first_channel = clip->num_channels;
      for (long i = 0; i < n; ++i) {
        const Token c = lex.Next();
        const std::optional<BvhChannel> ch = ParseBvhChannel(c.text);
        if (!ch) {
          return lex.Expected(
              fmt::format(
                  "a channel name (Xposition, ..., Zrotation; channel {} of {} of joint {})",
                  i + 1,
                  n,
                  joint.name),
              c);
        }
        if (std::find(joint.channels.begin(), joint.channels.end(), *ch) != joint.channels.end()) {
          return lex.Error(c.line,
                           fmt::format("channel {} listed twice in joint {}", c.text, joint.name));
        }
        joint.channels.push_back(*ch);
      }
      clip->num_channels += static_cast<int>(n);
      open.has_channels = true;
    } else if (t.text == "JOINT") {
      if (!open.has_offset)
        return lex.Expected(fmt::format("OFFSET in joint {} before JOINT", joint.name), t);
      if (static_cast<int>(clip->joints.size()) >= kMaxJoints) {
        return lex.Error(t.line, fmt::format("more than {} joints", kMaxJoints));
      }
      SILMOCAP_ASSIGN_OR_RETURN(std::string name, ReadJointName(lex, "JOINT", t.line));
      SILMOCAP_RETURN_IF_ERROR(Expect(lex, "{", fmt::format(" after JOINT {}", name)));
      const int parent = open.joint;  // `open` may dangle after push_back
      clip->joints.push_back(
          BvhJoint{std::move(name), parent, {}, {}, clip->num_channels, false, {}});
      stack.push_back({static_cast<int>(clip->joints.size()) - 1});
    } else if (t.text == "End") {
      const Token site = lex.Next();
      if (site.text != "Site") return lex.Expected("'Site' after 'End'", site);
      if (joint.has_end_site) {
        return lex.Error(t.line, fmt::format("second End Site in joint {}", joint.name));
      }
      SILMOCAP_RETURN_IF_ERROR(Expect(lex, "{", " after End Site"));
      SILMOCAP_RETURN_IF_ERROR(Expect(lex, "OFFSET", " in End Site"));
      SILMOCAP_RETURN_IF_ERROR(ReadVector(lex, "End Site OFFSET", &joint.end_site_offset));
      SILMOCAP_RETURN_IF_ERROR(Expect(lex, "}", " closing End Site"));
      joint.has_end_site = true;
    } else if (t.text == "}") {
      if (!open.has_offset) return lex.Expected(fmt::format("OFFSET in joint {}", joint.name), t);
      stack.pop_back();
    } else {
      return lex.Expected(
          fmt::format("OFFSET, CHANNELS, JOINT, End Site or '}}' in joint {}", joint.name), t);
    }
  }
  return Status::Ok();
}

// "Frames: N" and "Frame Time: T". The label may be written with or without a space before the
// colon and in any letter case; the value may follow the colon without a space ("Frames:994").
// Returns the text after the colon or an error naming what was expected.
StatusOr<std::string_view> ReadLabel(Lexer& lex,
                                     std::string_view label,
                                     std::string_view line,
                                     int line_no) {
  std::string squeezed;  // the label part, without blanks, lower case
  size_t colon = line.find(':');
  std::string_view head = line.substr(0, colon == std::string_view::npos ? line.size() : colon);
  for (char c : head) {
    if (!IsSpace(c)) squeezed += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (colon == std::string_view::npos || squeezed != label) {
    std::string_view shown = line;
    while (!shown.empty() && IsSpace(shown.back())) shown.remove_suffix(1);
    return lex.Error(line_no,
                     fmt::format("expected '{}: <value>', found '{}'",
                                 label == "frames" ? "Frames" : "Frame Time",
                                 shown));
  }
  std::string_view value = line.substr(colon + 1);
  while (!value.empty() && IsSpace(value.front())) value.remove_prefix(1);
  while (!value.empty() && IsSpace(value.back())) value.remove_suffix(1);
  return value;
}

// True for blank and comment-only lines.
bool IsBlankLine(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!IsSpace(c)) return false;
  }
  return true;
}

// Next line that is not blank or a comment, without a trailing `# comment`; false at the end of
// the text.
bool NextContentLine(Lexer& lex, std::string_view* line, int* line_no) {
  while (!lex.AtEnd()) {
    *line_no = lex.line();
    *line = lex.RestOfLine();
    if (!IsBlankLine(*line)) {
      const size_t hash = line->find('#');
      if (hash != std::string_view::npos) *line = line->substr(0, hash);
      return true;
    }
  }
  *line_no = lex.line();
  return false;
}

Status ParseMotion(Lexer& lex, BvhClip* clip) {
  const Token motion = lex.Next();
  if (motion.text != "MOTION") return lex.Expected("'MOTION' after the hierarchy", motion);
  // The rest of the MOTION line must be empty.
  if (!IsBlankLine(lex.RestOfLine())) return lex.Error(motion.line, "unexpected text after MOTION");

  std::string_view line;
  int line_no = lex.line();
  if (!NextContentLine(lex, &line, &line_no)) {
    return lex.Error(line_no, "expected 'Frames: <count>', found end of file");
  }
  SILMOCAP_ASSIGN_OR_RETURN(std::string_view frames_text, ReadLabel(lex, "frames", line, line_no));
  long num_frames = 0;
  if (!ParseInt(frames_text, &num_frames) || num_frames < 0) {
    return lex.Error(line_no, fmt::format("expected a frame count >= 0, found '{}'", frames_text));
  }
  if (num_frames > kMaxFrames) {
    return lex.Error(
        line_no,
        fmt::format("Frames: {} is more than the {} frames supported", num_frames, kMaxFrames));
  }
  if (num_frames * static_cast<long>(clip->num_channels) > kMaxValues) {
    return lex.Error(line_no,
                     fmt::format("{} frames of {} channels is more than the {} values "
                                 "supported",
                                 num_frames,
                                 clip->num_channels,
                                 kMaxValues));
  }
  if (!NextContentLine(lex, &line, &line_no)) {
    return lex.Error(line_no, "expected 'Frame Time: <seconds>', found end of file");
  }
  SILMOCAP_ASSIGN_OR_RETURN(std::string_view time_text, ReadLabel(lex, "frametime", line, line_no));
  if (!ParseDouble(time_text, &clip->frame_time_s) || !(clip->frame_time_s > 0.0)) {
    return lex.Error(line_no,
                     fmt::format("expected a frame time > 0 (seconds), found '{}'", time_text));
  }
  if (clip->frame_time_s < kMinFrameTimeS || clip->frame_time_s > kMaxFrameTimeS) {
    return lex.Error(
        line_no,
        fmt::format(
            "Frame Time: {} s is outside [{}, {}] s", time_text, kMinFrameTimeS, kMaxFrameTimeS));
  }

  clip->num_frames = static_cast<int>(num_frames);
  const int nc = clip->num_channels;
  // Grow as values arrive: reserve no more than the rest of the text could hold (a value takes at
  // least two bytes, a digit and a separator), so "Frames: 400000000" in a 100-byte file costs
  // nothing before the frame lines run out.
  clip->frames.clear();
  clip->frames.reserve(
      std::min(static_cast<size_t>(num_frames) * nc, lex.RemainingBytes() / 2 + 1));
  std::vector<double> row(static_cast<size_t>(nc));
  double* out = row.data();
  for (long f = 0; f < num_frames; ++f) {
    if (!NextContentLine(lex, &line, &line_no)) {
      return lex.Error(
          line_no,
          fmt::format("expected {} frames (Frames: {}), found {}", num_frames, num_frames, f));
    }
    // Split the line into words by hand (hot loop: ~100 values per line, ~1000 lines).
    size_t p = 0;
    int c = 0;
    while (true) {
      while (p < line.size() && IsSpace(line[p])) ++p;
      if (p >= line.size()) break;
      size_t q = p;
      while (q < line.size() && !IsSpace(line[q])) ++q;
      const std::string_view word = line.substr(p, q - p);
      if (c >= nc) {
        return lex.Error(line_no, fmt::format("expected {} values in frame {}, found more", nc, f));
      }
      if (!ParseDouble(word, &out[c])) {
        return lex.Error(
            line_no,
            fmt::format("expected a number (frame {}, channel {}), found '{}'", f, c + 1, word));
      }
      ++c;
      p = q;
    }
    if (c != nc) {
      return lex.Error(line_no, fmt::format("expected {} values in frame {}, found {}", nc, f, c));
    }
    clip->frames.insert(clip->frames.end(), row.begin(), row.end());
  }
  if (NextContentLine(lex, &line, &line_no)) {
    return lex.Error(line_no,
                     fmt::format("expected end of file after {} frames (Frames: {}), "
                                 "found more data",
                                 num_frames,
                                 num_frames));
  }
  return Status::Ok();
}

}  // namespace

std::string_view BvhChannelName(BvhChannel c) {
  static constexpr std::array<std::string_view, 6> kNames = {
      "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<int>(c)];
}

std::optional<BvhChannel> ParseBvhChannel(std::string_view name) {
  for (int i = 0; i < 6; ++i) {
    const BvhChannel c = static_cast<BvhChannel>(i);
    if (BvhChannelName(c) == name) return c;
  }
  return std::nullopt;
}

std::optional<int> BvhClip::FindJoint(std::string_view name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

StatusOr<BvhClip> ParseBvh(std::string_view text, const std::string& filename) {
  BvhClip clip;
  Lexer lex(text, filename);
  SILMOCAP_RETURN_IF_ERROR(ParseHierarchy(lex, &clip));
  SILMOCAP_RETURN_IF_ERROR(ParseMotion(lex, &clip));
  return clip;
}

StatusOr<BvhClip> ReadBvh(const std::string& path) {
  // A regular file of at most kDefaultMaxFileBytes (not /dev/zero, not a directory).
  SILMOCAP_ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  return ParseBvh(text, path);
}

glm::dmat3 BvhAxisRotation(BvhChannel axis, double angle_deg) {
  const double c = std::cos(angle_deg * kDeg), s = std::sin(angle_deg * kDeg);
  glm::dmat3 r(1.0);  // glm is column-major: r[col][row]
  switch (axis) {
    case BvhChannel::kXrotation:
      r[1][1] = c;
      r[2][1] = -s;
      r[1][2] = s;
      r[2][2] = c;
      break;
    case BvhChannel::kYrotation:
      r[0][0] = c;
      r[2][0] = s;
      r[0][2] = -s;
      r[2][2] = c;
      break;
    case BvhChannel::kZrotation:
      r[0][0] = c;
      r[1][0] = -s;
      r[0][1] = s;
      r[1][1] = c;
      break;
    default:
      break;  // position channels do not rotate
  }
  return r;
}

glm::dvec3 BvhEulerFromRotation(const glm::dmat3& r, const std::vector<BvhChannel>& order) {
  SILMOCAP_CHECK(order.size() == 3);
  auto axis = [](BvhChannel c) {
    SILMOCAP_CHECK(c == BvhChannel::kXrotation || c == BvhChannel::kYrotation ||
                   c == BvhChannel::kZrotation);
    return static_cast<int>(c) - static_cast<int>(BvhChannel::kXrotation);
  };
  const int i = axis(order[0]), j = axis(order[1]), k = axis(order[2]);
  SILMOCAP_CHECK(i != j && j != k && i != k);
  auto m = [&](int row, int col) { return r[col][row]; };
  // R = R_i(a) R_j(b) R_k(c) for a permutation (i, j, k) of the axes; e = +1 for cyclic orders
  // (XYZ, YZX, ZXY), -1 otherwise. Then R[i][k] = e sin b, and a, c follow from the other
  // entries of row i and column k (standard Tait-Bryan decomposition).
  const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sb = std::clamp(e * m(i, k), -1.0, 1.0);
  double a, b = std::asin(sb), c;
  if (std::abs(sb) < 1.0 - 1e-12) {
    a = std::atan2(-e * m(j, k), m(k, k));
    c = std::atan2(-e * m(i, j), m(i, i));
  } else {
    // Gimbal lock: only a +/- c is determined; take c = 0 and pick the sign of a by which
    // reconstruction matches (cheaper to verify than to derive per order).
    c = 0.0;
    const double a1 = std::atan2(m(k, j), m(j, j));
    const double a2 = std::atan2(-m(k, j), m(j, j));
    auto err = [&](double aa) {
      const glm::dmat3 q =
          BvhAxisRotation(order[0], aa / kDeg) * BvhAxisRotation(order[1], b / kDeg);
      double s = 0.0;
      for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) s += std::abs(q[col][row] - r[col][row]);
      }
      return s;
    };
    a = err(a1) <= err(a2) ? a1 : a2;
  }
  return {a / kDeg, b / kDeg, c / kDeg};
}

glm::dmat3 BvhJointRotation(const BvhJoint& joint, const double* values) {
  glm::dmat3 r(1.0);
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    const BvhChannel ch = joint.channels[c];
    if (ch == BvhChannel::kXrotation || ch == BvhChannel::kYrotation ||
        ch == BvhChannel::kZrotation) {
      r = r * BvhAxisRotation(ch, values[c]);  // listed order = order of the matrix product
    }
  }
  return r;
}

BvhLocalPose BvhLocalPoseAt(const BvhClip& clip, int frame) {
  SILMOCAP_CHECK(frame >= 0 && frame < clip.num_frames);
  const double* values = clip.FrameValues(frame);
  BvhLocalPose pose;
  pose.translation.resize(clip.joints.size());
  pose.rotation.resize(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    const double* v = values + joint.first_channel;
    glm::dvec3 t = joint.offset;
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      // Position channels are added to the offset (the roots we know have OFFSET 0, where adding
      // and replacing agree).
      switch (joint.channels[c]) {
        case BvhChannel::kXposition:
          t.x += v[c];
          break;
        case BvhChannel::kYposition:
          t.y += v[c];
          break;
        case BvhChannel::kZposition:
          t.z += v[c];
          break;
        default:
          break;
      }
    }
    pose.translation[j] = t;
    pose.rotation[j] = glm::normalize(glm::quat_cast(BvhJointRotation(joint, v)));
  }
  return pose;
}

BvhLocalPose BvhRestPose(const BvhClip& clip) {
  BvhLocalPose pose;
  for (const BvhJoint& joint : clip.joints) {
    pose.translation.push_back(joint.offset);
    pose.rotation.push_back(glm::dquat(1.0, 0.0, 0.0, 0.0));
  }
  return pose;
}

BvhLocalPose InterpolateBvhPose(const BvhLocalPose& a, const BvhLocalPose& b, double t) {
  SILMOCAP_CHECK(a.rotation.size() == b.rotation.size());
  BvhLocalPose out = a;
  for (size_t j = 0; j < a.rotation.size(); ++j) {
    out.translation[j] = a.translation[j] + t * (b.translation[j] - a.translation[j]);
    glm::dquat qb = b.rotation[j];
    if (glm::dot(a.rotation[j], qb) < 0.0) qb = -qb;  // q and -q are the same rotation
    out.rotation[j] = glm::normalize(glm::slerp(a.rotation[j], qb, t));
  }
  return out;
}

BvhGlobalPose BvhForwardKinematics(const BvhClip& clip, const BvhLocalPose& local) {
  const size_t n = clip.joints.size();
  SILMOCAP_CHECK(local.rotation.size() == n && local.translation.size() == n);
  BvhGlobalPose g;
  g.position.resize(n);
  g.rotation.resize(n);
  g.end_site.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = clip.joints[j];
    const glm::dmat3 r = glm::mat3_cast(local.rotation[j]);
    if (joint.parent < 0) {
      g.position[j] = local.translation[j];
      g.rotation[j] = r;
    } else {
      const size_t p = static_cast<size_t>(joint.parent);
      g.position[j] = g.position[p] + g.rotation[p] * local.translation[j];
      g.rotation[j] = g.rotation[p] * r;
    }
    g.end_site[j] =
        joint.has_end_site ? g.position[j] + g.rotation[j] * joint.end_site_offset : g.position[j];
  }
  return g;
}

BvhGlobalPose BvhForwardKinematics(const BvhClip& clip, int frame) {
  return BvhForwardKinematics(clip, BvhLocalPoseAt(clip, frame));
}

}  // namespace silmocap

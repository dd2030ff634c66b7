#include "core/yaml_checks.h"

#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace silmocap {
namespace {

// Deepest nesting of flow collections ('[' and '{') in the text, ignoring quoted strings and
// comments; stops counting at `limit` + 1. Line of the first bracket beyond the limit in *line.
int FlowDepth(const std::string& text, int limit, int* line) {
  int depth = 0, deepest = 0, current_line = 1;
  char quote = 0;
  bool comment = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++current_line;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;  // an escaped character inside "..."
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '"' || c == '\'') {
      // A quote opens a quoted scalar only at the start of one (after a separator); in a plain
      // scalar such as it's it is an ordinary character.
      const char before = i == 0 ? ' ' : text[i - 1];
      if (before == ' ' || before == '\t' || before == '\n' || before == '[' || before == '{' ||
          before == ',' || before == ':' || before == '-') {
        quote = c;
      }
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) {
        deepest = depth;
        if (deepest > limit) {
          *line = current_line;
          return deepest;
        }
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

Status CheckNode(const YAML::Node& node,
                 const std::string& path,
                 int depth,
                 const std::string& where) {
  if (depth > kMaxYamlDepth) {
    return DataLoss("{}:{}: {}: nested more than {} levels deep",
                    where,
                    node.Mark().line + 1,
                    path.empty() ? "(root)" : path,
                    kMaxYamlDepth);
  }
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      SILMOCAP_RETURN_IF_ERROR(
          CheckNode(node[i], fmt::format("{}[{}]", path, i), depth + 1, where));
    }
    return Status::Ok();
  }
  if (!node.IsMap()) return Status::Ok();
  std::vector<std::pair<std::string, int>> seen;  // scalar keys of this mapping and their lines
  for (auto it = node.begin(); it != node.end(); ++it) {
    const int line = it->first.Mark().line + 1;
    const std::string name =
        it->first.IsScalar() ? it->first.Scalar() : std::string("(complex key)");
    std::string key = path.empty() ? name : path;
    if (!path.empty()) {
      key += '.';
      key += name;
    }
    if (it->first.IsScalar()) {
      for (const auto& [other, other_line] : seen) {
        if (other == name) {
          return DataLoss(
              "{}:{}: {}: duplicate key (first given on line {})", where, line, key, other_line);
        }
      }
      seen.emplace_back(name, line);
    }
    SILMOCAP_RETURN_IF_ERROR(CheckNode(it->second, key, depth + 1, where));
  }
  return Status::Ok();
}

}  // namespace

Status LoadYamlChecked(const std::string& text, const std::string& where, YAML::Node* root) {
  int line = 0;
  if (FlowDepth(text, kMaxYamlDepth, &line) > kMaxYamlDepth) {
    return DataLoss("{}:{}: YAML nested more than {} levels deep", where, line, kMaxYamlDepth);
  }
  try {
    *root = YAML::Load(text);
    return CheckNode(*root, "", 0, where);
  } catch (const YAML::Exception& e) {
    return DataLoss("{}:{}: malformed YAML: {}", where, e.mark.line + 1, e.msg);
  }
}

}  // namespace silmocap

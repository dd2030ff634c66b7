// Loading YAML text for the project's loaders (configs, sweeps, user inputs, joint maps) with the
// checks yaml-cpp does not make: a key given twice in one mapping (yaml-cpp keeps both and a
// lookup silently takes one), and nesting deeper than any of our formats uses (a hostile file
// nested 10^5 deep would otherwise recurse through the parser and every tree walk).
#pragma once

#include <string>

#include "core/status.h"

namespace YAML {
class Node;
}

namespace silmocap {

// The deepest nesting of mappings and lists any loader accepts. Our deepest format (a config's
// solver.fit2d.limits.*) nests 4 levels; a user inputs file 4 (keyframes, entry, joints, point).
inline constexpr int kMaxYamlDepth = 32;

// Parses `text` (`where` is the file name for messages) into *root. Errors (kDataLoss), each
// "where:line: ...": malformed YAML; nesting deeper than kMaxYamlDepth (checked on the text before
// parsing, for flow brackets, and on the tree after, for indentation); a duplicate key, naming
// its dotted path and the line of its first occurrence.
Status LoadYamlChecked(const std::string& text, const std::string& where, YAML::Node* root);

}  // namespace silmocap

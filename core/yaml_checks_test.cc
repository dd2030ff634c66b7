#include "core/yaml_checks.h"

#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace silmocap {
namespace {

// Asserts kDataLoss with a message starting "t.yaml:LINE:" and containing `what`.
void ExpectError(const std::string& text, int line, const std::string& what) {
  YAML::Node root;
  const Status s = LoadYamlChecked(text, "t.yaml", &root);
  ASSERT_FALSE(s.ok()) << "accepted:\n" << text.substr(0, 200);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_EQ(s.message().rfind("t.yaml:" + std::to_string(line) + ":", 0), 0u) << s.message();
  EXPECT_NE(s.message().find(what), std::string::npos) << s.message();
}

TEST(LoadYamlChecked, AcceptsOrdinaryDocuments) {
  YAML::Node root;
  ASSERT_TRUE(
      LoadYamlChecked("a: 1\nb: {c: [1, 2], d: 'x[y'}\n# [[[[\ne: \"{{\"\n", "t.yaml", &root).ok());
  EXPECT_EQ(root["b"]["c"][1].as<int>(), 2);
  EXPECT_TRUE(LoadYamlChecked("", "t.yaml", &root).ok());
}

TEST(LoadYamlChecked, DuplicateKeysNameThePathAndBothLines) {
  ExpectError("a: 1\nb: 2\na: 3\n", 3, "a: duplicate key (first given on line 1)");
  ExpectError("render:\n  noise: 1\n  seed: 2\n  noise: 3\n", 4, "render.noise: duplicate key");
  ExpectError("keyframes:\n  - frame: 0\n    frame: 1\n", 3, "keyframes[0].frame: duplicate key");
}

TEST(LoadYamlChecked, DeepNestingIsRejectedBeforeParsing) {
  // 10^5 flow levels: rejected by the text scan (yaml-cpp would recurse once per level).
  const std::string flow = std::string(100000, '[') + std::string(100000, ']');
  ExpectError(flow, 1, "nested more than 32 levels");
  // Block nesting through indentation: caught on the tree.
  std::string block;
  for (int i = 0; i < 40; ++i) block += std::string(static_cast<size_t>(i), ' ') + "k:\n";
  ExpectError(block, 34, "nested more than 32 levels");
  // 10^5 compact block sequences on one line ("- - - ... x"): yaml-cpp's own depth guard (2000)
  // stops its parser, and the error names the line.
  std::string compact;
  for (int i = 0; i < 100000; ++i) compact += "- ";
  compact += "x\n";
  YAML::Node root;
  const Status s = LoadYamlChecked(compact, "t.yaml", &root);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_EQ(s.message().rfind("t.yaml:1:", 0), 0u) << s.message().substr(0, 200);
}

TEST(LoadYamlChecked, MalformedYamlNamesTheLine) {
  ExpectError("a: 1\nb: [1, 2\n", 3, "malformed YAML");
}

}  // namespace
}  // namespace silmocap

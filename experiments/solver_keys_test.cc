#include "experiments/solver_keys.h"

#include <set>

#include <gtest/gtest.h>

namespace silmocap {
namespace {

TEST(SolverKeys, ListedValuesSetBackToTheSameOptions) {
  SolverOptions changed;
  ASSERT_TRUE(SetSolverOption(&changed, "solver.fit2d.angle_divisions", "12").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "background.method", "mog2").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.keyframes", "list:0,3,8").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.interpolation", "slerp").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.silhouette.fill_holes", "false").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.fit2d.min_step_angle_deg", "0.1").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.lift3d.body_height_m", "1.6").ok());
  ASSERT_TRUE(SetSolverOption(&changed, "solver.lift3d.scale_source", "taylor_minimum").ok());
  const auto listed = ListSolverOptions(changed);
  SolverOptions rebuilt;
  for (const auto& [key, value] : listed) {
    Status s = SetSolverOption(&rebuilt, key, value);
    EXPECT_TRUE(s.ok()) << key << " = " << value << ": " << s.message();
  }
  EXPECT_EQ(ListSolverOptions(rebuilt), listed);
  EXPECT_EQ(rebuilt.fit2d.angle_divisions, 12);
  EXPECT_EQ(rebuilt.background.method, BackgroundMethod::kMog2);
  EXPECT_EQ(rebuilt.keyframes.list, (std::vector<int>{0, 3, 8}));
  EXPECT_EQ(rebuilt.interpolation, InterpolationMode::kSlerp);
  EXPECT_FALSE(rebuilt.silhouette.fill_holes);
  EXPECT_DOUBLE_EQ(rebuilt.fit2d.min_step_angle_deg, 0.1);
  EXPECT_NEAR(rebuilt.lift3d.body.Height(), 1.6, 1e-12);
  EXPECT_EQ(rebuilt.lift3d.scale_source, ScaleSource::kTaylorMinimum);
}

TEST(SolverKeys, EveryKeyIsUniqueAndPrefixed) {
  std::set<std::string> seen;
  for (const auto& [key, value] : ListSolverOptions(SolverOptions{})) {
    EXPECT_EQ(key.rfind("solver.", 0), 0u) << key;
    EXPECT_TRUE(seen.insert(key).second) << key;
  }
  for (const char* expected : {"solver.silhouette.threshold",
                               "solver.fit2d.angle_divisions",
                               "solver.fit2d.min_step_angle_deg",
                               "solver.fit2d.foreshortening_divisions",
                               "solver.background.method",
                               "solver.keyframes",
                               "solver.interpolation"}) {
    EXPECT_EQ(seen.count(expected), 1u) << expected;
  }
}

TEST(SolverKeys, ErrorsNameKeyValueAndConstraint) {
  SolverOptions o;
  const std::pair<std::pair<const char*, const char*>, const char*> cases[] = {
      {{"solver.x", "1"}, "unknown key 'solver.x'"},
      {{"solver.fit2d.angle_divisions", "abc"},
       "solver.fit2d.angle_divisions = 'abc': not an integer"},
      {{"solver.fit2d.angle_divisions", "0"}, "fit2d.angle_divisions = 0: must be >= 2"},
      {{"solver.silhouette.threshold", "nan"},
       "solver.silhouette.threshold = 'nan': not a finite number"},
      {{"solver.silhouette.fill_holes", "yes"}, "not a boolean"},
      {{"solver.background.method", "vibe"}, "solver.background.method = 'vibe'"},
      {{"solver.keyframes", "every:x"}, "'x' is not an integer"},
      {{"solver.interpolation", "cubic"}, "solver.interpolation = 'cubic'"},
      {{"solver.lift3d.body_height_m", "-1"}, "must be > 0"},
  };
  for (const auto& [kv, expected] : cases) {
    Status s = SetSolverOption(&o, kv.first, kv.second);
    ASSERT_FALSE(s.ok()) << kv.first;
    EXPECT_NE(s.message().find(expected), std::string::npos) << s.message();
  }
  // Failed sets leave the options unchanged.
  EXPECT_EQ(ListSolverOptions(o), ListSolverOptions(SolverOptions{}));
}

}  // namespace
}  // namespace silmocap

#include "core/parameter_space.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace laylearn {
namespace {

const char* kTwoDims = R"(
- {name: slowdown_dist, unit: mm, initial: 200, increment: 10, lower: 0, upper: 1000}
- {name: slowdown_factor, initial: 0.8, increment: 0.05, lower: 0, upper: 1}
)";

std::string error_of(const std::string& yaml) {
  try {
    ParameterSpace::from_config(ConfigNode::parse(yaml, "space.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterSpace, ReadsDimensionsInOrder) {
  auto space = ParameterSpace::from_config(ConfigNode::parse(kTwoDims, "space.yaml"));
  ASSERT_EQ(space.size(), 2u);
  EXPECT_EQ(space[0].name, "slowdown_dist");
  EXPECT_EQ(space[0].unit, "mm");
  EXPECT_DOUBLE_EQ(space[1].increment, 0.05);
  EXPECT_EQ(space.initial(), (Eigen::Vector2d(200, 0.8)));
  EXPECT_EQ(*space.index_of("slowdown_factor"), 1u);
  EXPECT_FALSE(space.index_of("nope").has_value());
}

TEST(ParameterSpace, ClampsToBounds) {
  auto space = ParameterSpace::from_config(ConfigNode::parse(kTwoDims, "space.yaml"));
  EXPECT_EQ(space.clamp(Eigen::Vector2d(-5, 1.2)), (Eigen::Vector2d(0, 1)));
  EXPECT_TRUE(space.contains(Eigen::Vector2d(0, 1)));
  EXPECT_FALSE(space.contains(Eigen::Vector2d(0, 1.01)));
}

TEST(ParameterSpace, RefusesBadDimensionsNamingFileKeyAndLine) {
  EXPECT_EQ(error_of("- {name: a, initial: 1, increment: 0, lower: 0, upper: 2}"),
            "space.yaml:1: key '[0].increment': expected a number > 0, found '0'");
  EXPECT_EQ(error_of("- {name: a, initial: 3, increment: 1, lower: 0, upper: 2}"),
            "space.yaml:1: key '[0].initial': expected a number within [0, 2], found '3'");
  EXPECT_EQ(error_of("- {name: a, initial: .nan, increment: 1, lower: 0, upper: 2}"),
            "space.yaml:1: key '[0].initial': expected a finite number, found '.nan'");
  EXPECT_EQ(error_of("- {name: a, initial: x, increment: 1, lower: 0, upper: 2}"),
            "space.yaml:1: key '[0].initial': expected a number, found 'x'");
  EXPECT_EQ(error_of("- {name: a, initial: 1, increment: 1, lower: 0, upper: 2, colour: red}"),
            "space.yaml:1: key '[0].colour': expected one of the keys {name, unit, initial, increment, "
            "lower, upper}, found the unknown key 'colour'");
  EXPECT_EQ(error_of("- {name: a, initial: 1, increment: 1, lower: 0, upper: 2}\n"
                     "- {name: a, initial: 1, increment: 1, lower: 0, upper: 2}"),
            "space.yaml:2: key '[1].name': expected a name not used before, found 'a' again");
  EXPECT_EQ(error_of("- {name: a, increment: 1, lower: 0, upper: 2}"),
            "space.yaml:1: key '[0].initial': expected a value, found nothing (the key is missing)");
  EXPECT_EQ(error_of("[]"), "space.yaml:1: expected at least one dimension, found an empty list");
}

TEST(ParameterSpace, PolicyFromJsonNeedsEveryNameAndKnownNamesInBounds) {
  auto space = ParameterSpace::from_config(ConfigNode::parse(kTwoDims, "space.yaml"));
  nlohmann::json ok = {{"slowdown_dist", 150}, {"slowdown_factor", 1.0}};
  EXPECT_EQ(space.from_json(ok, "p.json"), (Eigen::Vector2d(150, 1.0)));
  EXPECT_THROW(space.from_json({{"slowdown_dist", 150}}, "p.json"), InputError);
  EXPECT_THROW(space.from_json({{"slowdown_dist", 150}, {"slowdown_factor", 2}}, "p.json"), InputError);
  nlohmann::json extra = ok;
  extra["x"] = 1;
  EXPECT_THROW(space.from_json(extra, "p.json"), InputError);
  EXPECT_EQ(space.to_json(Eigen::Vector2d(150, 1.0)), ok);
}

TEST(ParameterSpace, ConstructorChecksInvariants) {
  EXPECT_THROW(ParameterSpace(std::vector<Dimension>{}), std::invalid_argument);
  EXPECT_THROW(ParameterSpace({{"a", "", 1, -1, 0, 2}}), std::invalid_argument);
  EXPECT_THROW(ParameterSpace({{"a", "", 1, 1, 0, 2}, {"a", "", 1, 1, 0, 2}}), std::invalid_argument);
  EXPECT_NO_THROW(ParameterSpace({{"a", "", 1, 1, 0, 2}}));
}

}  // namespace
}  // namespace laylearn

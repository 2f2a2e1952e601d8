// Reading configs/perception.yaml: defaults, every key checked.
#include <gtest/gtest.h>

#include <string>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "robot/perception_config.hpp"

namespace laylearn {
namespace {

PerceptionConfig parse(const std::string& text) {
  return read_perception_config(ConfigNode::parse(text, "test.yaml"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionConfig, ShippedFileHoldsTheDocumentedDefaults) {
  const auto c =
      load_perception_config(std::string(LAYLEARN_SOURCE_DIR) + "/configs/perception.yaml");
  const PerceptionConfig d;
  EXPECT_EQ(c.camera.frame_rate_hz, d.camera.frame_rate_hz);
  EXPECT_EQ(c.camera.fov_horizontal_deg, 56.9);
  EXPECT_EQ(c.camera.fov_vertical_deg, 45.2);
  EXPECT_EQ(c.camera.width_px, 208);
  EXPECT_EQ(c.camera.height_px, 160);
  EXPECT_EQ(c.camera.latency_ms, 65);  // one 33 ms frame of processing + the 32 ms buffer
  EXPECT_EQ(c.camera.latency_ms, d.camera.latency_ms);
  EXPECT_EQ(c.ball.size_noise_sd_px, d.ball.size_noise_sd_px);
  EXPECT_EQ(c.ball.pixel_quantisation, d.ball.pixel_quantisation);
  EXPECT_TRUE(c.ball.image_edge_clipping);
  EXPECT_EQ(c.ball.image_edge_clipping, d.ball.image_edge_clipping);
  EXPECT_EQ(c.ball.bearing_noise_sd_deg, d.ball.bearing_noise_sd_deg);
  EXPECT_EQ(c.ball.miss_probability, d.ball.miss_probability);
  EXPECT_EQ(c.ball.min_diameter_px, d.ball.min_diameter_px);
  EXPECT_EQ(c.ball.persist_frames, d.ball.persist_frames);
  EXPECT_EQ(c.ball.reference_x_mm, d.ball.reference_x_mm);
  EXPECT_EQ(c.ball.reference_y_mm, d.ball.reference_y_mm);
  EXPECT_EQ(c.localisation.position_sd_mm, d.localisation.position_sd_mm);
  EXPECT_EQ(c.localisation.heading_sd_deg, d.localisation.heading_sd_deg);
  EXPECT_EQ(c.head_tracker.gain, d.head_tracker.gain);
  EXPECT_EQ(c.head_tracker.scan_pan_limit_deg, d.head_tracker.scan_pan_limit_deg);
  EXPECT_EQ(c.head_tracker.scan_pan_speed_deg_s, d.head_tracker.scan_pan_speed_deg_s);
  EXPECT_EQ(c.head_tracker.scan_pitches_deg, d.head_tracker.scan_pitches_deg);
}

TEST(PerceptionConfig, ReadsGivenValues) {
  const auto c = parse(
      "ball: {size_noise_sd_px: 1.5, persist_frames: 0, reference_point_mm: [100, -5]}\n"
      "localisation: {heading_sd_deg: 0}\nhead_tracker: {scan_pitches_deg: [-10]}\n");
  EXPECT_EQ(c.ball.size_noise_sd_px, 1.5);
  EXPECT_EQ(c.ball.persist_frames, 0);
  EXPECT_EQ(c.ball.reference_x_mm, 100);
  EXPECT_EQ(c.ball.reference_y_mm, -5);
  EXPECT_EQ(c.localisation.heading_sd_deg, 0);
  EXPECT_EQ(c.localisation.position_sd_mm, 100);  // untouched default
  EXPECT_EQ(c.head_tracker.scan_pitches_deg, std::vector<double>{-10});
}

TEST(PerceptionConfig, BadValuesNameTheFileKeyAndWhatWasExpected) {
  auto e = error_of("ball: {miss_probability: 1.5}\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("ball.miss_probability"), std::string::npos) << e;
  EXPECT_NE(e.find("a probability in [0, 1]"), std::string::npos) << e;
  EXPECT_NE(e.find("1.5"), std::string::npos) << e;
  e = error_of("ball: {size_noise: 1}\n");
  EXPECT_NE(e.find("size_noise"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(error_of("camera: {width_px: 20.5}\n").find("camera.width_px"), std::string::npos);
  EXPECT_NE(error_of("localisation: {position_sd_mm: -1}\n").find("position_sd_mm"),
            std::string::npos);
  EXPECT_NE(error_of("ball: {reference_point_mm: [1, 2, 3]}\n").find("reference_point_mm"),
            std::string::npos);
  EXPECT_NE(error_of("head_tracker: {scan_pitches_deg: []}\n").find("scan_pitches_deg"),
            std::string::npos);
  EXPECT_NE(error_of("head_tracker: {scan_pitches_deg: [-100]}\n").find("scan_pitches_deg[0]"),
            std::string::npos);
  EXPECT_NE(error_of("ball: {pixel_quantisation: maybe}\n").find("pixel_quantisation"),
            std::string::npos);
  EXPECT_NE(error_of("ball: 3\n").find("ball"), std::string::npos);
  EXPECT_NE(error_of("sensors: {}\n").find("unknown key 'sensors'"), std::string::npos);
}

TEST(PerceptionConfig, EachSenseHasItsOwnStreamFromTheTrialSeed) {
  const Seed trial = Seed(2004).child("acquisition").child(3);
  Rng a = ball_perception_rng(trial), b = ball_perception_rng(trial);
  EXPECT_EQ(a.next_u64(), b.next_u64());
  Rng ball = ball_perception_rng(trial), loc = localisation_rng(trial);
  EXPECT_NE(ball.next_u64(), loc.next_u64());
  Rng other = ball_perception_rng(Seed(2004).child("acquisition").child(4));
  EXPECT_NE(ball_perception_rng(trial).next_u64(), other.next_u64());
}

}  // namespace
}  // namespace laylearn

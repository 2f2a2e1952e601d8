// scripts/acquisition_attempts.py on hand-made trial records and a hand-made trace.
#include <gtest/gtest.h>

#include <string>

#include "../layered/run_fixture.hpp"
#include "run_script.hpp"

namespace laylearn {
namespace {

using testing::ScriptRun;

ScriptRun run_script(const std::string& args) {
  return testing::run_script("acquisition_attempts.py", args);
}

std::string record(bool success, double percept_deg, double true_deg, double true_mm, bool edge) {
  return std::string("{\"success\":") + (success ? "true" : "false") +
         ",\"attempted\":true,\"attempt_percept_angle_deg\":" + std::to_string(percept_deg) +
         ",\"attempt_true_angle_deg\":" + std::to_string(true_deg) +
         ",\"attempt_true_distance_mm\":" + std::to_string(true_mm) +
         ",\"attempt_percept_at_image_edge\":" + (edge ? "true" : "false") + "}\n";
}

class AcquisitionAttemptsScript : public testing::TempDirTest {};

TEST_F(AcquisitionAttemptsScript, TabulatesSuccessPerAttemptByTheAngleError) {
  // Four attempts and a time-out. Angle errors 2, 7, 25 and 3 deg; the first three with the
  // blob cut by the image edge.
  const auto f =
      write("r.jsonl", record(true, 12, 10, 70, true) + record(true, -3, 4, 72, true) +
                           record(false, 15, -10, 95, true) + record(false, 1, -2, 66, false) +
                           "{\"success\":false,\"attempted\":false}\n");
  const ScriptRun r = run_script(f.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4 attempts, 2/4 = 50% captured"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cut by the image edge 3 (2/3 = 67%), whole 1 (0/1 = 0%)"),
            std::string::npos)
      << r.out;
  // The cut-blob table: one attempt in [0, 5) (captured), one in [5, 10), one in [20, 40).
  const auto cut = r.out.find("Blob cut by the image edge");
  const auto whole = r.out.find("Blob whole in the image");
  ASSERT_NE(cut, std::string::npos);
  ASSERT_NE(whole, std::string::npos);
  const std::string cut_table = r.out.substr(cut, whole - cut);
  EXPECT_NE(cut_table.find("| [0, 5) | 1 | 1/1 = 100% |"), std::string::npos) << cut_table;
  EXPECT_NE(cut_table.find("| [5, 10) | 1 | 1/1 = 100% |"), std::string::npos) << cut_table;
  EXPECT_NE(cut_table.find("| [20, 40) | 1 | 0/1 = 0% |"), std::string::npos) << cut_table;
  EXPECT_EQ(cut_table.find("| [10, 20)"), std::string::npos) << cut_table;
  // By true distance: 66 and 70 fall in [65, 70) and [70, 75).
  EXPECT_NE(r.out.find("| [65, 70) | 1 | 0/1 = 0% |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| [90, 100) | 1 | 0/1 = 0% |"), std::string::npos) << r.out;
}

TEST_F(AcquisitionAttemptsScript, PutsTheBallInTheRobotsFrameFromATrace) {
  // Robot at the origin facing +y (heading 90 deg): a ball at world (-10, 140) is 140 mm ahead
  // and 10 mm to the left; at the verdict, at (-40, 137), 137 ahead and 40 to the left.
  auto frame = [](double bx, double by, const char* state, const char* events) {
    return std::string(
               "{\"t\":0,\"trial\":3,\"robot\":{\"x_mm\":0,\"y_mm\":0,\"heading_deg\":90},") +
           "\"ball\":{\"x_mm\":" + std::to_string(bx) + ",\"y_mm\":" + std::to_string(by) +
           "},\"head\":{\"tilt_deg\":-64.5,\"pan_deg\":0,\"nod_deg\":0},\"percept\":{\"seen\":true,"
           "\"angle_deg\":4.0,\"distance_mm\":120.0,\"at_image_edge\":true},\"state\":\"" +
           state + "\",\"events\":[" + events + "]}\n";
  };
  const auto t = write("t.jsonl", frame(-10, 140, "walk_slow", "\"capture_attempt\"") +
                                      frame(-20, 139, "capture", "") +
                                      frame(-40, 137, "sense", "\"success\""));
  const ScriptRun r = run_script("--trace " + t.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("| 3 | success | (140, 10) | 4.0 deg, 120 mm | (137, 40) | +30 | -64.5 |"),
            std::string::npos)
      << r.out;
}

TEST_F(AcquisitionAttemptsScript, BadInputExitsWithStatusTwo) {
  EXPECT_EQ(run_script((dir_ / "none.jsonl").string()).status, 2);
  EXPECT_EQ(run_script(write("bad.jsonl", "{not json\n").string()).status, 2);
  EXPECT_EQ(
      run_script(write("short.jsonl", "{\"success\":true,\"attempted\":true}\n").string()).status,
      2);
  EXPECT_EQ(run_script("").status, 2);
}

}  // namespace
}  // namespace laylearn

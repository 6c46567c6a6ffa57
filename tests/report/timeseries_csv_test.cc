// timeseries.csv: header with units, one row per sample, a constant column count, %.9g numbers.
#include "report/timeseries_csv.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "tests/common/recording_fixtures.h"

namespace ukemi {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

TEST(TimeseriesCsvTest, HeaderNamesCarryUnits) {
  const std::vector<std::string> c = TimeseriesColumns(testing::MakeRecording(3));
  ASSERT_GE(c.size(), 21u);
  EXPECT_EQ(c[0], "t_s");
  EXPECT_EQ(c[1], "phase");
  EXPECT_EQ(c[2], "base_x_m");
  EXPECT_EQ(c[5], "base_qw");
  for (const char* name : {"com_z_m", "com_vz_mps", "imu_az_mps2", "imu_wz_radps", "R_KNEE_P_q_rad",
                           "R_KNEE_P_qd_radps", "R_KNEE_P_tau_Nm", "R_KNEE_P_K_Nm_per_rad",
                           "R_KNEE_P_B_Nms_per_rad", "L_ANKLE_R_LINK_fn_N"})
    EXPECT_NE(std::find(c.begin(), c.end(), name), c.end()) << name;
  EXPECT_EQ(c.size(), 21u + 2 * 5 + 2);
}

TEST(TimeseriesCsvTest, PrismaticJointsGetMetreUnits) {
  Recording rec = testing::MakeRecording(2);
  rec.joint_names = {"slider"};
  RobotDescription robot;
  BodyDescription body;
  body.name = "mass";
  body.joint.name = "slider";
  body.joint.type = JointType::kPrismatic;
  robot.bodies.push_back(body);
  const std::vector<std::string> c = TimeseriesColumns(rec, &robot);
  EXPECT_NE(std::find(c.begin(), c.end(), "slider_q_m"), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), "slider_tau_N"), c.end());
}

TEST(TimeseriesCsvTest, OneRowPerSampleWithConstantColumnCount) {
  Recording rec = testing::MakeRecording(11, 0.1);
  rec.phase[4] = "falling, fast";  // needs quoting
  std::ostringstream out;
  WriteTimeseriesCsv(out, rec);
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 12u);
  const size_t columns = TimeseriesColumns(rec).size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i == 5) continue;  // the quoted phase holds a comma
    EXPECT_EQ(Split(lines[i]).size(), columns) << lines[i];
  }
  EXPECT_NE(lines[5].find("\"falling, fast\""), std::string::npos);
  EXPECT_EQ(Split(lines[2])[0], "0.1");
  EXPECT_EQ(Split(lines[2])[1], "standing");
  EXPECT_EQ(Split(lines[2])[4], "0.79");
  EXPECT_EQ(Split(lines[2])[5], "1");  // qw of the identity
}

TEST(TimeseriesCsvTest, NineSignificantDigitsAndDeterministic) {
  Recording rec = testing::MakeRecording(2);
  rec.t[1] = 1.0 / 3.0;
  std::ostringstream a, b;
  WriteTimeseriesCsv(a, rec);
  WriteTimeseriesCsv(b, rec);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(Split(Lines(a.str())[2])[0], "0.333333333");
}

TEST(TimeseriesCsvTest, QuaternionOfAQuarterTurnAboutZ) {
  Recording rec = testing::MakeRecording(1);
  rec.base[0].R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::ostringstream out;
  WriteTimeseriesCsv(out, rec);
  const std::vector<std::string> row = Split(Lines(out.str())[1]);
  EXPECT_NEAR(std::stod(row[5]), std::sqrt(0.5), 1e-8);
  EXPECT_NEAR(std::stod(row[8]), std::sqrt(0.5), 1e-8);
}

}  // namespace
}  // namespace ukemi

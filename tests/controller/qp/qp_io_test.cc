// The QP dump format (controller/qp/qp_io): a dump read back is the same problem to the bit, and a
// malformed file is refused with its line.
#include "controller/qp/qp_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "tests/controller/qp/qp_fixtures.h"

namespace ukemi::qp {
namespace {

using testing::Fixture;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ukemi_qp_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

bool BitwiseEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    if (x == 0 && std::signbit(x) != std::signbit(y)) return false;
  }
  return true;
}

void ExpectSameProblem(const QpProblem& a, const QpProblem& b) {
  EXPECT_TRUE(BitwiseEqual(a.H, b.H));
  EXPECT_TRUE(BitwiseEqual(a.g, b.g));
  EXPECT_TRUE(BitwiseEqual(a.A_eq, b.A_eq));
  EXPECT_TRUE(BitwiseEqual(a.b_eq, b.b_eq));
  EXPECT_TRUE(BitwiseEqual(a.C, b.C));
  EXPECT_TRUE(BitwiseEqual(a.c_lower, b.c_lower));
  EXPECT_TRUE(BitwiseEqual(a.c_upper, b.c_upper));
  EXPECT_TRUE(BitwiseEqual(a.x_lower, b.x_lower));
  EXPECT_TRUE(BitwiseEqual(a.x_upper, b.x_upper));
}

TEST(QpIoTest, RoundTripIsExact) {
  for (const Fixture& f : testing::BuiltinFixtures()) {
    if (f.expected == QpStatus::kInvalidProblem) continue;  // Sizes may not match n.
    const std::string path = TempPath(f.name + ".qp");
    std::string error;
    ASSERT_TRUE(WriteQpProblem(f.problem, path, &error)) << error;
    const auto read = ReadQpProblem(path, &error);
    ASSERT_TRUE(read.has_value()) << f.name << ": " << error;
    ExpectSameProblem(f.problem, *read);
    EXPECT_EQ(FormatQpProblem(*read), FormatQpProblem(f.problem));  // Deterministic.
    std::filesystem::remove(path);
  }
  // Awkward values.
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2) * (1.0 / 3);
  p.g = Eigen::Vector2d(-0.0, 1e-310);
  p.A_eq.resize(0, 2);
  p.C = Eigen::RowVector2d(5e300, -1.0 / 7);
  p.c_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  p.c_upper = Eigen::VectorXd::Constant(1, 0.1);
  p.x_upper = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 2);
  std::string error;
  const auto read = ParseQpProblem(FormatQpProblem(p), &error);
  ASSERT_TRUE(read.has_value()) << error;
  ExpectSameProblem(p, *read);
}

TEST(QpIoTest, RejectsBadFilesWithLineNumber) {
  QpProblem p = testing::RandomProblem({3, 1, 2, true, true}, 5);
  const std::string good = FormatQpProblem(p);
  std::vector<std::string> lines;
  for (size_t start = 0; start < good.size();) {
    const size_t end = good.find('\n', start);
    lines.push_back(good.substr(start, end - start));
    start = end + 1;
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + '\n';
    return s;
  };
  struct Bad {
    std::string text;
    int line;
  };
  std::vector<Bad> bad;
  {
    auto v = lines;
    v[0] = "ukemi-qp 2";
    bad.push_back({join(v), 1});
  }
  {
    auto v = lines;
    v[3] = "1 2 x";  // Second row of H.
    bad.push_back({join(v), 4});
  }
  {
    auto v = lines;
    v[4] = "1 2";  // Third row of H: too few numbers.
    bad.push_back({join(v), 5});
  }
  {
    auto v = lines;
    v[1] = "n -3";
    bad.push_back({join(v), 2});
  }
  {
    auto v = lines;
    v.resize(8);  // Truncated.
    bad.push_back({join(v), 9});
  }
  {
    auto v = lines;
    v.back() = "the end";
    bad.push_back({join(v), static_cast<int>(v.size())});
  }
  {
    auto v = lines;
    v[2] = "H 100000 100000";  // Absurd size: rejected before any allocation.
    bad.push_back({join(v), 3});
  }
  bad.push_back({"", 1});
  bad.push_back({std::string("\0\1\2garbage", 10), 1});
  for (const Bad& b : bad) {
    const std::string path = TempPath("bad.qp");
    {
      std::ofstream out(path, std::ios::binary);
      out << b.text;
    }
    std::string error;
    EXPECT_FALSE(ReadQpProblem(path, &error).has_value()) << b.text;
    EXPECT_NE(error.find(path + ":" + std::to_string(b.line) + ":"), std::string::npos)
        << "expected line " << b.line << ", got: " << error;
    std::filesystem::remove(path);
  }
  std::string error;
  EXPECT_FALSE(ReadQpProblem("/nonexistent/dir/x.qp", &error).has_value());
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace ukemi::qp

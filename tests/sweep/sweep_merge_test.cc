// Merging a sweep's run folders (sweep/): collecting shards, refusing mixed sweeps, missing
// runs, sweep.csv / junit.xml text, push boundaries, and the PNG maps' bytes.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "image/png_writer.h"
#include "sweep/push_boundary.h"
#include "sweep/sweep_maps.h"
#include "sweep/sweep_outputs.h"
#include "tests/sweep/synthetic_sweep.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using sweep_test::SyntheticSweep;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("ukemi_sweep_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string Sub(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepMerge, ShardsCombine) {
  TempDir tmp;
  const SyntheticSweep sweep;
  for (size_t i = 0; i < sweep.runs(); ++i) sweep.Write(tmp.Sub(i % 2 ? "b" : "a"), i);
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a"), tmp.Sub("b")}, error);
  ASSERT_TRUE(results) << error;
  EXPECT_TRUE(results->complete());
  EXPECT_EQ(results->found.size(), 12u);
  for (size_t i = 0; i < results->found.size(); ++i) EXPECT_EQ(results->found[i].record.index, i);
  EXPECT_EQ(results->metric_keys,
            (std::vector<std::string>{"imu_peak_mps2", "joint_limit_hits", "first_impact_bodies",
                                      "rest_time_s"}));  // realtime_factor is timing.
}

TEST(SweepMerge, MissingRunsAreListed) {
  TempDir tmp;
  const SyntheticSweep sweep;
  for (size_t i : {0, 1, 2, 5, 6, 7, 8, 9, 10}) sweep.Write(tmp.Sub("a"), i);
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  EXPECT_FALSE(results->complete());
  EXPECT_EQ(results->missing, (std::vector<IndexRange>{{3, 4}, {11, 11}}));
  EXPECT_EQ(results->missing_count, 3u);
}

TEST(SweepMerge, InterruptedRunsAreNotFinished) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  auto record = ReadRunRecord(tmp.Sub("a/runs/4/run.json"), error);
  ASSERT_TRUE(record) << error;
  record->exit_code = 130;
  WriteRunRecord(tmp.Sub("a/runs/4/run.json"), *record);
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  EXPECT_EQ(results->missing, (std::vector<IndexRange>{{4, 4}}));
}

TEST(SweepMerge, RunFoldersBeingWrittenAreNotRuns) {
  // runs/4 is being written (or its writer was killed): only its temporary folder exists.
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  fs::rename(tmp.Sub("a/runs/4"), tmp.Sub("a/runs/4.tmp.12345"));
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  EXPECT_EQ(results->missing, (std::vector<IndexRange>{{4, 4}}));
}

TEST(SweepMerge, RefusesMixedSweeps) {
  TempDir tmp;
  SyntheticSweep one, other;
  other.id = "0123456789abcdef";
  other.scenario = "other";
  one.Write(tmp.Sub("a"), 0);
  other.Write(tmp.Sub("b"), 1);
  std::string error;
  EXPECT_FALSE(CollectSweepResults({tmp.Sub("a"), tmp.Sub("b")}, error));
  EXPECT_EQ(error, "refusing to merge different sweeps: " + tmp.Sub("b") +
                       "/runs/1/run.json is of sweep 0123456789abcdef ('other', 12 runs), " +
                       tmp.Sub("a") + " of sweep 00000000deadbeef ('synthetic', 12 runs)");
}

TEST(SweepMerge, NoRuns) {
  TempDir tmp;
  std::string error;
  EXPECT_FALSE(CollectSweepResults({tmp.Sub("nothing")}, error));
  EXPECT_EQ(error, "no finished sweep runs in " + tmp.Sub("nothing") +
                       " (looked for runs/<index>/run.json)");
}

TEST(SweepMerge, MalformedRunRecord) {
  TempDir tmp;
  fs::create_directories(tmp.Sub("a/runs/0"));
  std::ofstream(tmp.Sub("a/runs/0/run.json")) << "{\"sweep_id\": 3";
  std::string error;
  EXPECT_FALSE(CollectSweepResults({tmp.Sub("a")}, error));
  EXPECT_EQ(error.rfind(tmp.Sub("a/runs/0/run.json") + ": not a run record: ", 0), 0u) << error;
}

/// Every input is checked: a summary.json that is truncated, of another scenario or run, or
/// missing, and a run.json in another run's folder, are named, never merged as rows.
std::string CollectError(const std::string& dir) {
  std::string error;
  EXPECT_FALSE(CollectSweepResults({dir}, error));
  return error;
}

TEST(SweepMerge, TruncatedSummaryIsNamed) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  const std::string path = tmp.Sub("a/runs/2/summary.json");
  const std::string text = Read(path);
  std::ofstream(path, std::ios::trunc) << text.substr(0, text.size() / 2);
  const std::string error = CollectError(tmp.Sub("a"));
  EXPECT_EQ(error.rfind(path + ": truncated or not JSON (", 0), 0u) << error;
}

TEST(SweepMerge, SummaryOfAnotherScenarioIsNamed) {
  TempDir tmp;
  SyntheticSweep sweep, other;
  other.scenario = "other";
  sweep.WriteAll(tmp.Sub("a"));
  other.Write(tmp.Sub("b"), 3);
  fs::copy_file(tmp.Sub("b/runs/3/summary.json"), tmp.Sub("a/runs/3/summary.json"),
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/3/summary.json") +
                ": the summary of another scenario ('other'; run.json's is 'synthetic')");
}

TEST(SweepMerge, SummaryOfAnotherRunIsNamed) {
  TempDir tmp;
  const SyntheticSweep sweep;  // Run 0 passes, run 11 fails.
  sweep.WriteAll(tmp.Sub("a"));
  fs::copy_file(tmp.Sub("a/runs/11/summary.json"), tmp.Sub("a/runs/0/summary.json"),
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/0/summary.json") +
                ": not this run's summary (it says passed: false, run.json true)");
}

TEST(SweepMerge, ForeignJsonIsNamed) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  std::ofstream(tmp.Sub("a/runs/5/summary.json"), std::ios::trunc) << "[1, 2, 3]\n";
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/5/summary.json") + ": not a run summary (a JSON array)");
  std::ofstream(tmp.Sub("a/runs/5/summary.json"), std::ios::trunc)
      << R"({"scenario": "synthetic", "passed": true, "complete": true})";
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/5/summary.json") + ": not a run summary (no \"metrics\" object)");
}

TEST(SweepMerge, MissingSummaryOfARunWithAVerdictIsNamed) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  fs::remove(tmp.Sub("a/runs/7/summary.json"));
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/7/summary.json") + ": missing (run.json gives the run a verdict)");
}

TEST(SweepMerge, RunRecordInAnotherRunsFolderIsNamed) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  fs::copy_file(tmp.Sub("a/runs/4/run.json"), tmp.Sub("a/runs/6/run.json"),
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(CollectError(tmp.Sub("a")),
            tmp.Sub("a/runs/6/run.json") + ": the record of run 4, in the folder of run 6");
}

/// One finished run of a sweep of 10^9: the missing runs are one range, and every file is
/// small (sweep.json and junit.xml held 10^9 entries before).
TEST(SweepMerge, SparseOutputsForAHugeSweep) {
  TempDir tmp;
  SyntheticSweep sweep;
  sweep.magnitudes = 333333334;  // × 3 directions: 1000000002 runs.
  sweep.Write(tmp.Sub("a"), 0);
  sweep.Write(tmp.Sub("a"), 5);
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  EXPECT_EQ(results->missing, (std::vector<IndexRange>{{1, 4}, {6, sweep.runs() - 1}}));
  EXPECT_EQ(results->missing_count, sweep.runs() - 2);
  WriteSweepJson(tmp.Sub("sweep.json"), *results, ComputePushBoundaries(*results));
  WriteSweepJunit(tmp.Sub("junit.xml"), *results);
  WriteSweepCsv(tmp.Sub("sweep.csv"), *results);
  const nlohmann::json j = nlohmann::json::parse(Read(tmp.Sub("sweep.json")));
  EXPECT_EQ(j["missing"], nlohmann::json::parse("[[1, 4], [6, 1000000001]]"));
  EXPECT_EQ(j["missing_runs"], 1000000000u);
  EXPECT_EQ(j["results"].size(), 2u);
  const std::string xml = Read(tmp.Sub("junit.xml"));
  EXPECT_NE(xml.find("<testsuites tests=\"4\" failures=\"0\" errors=\"2\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"runs 6 to 1000000001\">\n      <error message=\"missing: these "
                     "999999996 runs have no results\"/>"),
            std::string::npos)
      << xml;
  EXPECT_LT(fs::file_size(tmp.Sub("junit.xml")), 2000u);
}

/// sweep.json is streamed a run at a time in the layout nlohmann's dump(2) gives the whole.
TEST(SweepMerge, StreamedJsonIsTheWholeDocumentsDump) {
  TempDir tmp;
  const SyntheticSweep sweep;
  for (size_t i : {0, 1, 2, 5, 6}) sweep.Write(tmp.Sub("a"), i);
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  WriteSweepJson(tmp.Sub("sweep.json"), *results, ComputePushBoundaries(*results));
  const std::string text = Read(tmp.Sub("sweep.json"));
  EXPECT_EQ(text, nlohmann::ordered_json::parse(text).dump(2) + "\n");
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["results"].size(), 5u);
  EXPECT_EQ(j["results"][3]["index"], 5);
  EXPECT_EQ(j["results"][3]["metrics"]["imu_peak_mps2"], 20);
}

TEST(SweepMerge, CsvText) {
  TempDir tmp;
  SyntheticSweep sweep;
  sweep.magnitudes = 2;
  sweep.directions = 1;
  sweep.pass_up_to = 150;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  WriteSweepCsv(tmp.Sub("sweep.csv"), *results);
  EXPECT_EQ(Read(tmp.Sub("sweep.csv")),
            "index,push.1.magnitude [N],push.1.direction [rad],passed,exit_code,complete,"
            "imu_peak_mps2,joint_limit_hits,first_impact_bodies,rest_time_s\n"
            "0,100,0,true,0,true,10,0,L_foot;R_foot,\n"
            "1,200,0,false,1,true,20,0,L_foot;R_foot,\n");
}

TEST(SweepMerge, JunitHasOneCasePerRun) {
  TempDir tmp;
  const SyntheticSweep sweep;
  for (size_t i = 0; i < 11; ++i) sweep.Write(tmp.Sub("a"), i);
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  WriteSweepJunit(tmp.Sub("junit.xml"), *results);
  const std::string xml = Read(tmp.Sub("junit.xml"));
  EXPECT_NE(xml.find("<testsuites tests=\"12\" failures=\"5\" errors=\"1\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"run 0: push.1.magnitude=100 N, push.1.direction=0 deg\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("expect imu peak &lt; 8 g (line 5): measured 30\n</failure>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"run 11\">\n      <error message=\"missing"), std::string::npos);
}

TEST(SweepMerge, PushBoundaryPerDirection) {
  TempDir tmp;
  SyntheticSweep sweep;
  sweep.pass_up_to = 250;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  const std::vector<PushBoundary> b = ComputePushBoundaries(*results);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[1].direction, "90 deg");
  EXPECT_DOUBLE_EQ(b[1].direction_rad, M_PI / 2);
  EXPECT_EQ(b[1].max_passed_N, 200.0);
  EXPECT_EQ(b[1].min_failed_N, 300.0);
}

/// The chunks of a PNG, checked (signature, CRCs); returns the inflated IDAT size.
size_t CheckPng(const std::string& png, uint32_t& width, uint32_t& height) {
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  auto u32 = [&](size_t at) {
    return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
           (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
  };
  std::string idat;
  for (size_t at = 8; at + 12 <= png.size();) {
    const uint32_t n = u32(at);
    const std::string type = png.substr(at + 4, 4);
    const std::string body = png.substr(at + 4, 4 + n);
    EXPECT_EQ(u32(at + 8 + n),
              crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())))
        << type;
    if (type == "IHDR") {
      width = u32(at + 8);
      height = u32(at + 12);
    }
    if (type == "IDAT") idat += png.substr(at + 8, n);
    at += 12 + n;
  }
  std::string raw(size_t(width) * height * 3 + height, '\0');
  uLongf size = static_cast<uLongf>(raw.size());
  EXPECT_EQ(
      uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())),
      Z_OK);
  return size;
}

TEST(SweepMaps, PngIsValid) {
  Image img(7, 3, {255, 0, 0});
  img.Fill(1, 1, 2, 1, {0, 0, 255});
  uint32_t w = 0, h = 0;
  const size_t inflated = CheckPng(EncodePng(img), w, h);
  EXPECT_EQ(inflated, 3u * (7 * 3 + 1));
  EXPECT_EQ(w, 7u);
  EXPECT_EQ(h, 3u);
}

TEST(SweepMaps, OneMapPerKindForTwoKeys) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  const std::vector<std::string> files = WriteSweepMaps(tmp.Sub("a"), *results, "imu_peak_mps2");
  ASSERT_EQ(files, (std::vector<std::string>{tmp.Sub("a/map_passed.png"),
                                             tmp.Sub("a/map_imu_peak_mps2.png")}));
  for (const std::string& f : files) {
    uint32_t w = 0, h = 0;
    const size_t inflated = CheckPng(Read(f), w, h);
    EXPECT_EQ(inflated, size_t(w) * h * 3 + h) << f;
    EXPECT_GT(w, 100u);
  }
}

}  // namespace
}  // namespace ukemi

namespace ukemi {
namespace {

TEST(SweepMaps, ManyValuesAreBinned) {
  TempDir tmp;
  SyntheticSweep sweep;
  sweep.magnitudes = 300;  // 300 distinct magnitudes on one axis: 200 bins.
  sweep.directions = 1;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  const auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  const std::vector<std::string> files = WriteSweepMaps(tmp.Sub("a"), *results, "imu_peak_mps2");
  ASSERT_EQ(files.size(), 2u);
  uint32_t w = 0, h = 0;
  const size_t inflated = CheckPng(Read(files[0]), w, h);
  EXPECT_EQ(inflated, size_t(w) * h * 3 + h);
  EXPECT_GE(w, 200u * 3);  // 200 cells of at least 3 px.
}

TEST(SweepMaps, NoMapsForThreeKeys) {
  TempDir tmp;
  const SyntheticSweep sweep;
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  auto results = CollectSweepResults({tmp.Sub("a")}, error);
  ASSERT_TRUE(results) << error;
  results->keys.push_back("ground.friction");
  results->units.push_back("");
  EXPECT_TRUE(WriteSweepMaps(tmp.Sub("a"), *results, "imu_peak_mps2").empty());
}

Rgb MapPixel(const Image& image, std::pair<int, int> at) {
  const std::uint8_t* p = image.at(at.first, at.second);
  return {p[0], p[1], p[2]};
}

SweepResults Collected(const SyntheticSweep& sweep, TempDir& tmp) {
  sweep.WriteAll(tmp.Sub("a"));
  std::string error;
  auto results = CollectSweepResults({tmp.Sub("a")}, error);
  EXPECT_TRUE(results) << error;
  return results ? *results : SweepResults{};
}

TEST(SweepMaps, DirectionTimesMagnitudeIsPolar) {
  // 4 magnitudes (100..400 N, passing up to 250 N) × 3 directions (0, 90, 180 deg).
  TempDir tmp;
  const SweepResults results = Collected(SyntheticSweep{}, tmp);
  const std::optional<SweepMapImage> map = DrawSweepMap(results, "imu_peak_mps2", true);
  ASSERT_TRUE(map);
  EXPECT_TRUE(map->polar);
  ASSERT_EQ(map->cell_centres.size(), 12u);
  const Rgb pass{46, 160, 67}, fail{214, 39, 40}, white{255, 255, 255};
  for (const auto& [key, at] : map->cell_centres) {
    const bool passed = key.rfind("100 N|", 0) == 0 || key.rfind("200 N|", 0) == 0;
    EXPECT_EQ(MapPixel(map->image, at), passed ? pass : fail) << key;
  }
  // The angle is the direction, counter-clockwise from +x (right): 90 deg above 0 deg's
  // height, 180 deg left of the centre; the radius grows with the magnitude.
  const auto at = [&](const std::string& key) { return map->cell_centres.at(key); };
  const auto c0 = at("100 N|0 deg"), c90 = at("100 N|90 deg"), c180 = at("100 N|180 deg");
  EXPECT_NEAR(c0.second, c180.second, 1);
  EXPECT_LT(c90.second, c0.second - 20);
  EXPECT_NEAR(c90.first, (c0.first + c180.first) / 2.0, 1);
  const double cx = (c0.first + c180.first) / 2.0, cy = c0.second;
  auto radius = [&](std::pair<int, int> p) { return std::hypot(p.first - cx, p.second - cy); };
  EXPECT_LT(radius(at("100 N|0 deg")), radius(at("200 N|0 deg")));
  EXPECT_LT(radius(at("200 N|0 deg")), radius(at("300 N|0 deg")));
  EXPECT_LT(radius(at("300 N|0 deg")), radius(at("400 N|0 deg")));
  EXPECT_NEAR(radius(at("400 N|90 deg")), radius(at("400 N|180 deg")), 1.5);
  // 250 deg (between 180 deg's sector, which ends at 225, and 0 deg's, from 315) holds no cell:
  // the background there. (The rings are labelled at 270 deg, the middle of that gap.)
  const double r = radius(at("300 N|0 deg")), a = 250 * M_PI / 180;
  EXPECT_EQ(MapPixel(map->image, {static_cast<int>(cx + r * std::cos(a)),
                                  static_cast<int>(cy - r * std::sin(a))}),
            white);
}

TEST(SweepMaps, OneDirectionIsAGridWithItsCellsInOrder) {
  TempDir tmp;
  SyntheticSweep sweep;
  sweep.directions = 1;
  const SweepResults results = Collected(sweep, tmp);
  const std::optional<SweepMapImage> map = DrawSweepMap(results, "imu_peak_mps2", true);
  ASSERT_TRUE(map);
  EXPECT_FALSE(map->polar);
  ASSERT_EQ(map->cell_centres.size(), 4u);
  const Rgb pass{46, 160, 67}, fail{214, 39, 40};
  int last_x = -1;
  for (const char* m : {"100 N", "200 N", "300 N", "400 N"}) {
    const auto at = map->cell_centres.at(std::string(m) + "|0 deg");
    EXPECT_EQ(MapPixel(map->image, at), m[0] <= '2' ? pass : fail) << m;
    EXPECT_GT(at.first, last_x) << m;  // magnitudes across, increasing
    last_x = at.first;
  }
  // Tick labels: ink under the cells and left of them.
  const auto first = map->cell_centres.at("100 N|0 deg");
  int below = 0, left = 0;
  for (int y = first.second + 25; y < first.second + 45 && y < map->image.height(); ++y)
    for (int x = 0; x < map->image.width(); ++x) below += MapPixel(map->image, {x, y})[0] < 128;
  for (int y = first.second - 8; y <= first.second + 8; ++y)
    for (int x = 0; x < first.first - 30; ++x) left += MapPixel(map->image, {x, y})[0] < 128;
  EXPECT_GT(below, 30);
  EXPECT_GT(left, 10);
}

TEST(SweepMaps, MapsAreDeterministic) {
  TempDir tmp;
  const SweepResults results = Collected(SyntheticSweep{}, tmp);
  const std::vector<std::string> a = WriteSweepMaps(tmp.Sub("x"), results, "imu_peak_mps2");
  const std::vector<std::string> b = WriteSweepMaps(tmp.Sub("y"), results, "imu_peak_mps2");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(Read(a[i]), Read(b[i])) << a[i];
    EXPECT_EQ(Read(a[i]), EncodePng(DrawSweepMap(results, "imu_peak_mps2", i == 0)->image));
  }
}

}  // namespace
}  // namespace ukemi

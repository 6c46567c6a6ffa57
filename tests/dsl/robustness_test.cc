// ParserRobustness: the fuzz corpus and the scenes, plus a few thousand seeded mutations of them
// (byte flips, insertions, deletions, truncations, splices), go through the parser; nothing may
// crash, throw or hang. Deterministic (fixed seed); the libFuzzer target explores further.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tests/dsl/dsl_test_util.h"
#include "tests/dsl/fuzz_harness.h"

namespace ukemi {
namespace {

std::vector<std::string> Corpus() {
  std::vector<std::string> out;
  for (const char* dir : {UKEMI_SOURCE_DIR "/tests/dsl/fuzz_corpus", UKEMI_SOURCE_DIR "/scenes",
                          UKEMI_SOURCE_DIR "/scenes/common"}) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::ostringstream os;
      os << in.rdbuf();
      out.push_back(os.str());
    }
  }
  return out;
}

std::string Mutate(const std::vector<std::string>& corpus, std::mt19937& rng) {
  static const std::vector<std::string> kPieces = {"(",
                                                   ")",
                                                   ",",
                                                   "{",
                                                   "}",
                                                   "[",
                                                   "]",
                                                   "\"",
                                                   "\\\n",
                                                   "\n",
                                                   "#",
                                                   "=",
                                                   "<",
                                                   ">",
                                                   "-",
                                                   "1e999",
                                                   "1e-3",
                                                   " m",
                                                   " s",
                                                   " deg",
                                                   " N/m",
                                                   " g",
                                                   "x720",
                                                   " at ",
                                                   " for ",
                                                   "include \"a.fall\"\n",
                                                   "expect ",
                                                   "push torso ",
                                                   "\n%%\nduration=",
                                                   "\n%%\npush.1.start=",
                                                   "\x01",
                                                   "\xff"};
  auto pick = [&](size_t n) {
    return n == 0 ? size_t{0} : std::uniform_int_distribution<size_t>(0, n - 1)(rng);
  };
  std::string s = corpus[pick(corpus.size())];
  const int edits = 1 + static_cast<int>(pick(4));
  for (int e = 0; e < edits; ++e) {
    const size_t at = pick(s.size() + 1);
    switch (pick(6)) {
      case 0:  // flip a byte
        if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1 << pick(8));
        break;
      case 1:  // insert a piece of syntax
        s.insert(at, kPieces[pick(kPieces.size())]);
        break;
      case 2:  // delete a range
        s.erase(at, pick(16));
        break;
      case 3:  // truncate
        s.resize(at);
        break;
      case 4: {  // splice another input
        const std::string& other = corpus[pick(corpus.size())];
        const size_t from = pick(other.size() + 1);
        s = s.substr(0, at) + other.substr(from, pick(200));
        break;
      }
      default:  // duplicate a chunk
        s.insert(at, s.substr(pick(s.size() + 1), pick(64)));
        break;
    }
  }
  return s;
}

TEST(ParserRobustness, CorpusAndSeededMutations) {
  const std::vector<std::string> corpus = Corpus();
  ASSERT_GE(corpus.size(), 20u);
  std::mt19937 rng(20240611);
  int inputs = 0;
  auto run = [&](const std::string& input) {
    ++inputs;
    EXPECT_NO_THROW(dsl_test::RunParserOnce(input)) << input;
  };
  for (const std::string& c : corpus) run(c);
  for (int i = 0; i < 3000; ++i) run(Mutate(corpus, rng));
  EXPECT_EQ(inputs, static_cast<int>(corpus.size()) + 3000);
}

TEST(ParserRobustness, PublicEntryPointOnTheCorpus) {
  // Through ParseScenarioText, in an empty folder: includes are simply not found.
  dsl_test::TempDir dir;
  for (const std::string& c : Corpus()) {
    DiagnosticList diags;
    EXPECT_NO_THROW((void)ParseScenarioText(c, dir.path() + "/x.fall", {}, diags));
  }
}

TEST(ParserRobustness, ErrorFloodStops) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "pussh torso\n";
  DiagnosticList diags;
  EXPECT_FALSE(ParseScenarioText(text, "t.fall", {}, diags));
  EXPECT_EQ(diags.error_count(), 100);
  EXPECT_EQ(diags.items().back().message, "too many errors (100); stopping here");
}

}  // namespace
}  // namespace ukemi

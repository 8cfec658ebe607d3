// `segrheo help` and the bash completion, end to end:
// - `help` lists the topics of docs/case-format.md; `help sweep` prints that section as it is in
//   the file; `help keys` lists the dotted keys of its tables, each of which a case file takes
//   (`check --set KEY=...` does not call it unknown); an unknown topic is a usage error with the
//   nearest topic.
// - The completion script offers, for each subcommand, exactly the options `SUBCOMMAND --help`
//   lists, and completes --set with the keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;

namespace {

using namespace segrheo_cli_test;  // NOLINT(google-build-using-namespace): the fixture

const fs::path kDoc = fs::path(SEGRHEO_SOURCE_DIR) / "docs" / "case-format.md";
const fs::path kCompletion =
    fs::path(SEGRHEO_SOURCE_DIR) / "scripts" / "completion" / "segrheo.bash";

using HelpCli = CliTest;

TEST_F(HelpCli, TopicsAreTheSectionsOfTheCaseFormat) {
  const auto list = segrheo("help");
  ASSERT_EQ(list.status, 0) << shown(list);
  for (const std::string topic : {"case", "set", "sweep", "calibration", "dem", "keys"})
    EXPECT_TRUE(contains(list.out, "  " + topic + " ")) << topic << "\n" << list.out;
  const auto sweep = segrheo("help sweep");
  ASSERT_EQ(sweep.status, 0) << shown(sweep);
  EXPECT_EQ(sweep.out.rfind("## Sweeps", 0), 0u) << sweep.out.substr(0, 100);
  EXPECT_TRUE(contains(read_text(kDoc), sweep.out));          // the section as it is in the file
  EXPECT_FALSE(contains(sweep.out, "## Calibrated values"));  // and no more
  const auto bad = segrheo("help swep");
  EXPECT_EQ(bad.status, 64) << shown(bad);
  EXPECT_TRUE(contains(bad.err, "did you mean 'sweep'")) << shown(bad);
}

TEST_F(HelpCli, EveryListedKeyIsAKeyOfACaseFile) {
  const auto keys = segrheo("help keys");
  ASSERT_EQ(keys.status, 0) << shown(keys);
  const auto lines = lines_of(keys.out);
  EXPECT_GT(lines.size(), 40u);
  const std::string kCase = quote((kCases / "fig2a_quadratic_literature.yaml").string());
  for (const std::string key :
       {"mixture.size_ratio", "segregation.neutral_mass", "solver.cells", "sweep.over", "dem.seed"})
    EXPECT_NE(std::find(lines.begin(), lines.end(), key), lines.end()) << key;
  // The keys of the DEM section belong to DEM case files; every other key a continuum case must
  // know (a value of 1 may be refused, the key may not be unknown).
  const std::string doc = read_text(kDoc);
  const std::string dem_part = doc.substr(doc.find("<!-- help: dem -->"));
  for (const auto& key : lines) {
    if (contains(dem_part, "`" + key + "`") || key.rfind("sweep.", 0) == 0) continue;
    const auto r = segrheo("check " + kCase + " --set " + key + "=1");
    EXPECT_FALSE(contains(r.err, "unknown key")) << key << "\n" << shown(r);
  }
}

// The options of `segrheo SUB --help`, as CLI11 prints them ("  --name ...").
std::set<std::string> help_options(const Result& r) {
  std::set<std::string> out;
  const std::regex option(R"(^\s+(?:-\w,)?(--[a-z][a-z-]*))");
  for (const auto& line : lines_of(r.out)) {
    std::smatch m;
    if (std::regex_search(line, m, option) && m[1] != "--help") out.insert(m[1]);
  }
  return out;
}

TEST_F(HelpCli, TheCompletionOffersEachSubcommandsOptions) {
  for (const std::string sub : {"check", "run", "calibrate", "compare", "fit", "sweep"}) {
    const auto help = segrheo(sub + " --help");
    ASSERT_EQ(help.status, 0) << shown(help);
    const std::string command =
        "bash -c " + quote("source " + kCompletion.string() + " && _segrheo_options " + sub);
    const auto listed = segrheo_cli_test::lines_of([&] {
      const fs::path out = work() / "options.txt";
      EXPECT_EQ(std::system((command + " > " + quote(out.string())).c_str()), 0);
      return read_text(out);
    }());
    std::set<std::string> completion;
    for (const auto& line : listed) {
      std::istringstream words(line);
      for (std::string w; words >> w;) completion.insert(w);
    }
    EXPECT_EQ(completion, help_options(help)) << sub;
  }
  // --set completes to the keys with '='.
  const std::string script = "source " + kCompletion.string() + " && COMP_WORDS=(" +
                             quote(kCli.string()) +
                             " run c.yaml --set segregation.neu) && COMP_CWORD=4 && _segrheo && "
                             "printf '%s\\n' \"${COMPREPLY[@]}\"";
  const fs::path out = work() / "reply.txt";
  ASSERT_EQ(std::system(("bash -c " + quote(script) + " > " + quote(out.string())).c_str()), 0);
  EXPECT_EQ(read_text(out), "segregation.neutral_mass=\n");
}

}  // namespace

// Overrides (--set KEY=VALUE) and sweep plans: an overridden value is read and validated as the
// file's own (a misspelt key gets the same "did you mean", a value out of range the same rule),
// and its problems are reported at the override, not at a line of the file; an override replaces
// a value a calibration file provides; the resolved case records the overrides and loads again to
// the same case. A sweep plan's axes parse ("V1,V2", lists inside [...], LOW:HIGH:N with its ends
// exact), its product varies the last axis fastest, zipped lists go side by side, and a bad plan
// is refused with what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/case_overrides.hpp"
#include "segrheo/io/summary_reader.hpp"
#include "segrheo/model/sweep_plan.hpp"
#include "test_files.hpp"

namespace segrheo {
namespace {

namespace fs = std::filesystem;

const std::string kCase =
    std::string(SEGRHEO_SOURCE_DIR) + "/cases/fig2a_quadratic_literature.yaml";
const std::string kCalibrated = std::string(SEGRHEO_SOURCE_DIR) + "/cases/fig2a_quadratic.yaml";

CaseOverrides set(std::initializer_list<std::string> arguments) {
  CaseOverrides out;
  for (const auto& a : arguments) out.push_back(parse_case_override(a));
  return out;
}

std::string issues_of(const ConfigError& e) {
  std::string s;
  for (const auto& i : e.issues()) s += i.to_string() + "\n";
  return s;
}

TEST(CaseOverrides, ParsesKeyAndValueAndRefusesMalformedArguments) {
  const auto o = parse_case_override("segregation.k=0.5");
  EXPECT_EQ(o.key, "segregation.k");
  EXPECT_EQ(o.value, "0.5");
  EXPECT_EQ(parse_case_override("output.times=[0, 10]").value, "[0, 10]");
  EXPECT_EQ(parse_case_override("a.b=x=y").value, "x=y");  // the first '=' splits
  for (const std::string bad : {"segregation.k", "=3", "a..b=1", "a.b c=1", "a.b=", "a.b=1\n2"})
    EXPECT_THROW((void)parse_case_override(bad), std::invalid_argument) << bad;
}

TEST(CaseOverrides, AnOverriddenValueIsTheOneRead) {
  const auto plain = load_case_file(kCase).value;
  const auto loaded = load_case_file(
      kCase, set({"mixture.large_fraction=0.3", "segregation.k=0.5", "solver.points=51"}));
  EXPECT_DOUBLE_EQ(loaded.value.mixture.large_fraction, 0.3);
  EXPECT_DOUBLE_EQ(loaded.value.segregation.parameters.reals.at("k"), 0.5);
  EXPECT_EQ(loaded.value.solver.points, 51);
  // A choice, and what it implies: linear alpha has no k.
  const auto linear = load_case_file(kCase, set({"segregation.alpha=linear"})).value;
  EXPECT_EQ(linear.segregation.parameters.choices.at("alpha"), "linear");
  EXPECT_EQ(linear.segregation.parameters.reals.count("k"), 0u);
  // Everything else as in the file.
  EXPECT_DOUBLE_EQ(loaded.value.flow.height, plain.flow.height);
  EXPECT_DOUBLE_EQ(loaded.value.rheology.parameters.reals.at("mu_s"),
                   plain.rheology.parameters.reals.at("mu_s"));
  // The last of two overrides of one key wins.
  EXPECT_DOUBLE_EQ(
      load_case_file(kCase, set({"flow.height=30", "flow.height=20"})).value.flow.height, 20.0);
}

TEST(CaseOverrides, AMisspeltKeyGetsTheFilesDidYouMeanAtTheOverride) {
  try {
    (void)load_case_file(kCase, set({"segregation.nuetral_mass=4"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << issues_of(e);
    const auto& i = e.issues()[0];
    EXPECT_EQ(i.file, kCase + " (--set segregation.nuetral_mass=4)");
    EXPECT_EQ(i.line, 0);
    EXPECT_NE(i.message.find("did you mean 'neutral_mass'"), std::string::npos) << i.message;
  }
  try {
    (void)load_case_file(kCase, set({"segregatoin.k=1"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(issues_of(e).find("(--set segregatoin.k=1): 'segregatoin': unknown key; did you "
                                "mean 'segregation'?"),
              std::string::npos)
        << issues_of(e);
  }
}

TEST(CaseOverrides, AValueOutOfRangeIsReportedAtTheOverrideOthersAtTheirLines) {
  // f_T = 1.5 is refused by the case's rules; a bad value in the file stays at its line.
  const std::string text =
      segrheo::testing::read_text(kCase) + "\n";  // the file as it is: no problem of its own
  try {
    (void)load_case_text(text, "x.yaml", set({"mixture.large_fraction=1.5", "flow.height=abc"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string all = issues_of(e);
    EXPECT_NE(all.find("x.yaml (--set mixture.large_fraction=1.5): 'mixture.large_fraction'"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("x.yaml (--set flow.height=abc): 'flow.height': must be a number, got "
                       "'abc'"),
              std::string::npos)
        << all;
    for (const auto& i : e.issues()) EXPECT_EQ(i.line, 0) << i.to_string();
  }
  // A path through a value of the file.
  try {
    (void)load_case_text(text, "x.yaml", set({"flow.height.x=1"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(issues_of(e).find("'flow.height' is a value in the file, not a section"),
              std::string::npos)
        << issues_of(e);
  }
}

// An item of a list by its index: a pair of three species by segregation.pairs[i].KEY (what fit,
// sweep and --set share), its problems at the override; an item that is not there, or a whole
// item, refused.
TEST(CaseOverrides, AnItemOfAListIsSetByItsKeys) {
  EXPECT_EQ(parse_case_override("segregation.pairs[1].k=2").key, "segregation.pairs[1].k");
  for (const std::string bad : {"a.b[x].c=1", "a.[0].c=1", "a.b[].c=1", "a.b[123].c=1", "a.b]=1"})
    EXPECT_THROW((void)parse_case_override(bad), std::invalid_argument) << bad;
  const std::string ternary = std::string(SEGRHEO_SOURCE_DIR) + "/cases/ternary_equal_volumes.yaml";
  const auto loaded =
      load_case_file(ternary,
                     set({"segregation.pairs[1].neutral_mass=9.5", "segregation.pairs[2].k=1"}))
          .value;
  EXPECT_DOUBLE_EQ(loaded.mixture.pairs[1].values.at("neutral_mass"), 9.5);
  EXPECT_DOUBLE_EQ(loaded.mixture.pairs[2].values.at("k"), 1.0);
  EXPECT_DOUBLE_EQ(loaded.mixture.pairs[0].values.at("neutral_mass"), 4.454);  // as in the file
  for (const auto& [argument, part] :
       {std::pair<std::string, std::string>{"segregation.pairs[1].neutral_mass=-1",
                                            "'segregation.pairs[1].neutral_mass'"},
        {"segregation.pairs[7].k=1", "no item 7"},
        {"segregation.pairs[1]=3", "set by its keys"},
        {"flow[0].height=3", "no item 0"}}) {
    SCOPED_TRACE(argument);
    try {
      (void)load_case_file(ternary, set({argument}));
      FAIL() << "no error";
    } catch (const ConfigError& e) {
      const std::string all = issues_of(e);
      EXPECT_NE(all.find("(--set " + argument + ")"), std::string::npos) << all;
      EXPECT_NE(all.find(part), std::string::npos) << all;
    }
  }
}

TEST(CaseOverrides, WarningsAboutAnOverriddenKeyNameTheOverride) {
  const auto loaded = load_case_file(kCase, set({"solver.t_end=100"}));
  ASSERT_FALSE(loaded.warnings.empty());
  bool found = false;
  for (const auto& w : loaded.warnings)
    found =
        found || w.rfind(kCase + " (--set solver.t_end=100): 'solver.t_end' is ignored", 0) == 0;
  EXPECT_TRUE(found) << loaded.warnings.front();
}

TEST(CaseOverrides, AnOverrideReplacesTheCalibrationFilesValue) {
  const auto calibrated = load_case_file(kCalibrated).value;
  const double m_n = calibrated.segregation.parameters.reals.at("neutral_mass");
  const auto loaded = load_case_file(kCalibrated, set({"segregation.neutral_mass=3.75"}));
  EXPECT_DOUBLE_EQ(loaded.value.segregation.parameters.reals.at("neutral_mass"), 3.75);
  EXPECT_NE(m_n, 3.75);
  // The calibration's other values stay.
  EXPECT_DOUBLE_EQ(loaded.value.segregation.parameters.reals.at("drag_coefficient"),
                   calibrated.segregation.parameters.reals.at("drag_coefficient"));
}

TEST(CaseOverrides, TheResolvedCaseRecordsThemAndLoadsToTheSameCase) {
  const auto c =
      load_case_file(kCase, set({"segregation.k=0.25", "flow.inclination_deg=27"})).value;
  const std::string yaml = resolved_case_yaml(c);
  EXPECT_EQ(yaml.rfind("# Resolved from " + kCase +
                           " with --set segregation.k=0.25 --set flow.inclination_deg=27",
                       0),
            0u)
      << yaml.substr(0, 200);
  const auto again = load_case_text(yaml, "resolved.yaml").value;
  EXPECT_DOUBLE_EQ(again.segregation.parameters.reals.at("k"), 0.25);
  EXPECT_DOUBLE_EQ(again.flow.inclination_deg, 27.0);
  const std::string yaml_again = resolved_case_yaml(again);
  EXPECT_EQ(yaml_again.substr(yaml_again.find('\n')), yaml.substr(yaml.find('\n')));
}

TEST(CaseOverrides, TheTextRecordOfADemRunHoldsTheValuesItRanWith) {
  const std::string text = "dem:\n  threads: 1\nprotocol:\n  cycles: 4\n";
  EXPECT_EQ(case_text_with_overrides(text, {}, "d.yaml"), text);
  const std::string record = case_text_with_overrides(text, set({"protocol.cycles=8"}), "d.yaml");
  EXPECT_EQ(record.rfind("# d.yaml with --set protocol.cycles=8\n", 0), 0u) << record;
  EXPECT_NE(record.find("cycles: 8"), std::string::npos) << record;
  EXPECT_EQ(record.find("cycles: 4"), std::string::npos) << record;
}

TEST(SummaryReader, ReadsWhatARunWrites) {
  const fs::path dir = fs::temp_directory_path() / "segrheo_test_summary_reader";
  fs::create_directories(dir);
  segrheo::testing::write_text(dir / "summary.yaml",
                               "# segrheo summary: case x, solver closed_form\n"
                               "f_0L: 0.0632585093727  # [1] large fraction at the base, f_L(0)\n"
                               "surface_velocity: 8.95  # [sqrt(g d_S)] u(h)\n"
                               "run_time: 0.0059  # [s] wall time of the solve\n"
                               "written_by: \"segrheo 0.1.0\"\n");
  const auto items = read_summary_yaml((dir / "summary.yaml").string());
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].key, "f_0L");
  EXPECT_DOUBLE_EQ(items[0].value, 0.0632585093727);
  EXPECT_EQ(items[0].unit, "1");
  EXPECT_EQ(items[0].meaning, "large fraction at the base, f_L(0)");
  EXPECT_EQ(items[1].unit, "sqrt(g d_S)");
  fs::remove_all(dir);
}

TEST(SweepPlan, AxesParseValuesListsAndRanges) {
  auto a = parse_sweep_axis("mixture.large_fraction=0.2, 0.5,0.8");
  EXPECT_EQ(a.key, "mixture.large_fraction");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.2", "0.5", "0.8"}));
  a = parse_sweep_axis("output.times=[0,10],[0,20]");
  EXPECT_EQ(a.values, (std::vector<std::string>{"[0,10]", "[0,20]"}));
  a = parse_sweep_axis("flow.inclination_deg=23:29:4");
  EXPECT_EQ(a.values, (std::vector<std::string>{"23", "25", "27", "29"}));
  a = parse_sweep_axis("segregation.k=0.1:0.3:3");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  for (const std::string bad : {"k", "a.b=1,,2", "a.b=0:1:1", "a.b=0:1:2.5"})
    EXPECT_THROW((void)parse_sweep_axis(bad), std::invalid_argument) << bad;
}

TEST(SweepPlan, TheProductVariesTheLastAxisFastest) {
  SweepPlan plan;
  plan.axes = {{"a.x", {"1", "2"}}, {"a.y", {"10", "20", "30"}}};
  const auto points = sweep_points(plan);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].name, "p0000");
  EXPECT_EQ(points[5].name, "p0005");
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"1", "10"}, {"1", "20"}, {"1", "30"}, {"2", "10"}, {"2", "20"}, {"2", "30"}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(points[i].settings.size(), 2u);
    EXPECT_EQ(points[i].settings[0].text(), "a.x=" + expected[i].first);
    EXPECT_EQ(points[i].settings[1].text(), "a.y=" + expected[i].second);
  }
}

TEST(SweepPlan, ZippedListsGoSideBySideAndBadPlansAreRefused) {
  SweepPlan plan;
  plan.zip = true;
  plan.axes = {{"a.x", {"1", "2", "3"}}, {"a.y", {"10", "20", "30"}}};
  const auto points = sweep_points(plan);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2].settings[0].value, "3");
  EXPECT_EQ(points[2].settings[1].value, "30");
  plan.axes[1].values.pop_back();
  EXPECT_THROW((void)sweep_points(plan), std::invalid_argument);  // unequal lengths
  plan.zip = false;
  plan.axes[1] = plan.axes[0];
  EXPECT_THROW((void)sweep_points(plan), std::invalid_argument);         // a key swept twice
  EXPECT_THROW((void)sweep_points(SweepPlan{}), std::invalid_argument);  // no axes
  SweepPlan huge;
  for (int i = 0; i < 6; ++i)
    huge.axes.push_back({"a.k" + std::to_string(i), std::vector<std::string>(10, "1")});
  EXPECT_THROW((void)sweep_points(huge), std::invalid_argument);  // 1e6 > kMaxSweepPoints
}

}  // namespace
}  // namespace segrheo

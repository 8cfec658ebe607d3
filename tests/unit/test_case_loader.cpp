// The case loader (src/io/case_loader.cpp) on good and bad input.
// - One test per class of bad input: each asserts the ConfigError's issue names the dotted key, the
//   file and the line (computed from the test's own YAML text, or from yaml-cpp for malformed
//   YAML), and that the message says what is allowed.
// - Several errors in one file are all reported at once; a setting the chosen model ignores is a
//   warning, not an error.
// - Every case in cases/ loads cleanly and carries the parameters of its figure of the paper.
// - resolved_case_yaml() reads back to the same Case (round trip); nearest_key() suggestions.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "ternary_case_text.hpp"

namespace fs = std::filesystem;
using segrheo::Case;
using segrheo::ConfigError;
using segrheo::ConfigIssue;
using segrheo::load_case_file;
using segrheo::load_case_text;
using segrheo::LoadedCase;
using segrheo::nearest_key;
using segrheo::resolved_case_yaml;

namespace {

// A valid case (the values of cases/fig2a_quadratic.yaml), written here so that the line of every
// key is known to the test. Every line is unique, so tests edit it line by line.
const std::string kBase = R"(description: "unit-test case"
mixture:
  size_ratio: 1.5
  large_fraction: 0.5
flow:
  inclination_deg: 25
  height: 25
  base_slip: 0
segregation:
  model: force_based
  neutral_mass: 4.85
  alpha: quadratic
  k: 1.5
  drag_coefficient: 3.0
diffusion:
  model: shear_scaled
  b: 0.042
rheology:
  model: mu_I
  mu_s: 0.382
  mu_2: 0.643
  I_0: 0.279
  phi_max: 0.60
  phi_slope: 0.31
  mean_diameter: volume
solver:
  method: closed_form
  points: 51
output:
  directory: out/unit
  plot: false
)";

const std::string kSource = "inline/case.yaml";

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// `text` with the line equal to `old_line` replaced by `new_line` (which may hold several lines);
// std::nullopt deletes it. Fails the test when `old_line` is not a line of `text`.
std::string edit(const std::string& text, const std::string& old_line,
                 const std::optional<std::string>& new_line) {
  std::string out;
  bool found = false;
  for (const auto& line : split_lines(text)) {
    if (line == old_line && !found) {
      found = true;
      if (new_line) out += *new_line + "\n";
      continue;
    }
    out += line + "\n";
  }
  EXPECT_TRUE(found) << "no line '" << old_line << "' in the test case";
  return out;
}

// 1-based number of the first line of `text` equal to `line`; 0 (and a failure) when absent.
int line_number(const std::string& text, const std::string& line) {
  const auto lines = split_lines(text);
  const auto it = std::find(lines.begin(), lines.end(), line);
  EXPECT_NE(it, lines.end()) << "no line '" << line << "' in the test case";
  return it == lines.end() ? 0 : static_cast<int>(it - lines.begin()) + 1;
}

std::string describe(const std::vector<ConfigIssue>& issues) {
  std::string out;
  for (const auto& i : issues) out += "\n  " + i.to_string();
  return out.empty() ? "\n  (no issues)" : out;
}

// The issues of a text that must not load; empty (and a failure) when it loads.
std::vector<ConfigIssue> issues_of(const std::string& text) {
  try {
    const LoadedCase loaded = load_case_text(text, kSource);
    ADD_FAILURE() << "the case loaded, but should not have:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_FALSE(e.issues().empty());
    return e.issues();
  }
  return {};
}

std::vector<const ConfigIssue*> with_key(const std::vector<ConfigIssue>& issues,
                                         const std::string& key) {
  std::vector<const ConfigIssue*> out;
  for (const auto& i : issues)
    if (i.key == key) out.push_back(&i);
  return out;
}

// Exactly one issue with `key`, in kSource at `line`, whose message contains every one of `parts`.
void expect_issue(const std::vector<ConfigIssue>& issues, const std::string& key, int line,
                  const std::vector<std::string>& parts) {
  const auto found = with_key(issues, key);
  ASSERT_EQ(found.size(), 1u) << "issues with key '" << key << "':" << describe(issues);
  const ConfigIssue& issue = *found.front();
  EXPECT_EQ(issue.file, kSource);
  EXPECT_EQ(issue.line, line) << issue.to_string();
  for (const auto& part : parts)
    EXPECT_NE(issue.message.find(part), std::string::npos)
        << "message of '" << key << "' lacks \"" << part << "\": " << issue.message;
  // The printed form names file, line and key, as the CLI shows it.
  const std::string printed = issue.to_string();
  EXPECT_EQ(printed.rfind(kSource + ":" + std::to_string(line) + ": '" + key + "': ", 0), 0u)
      << printed;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Loads and expects no error (the issues are printed when there is one).
LoadedCase load_ok(const std::string& text, const std::string& source = kSource) {
  try {
    return load_case_text(text, source);
  } catch (const ConfigError& e) {
    ADD_FAILURE() << "the case should load:" << describe(e.issues()) << "\n" << text;
  }
  return {};
}

std::string fmt5(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

// ---------------------------------------------------------------- the base case

TEST(CaseLoader, BaseCaseLoadsWithItsValues) {
  const LoadedCase loaded = load_ok(kBase);
  EXPECT_TRUE(loaded.warnings.empty());
  const Case& c = loaded.value;
  EXPECT_EQ(c.source, kSource);
  EXPECT_EQ(c.mixture.size_ratio, 1.5);
  EXPECT_EQ(c.mixture.large_fraction, 0.5);
  EXPECT_EQ(c.flow.inclination_deg, 25.0);
  EXPECT_EQ(c.flow.height, 25.0);
  EXPECT_EQ(c.segregation.model, "force_based");
  EXPECT_EQ(c.segregation.parameters.real("neutral_mass"), 4.85);
  EXPECT_EQ(c.segregation.parameters.choice("alpha"), "quadratic");
  EXPECT_EQ(c.segregation.parameters.real("k"), 1.5);
  EXPECT_EQ(c.diffusion.parameters.real("b"), 0.042);
  EXPECT_EQ(c.rheology.parameters.real("mu_2"), 0.643);
  EXPECT_EQ(c.solver.points, 51);
  EXPECT_EQ(c.output.directory, "inline/out/unit");  // relative to the case file's folder
  EXPECT_FALSE(c.output.plot);
}

// ---------------------------------------------------------------- malformed YAML

// The line yaml-cpp itself reports for `text` (1-based), or -1 when it parses.
int yaml_cpp_error_line(const std::string& text) {
  try {
    YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return e.mark.line + 1;
  }
  return -1;
}

TEST(CaseLoader, MalformedYamlIsReportedWithTheLineYamlCppGives) {
  struct Bad {
    std::string old_line, new_line;
  };
  for (const Bad& bad : {Bad{"  size_ratio: 1.5", "  size_ratio: [1.5"}, Bad{"flow:", "flow: : x"},
                         Bad{"  b: 0.042", "  b: 0.042\n b2: 1"}, Bad{"  k: 1.5", "  - k: 1.5"}}) {
    SCOPED_TRACE(bad.new_line);
    const std::string text = edit(kBase, bad.old_line, bad.new_line);
    const int expected = yaml_cpp_error_line(text);
    ASSERT_GT(expected, 0) << "yaml-cpp parsed the malformed text";
    const auto issues = issues_of(text);
    ASSERT_EQ(issues.size(), 1u) << describe(issues);
    EXPECT_EQ(issues[0].file, kSource);
    EXPECT_EQ(issues[0].key, "");
    EXPECT_EQ(issues[0].line, expected);
    // yaml-cpp notices the error at or just after the edited line.
    const int edited = line_number(text, split_lines(bad.new_line).front());
    EXPECT_GE(issues[0].line, edited);
    EXPECT_LE(issues[0].line, edited + 2);
    EXPECT_TRUE(contains(issues[0].message, "malformed YAML")) << issues[0].message;
  }
}

TEST(CaseLoader, DocumentThatIsNotAMappingNamesTheSections) {
  for (const std::string& text : {std::string(""), std::string("just words\n"),
                                  std::string("- mixture\n- flow\n"), std::string("42\n")}) {
    SCOPED_TRACE("text: '" + text + "'");
    const auto issues = issues_of(text);
    ASSERT_EQ(issues.size(), 1u) << describe(issues);
    EXPECT_EQ(issues[0].file, kSource);
    EXPECT_EQ(issues[0].key, "");
    EXPECT_TRUE(contains(issues[0].message, "must be a YAML mapping")) << issues[0].message;
    EXPECT_TRUE(contains(issues[0].message, "mixture, flow, segregation")) << issues[0].message;
  }
}

// The loader promises never to crash: odd bytes give a ConfigError, never another exception.
TEST(CaseLoader, OddBytesGiveConfigErrorsOnly) {
  const std::vector<std::string> inputs = {
      std::string("\0\x01\x02\xff\xfe", 5),
      "\t\t",
      "[",
      "{{{",
      "&a [*a]",
      "? [a, b]\n: c\n",
      "mixture: &m {size_ratio: 1.5, large_fraction: 0.5}\nflow: *m\n",
      "mixture:\n  ? [size_ratio]\n  : 1\n",
      "mixture: {size_ratio: !!binary aGVsbG8=}\n",
      std::string(2000, '[') + std::string(2000, ']'),
      "mixture:\n  size_ratio: 1e999999\n"};
  for (const auto& text : inputs) {
    SCOPED_TRACE(text.substr(0, 60));
    try {
      load_case_text(text, kSource);
    } catch (const ConfigError& e) {
      for (const auto& issue : e.issues()) EXPECT_EQ(issue.file, kSource);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "not a ConfigError";
    }
  }
}

// ---------------------------------------------------------------- unknown keys

TEST(CaseLoader, UnknownTopLevelKeySuggestsTheNearestSection) {
  const std::string text = edit(kBase, "solver:", "solvr:");
  const auto issues = issues_of(text);
  EXPECT_EQ(issues.size(), 1u) << describe(issues);  // solver is optional: nothing else is wrong
  expect_issue(issues, "solvr", line_number(text, "solvr:"),
               {"unknown key", "did you mean 'solver'?", "Known keys here: description, mixture"});
}

TEST(CaseLoader, UnknownKeyInsideASectionSuggestsTheNearestKey) {
  const std::string text = edit(kBase, "  large_fraction: 0.5", "  larg_fraction: 0.5");
  const auto issues = issues_of(text);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  expect_issue(issues, "mixture.larg_fraction", line_number(text, "  larg_fraction: 0.5"),
               {"unknown key", "did you mean 'large_fraction'?",
                "Known keys here: size_ratio, large_fraction"});
  // ... and the key it should have been is missing.
  ASSERT_EQ(with_key(issues, "mixture.large_fraction").size(), 1u) << describe(issues);
  EXPECT_TRUE(contains(with_key(issues, "mixture.large_fraction")[0]->message, "missing"));
}

TEST(CaseLoader, UnknownKeyInAClosureSectionListsThatModelsKeys) {
  const std::string text =
      edit(kBase, "  mean_diameter: volume", "  mean_diameter: volume\n  mu_S: 0.4\n  colour: red");
  const auto issues = issues_of(text);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  // Near a key that exists only in another case: nearest_key is case-insensitive.
  expect_issue(issues, "rheology.mu_S", line_number(text, "  mu_S: 0.4"),
               {"unknown key", "did you mean 'mu_s'?", "mu_s, mu_2, I_0, phi_max"});
  // Nothing near: no suggestion, but the allowed keys are listed.
  expect_issue(issues, "rheology.colour", line_number(text, "  colour: red"),
               {"unknown key", "Known keys here: model, mu_s"});
  EXPECT_FALSE(contains(with_key(issues, "rheology.colour")[0]->message, "did you mean"));
}

TEST(CaseLoader, UnknownModelOrChoiceListsWhatIsAllowed) {
  {
    const std::string text = edit(kBase, "  alpha: quadratic", "  alpha: quadratc");
    expect_issue(issues_of(text), "segregation.alpha", line_number(text, "  alpha: quadratc"),
                 {"'quadratc' is not allowed", "allowed: constant, linear, quadratic",
                  "did you mean 'quadratic'?"});
  }
  {
    const std::string text = edit(kBase, "  model: shear_scaled", "  model: fick");
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "diffusion.model", line_number(text, "  model: fick"),
                 {"'fick' is not allowed", "allowed: shear_scaled"});
  }
  {
    const std::string text = edit(kBase, "  method: closed_form", "  method: newton");
    expect_issue(issues_of(text), "solver.method", line_number(text, "  method: newton"),
                 {"'newton' is not allowed", "allowed: auto, closed_form, steady, transient"});
  }
}

// ---------------------------------------------------------------- missing keys and sections

TEST(CaseLoader, MissingRequiredKeyIsNamedWithinItsSection) {
  struct Missing {
    std::string line, key, section, next_section;
  };
  for (const Missing& m :
       {Missing{"  height: 25", "flow.height", "flow:", "segregation:"},
        Missing{"  size_ratio: 1.5", "mixture.size_ratio", "mixture:", "flow:"},
        Missing{"  neutral_mass: 4.85", "segregation.neutral_mass", "segregation:", "diffusion:"},
        Missing{"  b: 0.042", "diffusion.b", "diffusion:", "rheology:"},
        Missing{"  mu_2: 0.643", "rheology.mu_2", "rheology:", "solver:"}}) {
    SCOPED_TRACE(m.key);
    const std::string text = edit(kBase, m.line, std::nullopt);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    const auto found = with_key(issues, m.key);
    ASSERT_EQ(found.size(), 1u) << describe(issues);
    EXPECT_EQ(found[0]->file, kSource);
    EXPECT_TRUE(contains(found[0]->message, "missing required key")) << found[0]->message;
    // There is no line for an absent key: the issue points into its section.
    EXPECT_GT(found[0]->line, line_number(text, m.section));
    EXPECT_LT(found[0]->line, line_number(text, m.next_section));
  }
}

// Only the section is reported, not each of its keys once more (and without a line).
TEST(CaseLoader, MissingSectionIsOneIssue) {
  struct Section {
    std::string first, last, name;
  };
  for (const Section& s : {Section{"mixture:", "  large_fraction: 0.5", "mixture"},
                           Section{"flow:", "  base_slip: 0", "flow"},
                           Section{"segregation:", "  drag_coefficient: 3.0", "segregation"},
                           Section{"diffusion:", "  b: 0.042", "diffusion"},
                           Section{"rheology:", "  mean_diameter: volume", "rheology"}}) {
    SCOPED_TRACE(s.name);
    std::string text;
    bool inside = false;
    for (const auto& line : split_lines(kBase)) {
      if (line == s.first) inside = true;
      if (!inside) text += line + "\n";
      if (line == s.last) inside = false;
    }
    const auto issues = issues_of(text);
    ASSERT_EQ(issues.size(), 1u) << describe(issues);
    EXPECT_EQ(issues[0].file, kSource);
    EXPECT_EQ(issues[0].key, s.name);
    EXPECT_TRUE(contains(issues[0].message, "missing required section '" + s.name + "'"))
        << issues[0].message;
  }
}

TEST(CaseLoader, SectionThatIsNotAMappingIsOneIssue) {
  for (const std::string& value : {std::string("3"), std::string("[1, 2]"), std::string("on")}) {
    SCOPED_TRACE(value);
    std::string text = kBase;
    for (const auto& line : {"  inclination_deg: 25", "  height: 25", "  base_slip: 0"})
      text = edit(text, line, std::nullopt);
    text = edit(text, "flow:", "flow: " + value);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "flow", line_number(text, "flow: " + value),
                 {"must be a mapping of keys to values"});
  }
}

// ---------------------------------------------------------------- wrong types

TEST(CaseLoader, WrongTypeForANumber) {
  struct Wrong {
    std::string value, said;  // `said`: what the message must quote ("" for non-scalars)
  };
  const std::vector<Wrong> wrongs = {{"abc", "got 'abc'"}, {"\"1.5x\"", "got '1.5x'"},
                                     {"yes", "got 'yes'"}, {"[1, 2]", ""},
                                     {"{a: 1}", ""},       {"'0x'", "got '0x'"}};
  struct Place {
    std::string line, key;
  };
  const std::vector<Place> places = {{"  size_ratio: 1.5", "mixture.size_ratio"},
                                     {"  height: 25", "flow.height"},
                                     {"  k: 1.5", "segregation.k"},
                                     {"  b: 0.042", "diffusion.b"},
                                     {"  I_0: 0.279", "rheology.I_0"}};
  for (const auto& place : places) {
    const std::string name = place.key.substr(place.key.find('.') + 1);
    for (const auto& wrong : wrongs) {
      SCOPED_TRACE(place.key + ": " + wrong.value);
      const std::string new_line = "  " + name + ": " + wrong.value;
      const std::string text = edit(kBase, place.line, new_line);
      const auto issues = issues_of(text);
      EXPECT_EQ(issues.size(), 1u) << describe(issues);
      std::vector<std::string> parts = {"must be a number"};
      if (!wrong.said.empty()) parts.push_back(wrong.said);
      expect_issue(issues, place.key, line_number(text, new_line), parts);
    }
  }
}

TEST(CaseLoader, NonFiniteNumbersAreRejected) {
  for (const std::string& value :
       {std::string(".nan"), std::string(".inf"), std::string("-.inf"), std::string(".NaN")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  height: " + value;
    const std::string text = edit(kBase, "  height: 25", new_line);
    expect_issue(issues_of(text), "flow.height", line_number(text, new_line),
                 {"must be a finite number"});
  }
}

TEST(CaseLoader, WrongTypeForAnIntegerABooleanOrAString) {
  for (const std::string& value :
       {std::string("2.5"), std::string("lots"), std::string("[3]"), std::string("1e3")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  points: " + value;
    const std::string text = edit(kBase, "  points: 51", new_line);
    expect_issue(issues_of(text), "solver.points", line_number(text, new_line),
                 {"must be an integer"});
  }
  {
    const std::string text = edit(kBase, "  points: 51", "  points: 1");
    expect_issue(issues_of(text), "solver.points", line_number(text, "  points: 1"),
                 {"must lie in [2, 1000000]"});
  }
  for (const std::string& value : {std::string("maybe"), std::string("2"), std::string("[true]")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  plot: " + value;
    const std::string text = edit(kBase, "  plot: false", new_line);
    expect_issue(issues_of(text), "output.plot", line_number(text, new_line),
                 {"must be true or false"});
  }
  {
    const std::string new_line = "  directory: [a, b]";
    const std::string text = edit(kBase, "  directory: out/unit", new_line);
    expect_issue(issues_of(text), "output.directory", line_number(text, new_line),
                 {"must be a single value"});
  }
  {
    const std::string new_line = "  directory: \"\"";
    const std::string text = edit(kBase, "  directory: out/unit", new_line);
    expect_issue(issues_of(text), "output.directory", line_number(text, new_line),
                 {"must not be empty"});
  }
}

// ---------------------------------------------------------------- values out of range

TEST(CaseLoader, LargeFractionMustLieStrictlyBetweenZeroAndOne) {
  for (const std::string& value : {std::string("0"), std::string("1"), std::string("-0.1"),
                                   std::string("1.5"), std::string("0.0"), std::string("1.0")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  large_fraction: " + value;
    const std::string text = edit(kBase, "  large_fraction: 0.5", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "mixture.large_fraction", line_number(text, new_line),
                 {"f_T = ", "must lie strictly between 0 and 1"});
  }
  for (const std::string& value : {std::string("0.001"), std::string("0.999")})
    load_ok(edit(kBase, "  large_fraction: 0.5", "  large_fraction: " + value));
}

TEST(CaseLoader, SizeRatioMustBeAtLeastOne) {
  for (const std::string& value : {std::string("0.99"), std::string("0"), std::string("-2")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  size_ratio: " + value;
    const std::string text = edit(kBase, "  size_ratio: 1.5", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "mixture.size_ratio", line_number(text, new_line),
                 {"r = d_L/d_S = " + value, "must be >= 1"});
  }
  load_ok(edit(kBase, "  size_ratio: 1.5", "  size_ratio: 1"));  // m_L = 1 < m_N: still rises
}

// Equal grains cannot segregate by size, yet m_N > 1 gives alpha0 > 0: the case runs, with a
// warning at the size ratio's line (m_N = 1, no force, is refused: alpha0 must be > 0).
TEST(CaseLoader, EqualSizesThatStillSegregateAreWarnedAbout) {
  const std::string text = edit(kBase, "  size_ratio: 1.5", "  size_ratio: 1");
  const LoadedCase loaded = load_ok(text);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].rfind(
                kSource + ":" + std::to_string(line_number(text, "  size_ratio: 1")) + ": ", 0),
            0u)
      << loaded.warnings[0];
  EXPECT_TRUE(contains(loaded.warnings[0], "equal grains")) << loaded.warnings[0];
  EXPECT_TRUE(contains(loaded.warnings[0], "alpha0 = m_N/r^3 - 1 = 3.85")) << loaded.warnings[0];
  EXPECT_TRUE(load_ok(kBase).warnings.empty());
}

// A density difference (mixture.density_ratio R, default 1): R is bounded; with R != 1 either sign
// of alpha0 is physical (here m_N = 4.85 < m_L = 2.5 r^3: the large, heavy grains sink); the closed
// forms and the inertial momentum assume equal densities and are refused; auto solves the steady
// problem.
TEST(CaseLoader, DensityRatioIsReadAndBounded) {
  const std::string steady = edit(kBase, "  method: closed_form", "  method: steady");
  for (const std::string& value : {std::string("0"), std::string("-1"), std::string("1000")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  density_ratio: " + value;
    const std::string text =
        edit(steady, "  large_fraction: 0.5", "  large_fraction: 0.5\n" + new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "mixture.density_ratio", line_number(text, new_line),
                 {"R = rho_L/rho_S = " + value, "must lie in [0.01, 100]"});
  }
  const LoadedCase heavy =
      load_ok(edit(steady, "  large_fraction: 0.5", "  large_fraction: 0.5\n  density_ratio: 2.5"));
  EXPECT_EQ(heavy.value.mixture.density_ratio, 2.5);
  EXPECT_EQ(load_ok(kBase).value.mixture.density_ratio, 1.0);
}

TEST(CaseLoader, ADensityDifferenceRefusesTheClosedForm) {
  const std::string dense =
      edit(kBase, "  large_fraction: 0.5", "  large_fraction: 0.5\n  density_ratio: 2");
  {
    const auto issues = issues_of(dense);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "solver.method", line_number(dense, "  method: closed_form"),
                 {"assumes a pressure linear in depth", "density_ratio = 2"});
  }
  load_ok(edit(dense, "  method: closed_form", "  method: transient\n  momentum: inertial"));
  // A size flux without densities in it: a warning at the density ratio's line.
  std::string percolation = edit(dense, "  method: closed_form", "  method: steady");
  percolation = edit(percolation, "  points: 51", std::nullopt);
  percolation = edit(percolation, "  model: force_based", "  model: percolation");
  for (const char* line :
       {"  neutral_mass: 4.85", "  alpha: quadratic", "  k: 1.5", "  drag_coefficient: 3.0"})
    percolation = edit(percolation, line, std::nullopt);
  const LoadedCase size_only = load_ok(percolation);
  ASSERT_EQ(size_only.warnings.size(), 1u);
  EXPECT_TRUE(contains(size_only.warnings[0], "does not depend on the densities"))
      << size_only.warnings[0];
  EXPECT_EQ(size_only.warnings[0].rfind(
                kSource + ":" + std::to_string(line_number(percolation, "  density_ratio: 2")), 0),
            0u)
      << size_only.warnings[0];
  const LoadedCase chosen = load_ok(edit(dense, "  method: closed_form", "  method: auto"));
  EXPECT_EQ(chosen.value.solver.method, "steady");
  EXPECT_TRUE(contains(chosen.value.solver.method_reason, "density_ratio = 2"))
      << chosen.value.solver.method_reason;
}

// The species form of the mixture: named species with diameters and densities in any units (the
// smaller diameter is d_S) and their fractions; the binary mixture it means, and every way it can
// be wrong, each with its key and line.
TEST(CaseLoader, SpeciesFormMeansTheBinaryMixtureInUnitsOfTheSmallerSpecies) {
  const std::string binary = "  size_ratio: 1.5\n  large_fraction: 0.5";
  const std::string species_lines =
      "  species:\n"
      "    - {name: steel, diameter: 3, density: 7.8}\n"
      "    - {name: glass, diameter: 2, density: 2.5}\n"
      "  fractions: [0.3, 0.7]";
  std::string text = edit(kBase, "  size_ratio: 1.5", std::nullopt);
  text = edit(text, "  large_fraction: 0.5", species_lines);
  text = edit(text, "  method: closed_form", "  method: steady");
  const LoadedCase loaded = load_ok(text);
  const segrheo::Mixture& m = loaded.value.mixture;
  EXPECT_DOUBLE_EQ(m.size_ratio, 1.5);
  EXPECT_DOUBLE_EQ(m.density_ratio, 7.8 / 2.5);
  EXPECT_DOUBLE_EQ(m.large_fraction, 0.3);
  EXPECT_EQ(m.small_name(), "glass");
  EXPECT_EQ(m.large_name(), "steel");
  // The resolved case loads again to the same mixture.
  const LoadedCase again = load_ok(resolved_case_yaml(loaded.value));
  EXPECT_DOUBLE_EQ(again.value.mixture.size_ratio, 1.5);
  EXPECT_DOUBLE_EQ(again.value.mixture.density_ratio, 7.8 / 2.5);
  EXPECT_DOUBLE_EQ(again.value.mixture.large_fraction, 0.3);
  EXPECT_EQ(again.value.mixture.large_name(), "steel");
  EXPECT_EQ(load_ok(kBase).value.mixture.large_name(), "large");

  struct Bad {
    std::string line, replacement, key, part;
  };
  for (const Bad& bad : {
           Bad{"    - {name: steel, diameter: 3, density: 7.8}",
               "    - {name: steel, diameter: -3, density: 7.8}", "mixture.species[0].diameter",
               "must be > 0"},
           Bad{"    - {name: steel, diameter: 3, density: 7.8}",
               "    - {name: glass, diameter: 3, density: 7.8}", "mixture.species[1].name",
               "named twice"},
           Bad{"    - {name: steel, diameter: 3, density: 7.8}",
               "    - {name: st eel, diameter: 3, density: 7.8}", "mixture.species[0].name",
               "letters, digits and underscores"},
           Bad{"    - {name: steel, diameter: 3, density: 7.8}",
               "    - {name: steel, diameter: 3, densty: 7.8}", "mixture.species[0].densty",
               "unknown key"},
           Bad{"  fractions: [0.3, 0.7]", "  fractions: [0.3, 0.6]", "mixture.fractions",
               "sum to 0.9"},
           Bad{"  fractions: [0.3, 0.7]", "  fractions: [1]", "mixture.fractions",
               "1 fractions for 2 species"},
           Bad{"  fractions: [0.3, 0.7]", "  fractions: [0.2, 0.3, 0.5]\n  size_ratio: 2",
               "mixture.size_ratio", "not both"},
           Bad{"    - {name: glass, diameter: 2, density: 2.5}", "", "mixture.species",
               "1 species: a mixture has 2 to 8 species"},
       }) {
    SCOPED_TRACE(bad.replacement);
    const std::string wrong = edit(text, bad.line, bad.replacement);
    const auto issues = issues_of(wrong);
    const auto found = with_key(issues, bad.key);
    ASSERT_EQ(found.size(), 1u) << describe(issues);
    EXPECT_TRUE(contains(found[0]->message, bad.part)) << found[0]->to_string();
    // The line of the entry or key at fault (a list's own issue: its first entry, where
    // yaml-cpp marks the sequence).
    const std::string first_new_line = bad.replacement.substr(0, bad.replacement.find('\n'));
    std::string key_line = first_new_line;
    if (bad.key == "mixture.species") key_line = "    - {name: steel, diameter: 3, density: 7.8}";
    if (bad.key == "mixture.size_ratio") key_line = "  size_ratio: 2";
    if (bad.part == "named twice") key_line = "    - {name: glass, diameter: 2, density: 2.5}";
    EXPECT_EQ(found[0]->line, line_number(wrong, key_line)) << found[0]->to_string();
  }
}

// closed_form asks the solvers' registry: a pair of closures with a closed form loads (the
// Gray & Thornton flux with a constant D), one without is refused at solver.method's line,
// naming the pairs that have one.
TEST(CaseLoader, ClosedFormNeedsAPairThatHasOne) {
  const std::string segregation =
      "  model: force_based\n  neutral_mass: 4.85\n  alpha: quadratic\n  k: 1.5\n"
      "  drag_coefficient: 3.0\n";
  std::string gt = kBase;
  gt.replace(gt.find(segregation), segregation.size(),
             "  model: gray_thornton\n  segregation_speed: 0.02\n");
  const std::string constant = "  model: constant\n  diffusivity: 0.05\n";
  const std::string shear = "  model: shear_scaled\n  b: 0.042\n";
  std::string with_constant = gt;
  with_constant.replace(with_constant.find(shear), shear.size(), constant);
  const LoadedCase ok = load_case_text(with_constant, kSource);
  EXPECT_EQ(ok.value.solver.method, "closed_form");
  const auto issues = issues_of(gt);  // gray_thornton with shear-scaled D: none
  expect_issue(issues, "solver.method", line_number(gt, "  method: closed_form"),
               {"gray_thornton", "shear_scaled", "has no closed form", "force_based + shear_scaled",
                "gray_thornton + constant"});
}

// Three or more species: the species list in units of the smallest, every pair's exchange under
// segregation.pairs (resolved by name), the resolved case loading again to the same; each wrong
// pair entry reported at its line.
TEST(CaseLoader, ThreeSpeciesTakeTheirPairsBySpeciesName) {
  const std::string text = R"(mixture:
  species:
    - {name: fine, diameter: 2}
    - {name: coarse, diameter: 4}
    - {name: middle, diameter: 3, density: 2}
  fractions: [0.5, 0.3, 0.2]
flow: {inclination_deg: 25, height: 25}
segregation:
  model: force_based
  alpha: quadratic
  drag_coefficient: 3
  pairs:
    - {intruder: middle, bed: fine, neutral_mass: 4.85, k: 1.5}
    - {intruder: coarse, bed: fine, neutral_mass: 11.57, k: 2, drag_coefficient: 2.8}
    - {intruder: coarse, bed: middle, neutral_mass: 3.2, k: 1}
diffusion: {b: 0.042}
rheology: {mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
)";
  const LoadedCase loaded = load_ok(text);
  const segrheo::Mixture& m = loaded.value.mixture;
  ASSERT_TRUE(m.multicomponent());
  ASSERT_EQ(m.species.size(), 3u);
  EXPECT_DOUBLE_EQ(m.species[1].diameter, 2.0);  // in units of the smallest, fine
  EXPECT_DOUBLE_EQ(m.species[2].diameter, 1.5);
  EXPECT_DOUBLE_EQ(m.species[2].density, 2.0);
  EXPECT_DOUBLE_EQ(m.species[1].fraction, 0.3);
  EXPECT_EQ(m.small_name(), "fine");
  EXPECT_EQ(m.large_name(), "coarse");
  EXPECT_DOUBLE_EQ(m.size_ratio, 2.0);
  ASSERT_EQ(m.pairs.size(), 3u);
  EXPECT_EQ(m.pairs[1].larger, 1u);
  EXPECT_EQ(m.pairs[1].smaller, 0u);
  EXPECT_DOUBLE_EQ(m.pairs[1].values.at("drag_coefficient"), 2.8);
  EXPECT_DOUBLE_EQ(m.pairs[2].values.at("k"), 1.0);
  EXPECT_FALSE(m.pairs[2].values.contains("drag_coefficient"));  // the section's c
  EXPECT_EQ(loaded.value.solver.method, "steady");  // auto: no closed form for three species
  EXPECT_DOUBLE_EQ(loaded.value.solver.atol, segrheo::kMulticomponentAbsoluteTolerance);
  const LoadedCase again = load_ok(resolved_case_yaml(loaded.value));
  ASSERT_EQ(again.value.mixture.pairs.size(), 3u);
  EXPECT_DOUBLE_EQ(again.value.mixture.pairs[2].values.at("neutral_mass"), 3.2);
  EXPECT_EQ(again.value.mixture.pairs[1].values, m.pairs[1].values);
  EXPECT_DOUBLE_EQ(again.value.mixture.species[2].diameter, 1.5);
  EXPECT_EQ(again.value.mixture.species[2].name, "middle");

  struct Bad {
    std::string line, replacement, key, part;
  };
  const std::string pair2 = "    - {intruder: coarse, bed: middle, neutral_mass: 3.2, k: 1}";
  for (const Bad& bad : {
           Bad{pair2, "    - {intruder: coarse, bed: midle, neutral_mass: 3.2, k: 1}",
               "segregation.pairs[2].bed", "did you mean 'middle'"},
           Bad{pair2, "    - {intruder: coarse, bed: fine, neutral_mass: 3.2, k: 1}",
               "segregation.pairs", "given twice"},
           Bad{pair2, "    - {intruder: middle, bed: coarse, neutral_mass: 3.2, k: 1}",
               "segregation.pairs", "must be the larger species"},
           Bad{"    - {intruder: coarse, bed: fine, neutral_mass: 11.57, k: 2, drag_coefficient: "
               "2.8}",
               "    - {intruder: coarse, bed: fine, neutral_mass: 7, k: 2}", "segregation.pairs",
               "would not rise"},
           Bad{pair2, "    - {intruder: coarse, bed: middle, neutral_mass: 3.2}",
               "segregation.pairs[2].k", "missing required key"},
           Bad{pair2, "    - {intruder: coarse, bed: middle, neutral_mass: 3.2, k: 1, c: 2}",
               "segregation.pairs[2].c", "unknown key"},
           Bad{pair2,
               "    - {intruder: coarse, bed: middle, neutral_mass: 3.2, k: 1, drag_coefficient: "
               "0}",
               "segregation.pairs[2].drag_coefficient", "is not allowed; need > 0"},
           Bad{"  model: force_based", "  model: percolation", "segregation.model",
               "with a pairwise form (segregation.model: force_based or gray_thornton)"},
           Bad{"  drag_coefficient: 3", "  drag_coefficient: 3\n  k: 1.5", "segregation.k",
               "is given per pair of species in segregation.pairs"},
           Bad{"flow: {inclination_deg: 25, height: 25}",
               "flow: {inclination_deg: 25, height: 25}\nsolver: {method: closed_form}",
               "solver.method", "the closed forms are binary"},
           Bad{"flow: {inclination_deg: 25, height: 25}",
               "flow: {inclination_deg: 25, height: 25}\ninitial: {composition: from_file, file: "
               "f.csv}",
               "initial.composition", "from_file is binary only"},
       }) {
    SCOPED_TRACE(bad.replacement);
    const std::string wrong = edit(text, bad.line, bad.replacement);
    const auto issues = issues_of(wrong);
    const auto found = with_key(issues, bad.key);
    // (A pair given twice leaves another pair out: that is reported too.)
    ASSERT_EQ(found.size(), bad.part == "given twice" ? 2u : 1u) << describe(issues);
    EXPECT_TRUE(contains(found[0]->message, bad.part)) << found[0]->to_string();
    const std::string first_new_line = bad.replacement.substr(bad.replacement.rfind('\n') + 1);
    if (bad.key.rfind("segregation.pairs", 0) == 0) {
      EXPECT_EQ(found[0]->line, line_number(wrong, first_new_line)) << found[0]->to_string();
    }
  }
  // A pair left out is named, at the pairs list.
  const std::string missing = edit(text, pair2, std::nullopt);
  const auto missing_issues = issues_of(missing);
  const auto found = with_key(missing_issues, "segregation.pairs");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(contains(found[0]->message, "no entry for the pair of coarse and middle"))
      << found[0]->to_string();
  // Two species take no pairs.
  const auto binary = issues_of(edit(kBase, "  k: 1.5", "  k: 1.5\n  pairs: []"));
  EXPECT_EQ(with_key(binary, "segregation.pairs").size(), 1u) << describe(binary);
}

// The multi-component Gray & Thornton flux (Gray & Ancey 2011): each pair's segregation_speed,
// the section's none; the pair's key by its spec (a bound refused at the item's line), written
// back and read again to the same.
TEST(CaseLoader, ThreeSpeciesGrayThorntonTakesASpeedPerPair) {
  const std::string text = segrheo::testing::kGrayThorntonTernaryCaseText;
  const LoadedCase loaded = load_ok(text);
  const auto& pairs = loaded.value.mixture.pairs;
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_DOUBLE_EQ(pairs[2].values.at("segregation_speed"), 0.012);
  EXPECT_TRUE(loaded.value.segregation.parameters.reals.empty());
  const LoadedCase again = load_ok(resolved_case_yaml(loaded.value));
  ASSERT_EQ(again.value.mixture.pairs.size(), 3u);
  EXPECT_EQ(again.value.mixture.pairs[1].values, pairs[1].values);
  const std::string line = "    - {intruder: large, bed: medium, segregation_speed: 0.012}";
  const std::string wrong =
      edit(text, line, "    - {intruder: large, bed: medium, segregation_speed: -0.012}");
  // (with_key points into the issues: they are kept while it is read.)
  const auto wrong_issues = issues_of(wrong);
  const auto found = with_key(wrong_issues, "segregation.pairs[2].segregation_speed");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(contains(found[0]->message, "is not allowed; need > 0")) << found[0]->to_string();
  EXPECT_EQ(found[0]->line,
            line_number(wrong, "    - {intruder: large, bed: medium, segregation_speed: -0.012}"));
  const std::string bare = "    - {intruder: large, bed: medium}";
  const auto bare_issues = issues_of(edit(text, line, bare));
  const auto missing = with_key(bare_issues, "segregation.pairs[2].segregation_speed");
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_TRUE(contains(missing[0]->message, "missing required key")) << missing[0]->to_string();
  EXPECT_EQ(missing[0]->line, line_number(edit(text, line, bare), bare));
  const auto extra_issues = issues_of(
      edit(text, line,
           "    - {intruder: large, bed: medium, segregation_speed: 0.01, neutral_mass: 3}"));
  const auto extra = with_key(extra_issues, "segregation.pairs[2].neutral_mass");
  EXPECT_EQ(extra.size(), 1u);  // not a key of this model
}

// Three species whose segregation section takes a binary intruder calibration: its c is the
// section's, its m_N (per pair here) is named as not used; k with linear alpha is ignored with a
// warning, as for two species.
TEST(CaseLoader, ThreeSpeciesNameWhatASectionKeyOrACalibrationGivesThatIsPerPair) {
  std::string text = segrheo::testing::ternary_case_text();
  const std::string c_line = "  drag_coefficient: 3.074\n";
  ASSERT_NE(text.find(c_line), std::string::npos);
  text.replace(text.find(c_line), c_line.size(),
               "  calibration: " SEGRHEO_SOURCE_DIR
               "/validation_data/dem_intruders_r15/run/calibration.yaml\n");
  const LoadedCase loaded = load_ok(text);
  EXPECT_NEAR(loaded.value.segregation.parameters.real("drag_coefficient"), 3.074, 1e-3);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_TRUE(contains(loaded.warnings[0],
                       "segregation.neutral_mass is not used: it is given per "
                       "pair of species"))
      << loaded.warnings[0];
  std::string linear = segrheo::testing::ternary_case_text();
  linear.replace(linear.find("alpha: quadratic"), 16, "alpha: linear\n  k: 1.5");
  for (const auto& [pair_k, none] : {std::pair<std::string, std::string>{", k: 1.5}", "}"},
                                     {", k: 1.5}", "}"},
                                     {", k: 2,", ","}})
    linear.replace(linear.find(pair_k), pair_k.size(), none);  // linear alpha: no k per pair
  const LoadedCase l = load_case_text(linear, kSource);
  ASSERT_EQ(l.warnings.size(), 1u);
  EXPECT_TRUE(contains(l.warnings[0], "'segregation.k' is ignored")) << l.warnings[0];
}

// The outputs of three or more species have f_<name> beside the largest's f_L: a species named
// L is refused there (at its entry's line), and allowed in a binary mixture, which writes f_L
// alone.
TEST(CaseLoader, ASpeciesNamedLIsRefusedAmongThree) {
  const std::string entry = "    - {name: medium, diameter: 1.5}";
  const std::string named_l = "    - {name: L, diameter: 1.5}";
  const std::string text = edit(segrheo::testing::ternary_case_text(), entry, named_l);
  const auto issues = issues_of(text);
  const auto found = with_key(issues, "mixture.species[1].name");
  ASSERT_EQ(found.size(), 1u) << describe(issues);
  EXPECT_TRUE(contains(found[0]->message, "f_L")) << found[0]->to_string();
  EXPECT_EQ(found[0]->line, line_number(text, named_l));
  // Nor as f_L's family or a column derived from a share (f_<name>_se, _ref, ...), which a
  // table's header would not tell from a species; a name merely containing such a part is
  // a name.
  for (const auto& [name, refused] : {std::pair<std::string, bool>{"L_big", true},
                                      {"fine_se", true},
                                      {"coarse_ref", true},
                                      {"a_low", true},
                                      {"b_diff", true},
                                      {"sediment", false},
                                      {"_pred_x", false}}) {
    const std::string entry_named = "    - {name: " + name + ", diameter: 1.5}";
    const std::string t = edit(segrheo::testing::ternary_case_text(), entry, entry_named);
    const auto all = issues_of(t);
    const auto named = with_key(all, "mixture.species[1].name");
    EXPECT_EQ(named.size(), refused ? 1u : 0u) << name << ": " << describe(all);
    if (refused && !named.empty()) {
      EXPECT_TRUE(contains(named[0]->message, name));
    }
  }
  std::string binary = kBase;
  const std::string mixture = "  size_ratio: 1.5\n  large_fraction: 0.5\n";
  ASSERT_NE(binary.find(mixture), std::string::npos);
  binary.replace(binary.find(mixture), mixture.size(),
                 "  species:\n    - {name: S, diameter: 1}\n    - {name: L, diameter: 1.5}\n"
                 "  fractions: [0.5, 0.5]\n");
  EXPECT_EQ(load_ok(binary).value.mixture.large_name(), "L");
}

TEST(CaseLoader, HeightMustBePositive) {
  for (const std::string& value : {std::string("0"), std::string("-25"), std::string("-1e-9")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  height: " + value;
    const std::string text = edit(kBase, "  height: 25", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "flow.height", line_number(text, new_line), {"h = ", "must be > 0"});
  }
}

TEST(CaseLoader, ClosureParametersMustBePositive) {
  struct Place {
    std::string line, key;
  };
  for (const Place& place : {Place{"  neutral_mass: 4.85", "segregation.neutral_mass"},
                             Place{"  drag_coefficient: 3.0", "segregation.drag_coefficient"},
                             Place{"  b: 0.042", "diffusion.b"}}) {
    const std::string name = place.key.substr(place.key.find('.') + 1);
    for (const std::string& value : {std::string("0"), std::string("-1.5")}) {
      SCOPED_TRACE(place.key + " = " + value);
      const std::string new_line = "  " + name + ": " + value;
      const std::string text = edit(kBase, place.line, new_line);
      const auto issues = issues_of(text);
      EXPECT_EQ(issues.size(), 1u) << describe(issues);
      expect_issue(issues, place.key, line_number(text, new_line),
                   {name + " = " + value + " is not allowed", "need > 0"});
    }
  }
}

// alpha0 = m_N/m_L - 1 with m_L = r^3 must be positive, or the large grains would sink.
TEST(CaseLoader, NeutralMassMustExceedTheLargeMass) {
  struct Pair {
    std::string r, m_n;
  };
  for (const Pair& p :
       {Pair{"1.5", "3.375"}, Pair{"1.5", "2"}, Pair{"2", "4.85"}, Pair{"2", "8"}}) {
    SCOPED_TRACE("r = " + p.r + ", m_N = " + p.m_n);
    std::string text = edit(kBase, "  size_ratio: 1.5", "  size_ratio: " + p.r);
    text = edit(text, "  neutral_mass: 4.85", "  neutral_mass: " + p.m_n);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    const double r = std::stod(p.r);
    char m_l[32];
    std::snprintf(m_l, sizeof m_l, "%g", r * r * r);
    expect_issue(issues, "segregation.neutral_mass", line_number(text, "  neutral_mass: " + p.m_n),
                 {"alpha0 = m_N/m_L - 1", std::string("m_L = r^3 = ") + m_l, "need m_N > m_L"});
  }
  // Just above m_L is allowed.
  load_ok(edit(kBase, "  neutral_mass: 4.85", "  neutral_mass: 3.38"));
}

TEST(CaseLoader, QuadraticAlphaNeedsKAtLeastMinusOne) {
  for (const std::string& value :
       {std::string("-1.5"), std::string("-1.0001"), std::string("-7")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  k: " + value;
    const std::string text = edit(kBase, "  k: 1.5", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "segregation.k", line_number(text, new_line),
                 {"k = " + value, "negative", "need k >= -1"});
  }
  for (const std::string& value : {std::string("-1"), std::string("-0.5"), std::string("0")}) {
    SCOPED_TRACE(value);
    const LoadedCase loaded = load_ok(edit(kBase, "  k: 1.5", "  k: " + value));
    EXPECT_TRUE(loaded.warnings.empty());
    EXPECT_EQ(loaded.value.segregation.parameters.real("k"), std::stod(value));
  }
}

// k belongs to the quadratic alpha only: with another alpha it is ignored, with a warning.
TEST(CaseLoader, KWithAnotherAlphaIsAWarningNotAnError) {
  for (const std::string& alpha : {std::string("linear"), std::string("constant")}) {
    SCOPED_TRACE(alpha);
    const std::string text = edit(kBase, "  alpha: quadratic", "  alpha: " + alpha);
    const LoadedCase loaded = load_ok(text);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    const std::string& w = loaded.warnings[0];
    EXPECT_EQ(w.rfind(kSource + ":" + std::to_string(line_number(text, "  k: 1.5")) + ": ", 0), 0u)
        << w;
    EXPECT_TRUE(contains(w, "'segregation.k' is ignored")) << w;
    EXPECT_TRUE(contains(w, "alpha=quadratic")) << w;
    EXPECT_EQ(loaded.value.segregation.parameters.choice("alpha"), alpha);
    EXPECT_FALSE(loaded.value.segregation.parameters.has("k"));
    // Without the k there is nothing to warn about; and a bad k is not checked when unused.
    EXPECT_TRUE(load_ok(edit(text, "  k: 1.5", std::nullopt)).warnings.empty());
    EXPECT_EQ(load_ok(edit(text, "  k: 1.5", "  k: -5")).warnings.size(), 1u);
  }
  // Quadratic needs its k.
  const auto issues = issues_of(edit(kBase, "  k: 1.5", std::nullopt));
  ASSERT_EQ(with_key(issues, "segregation.k").size(), 1u) << describe(issues);
  EXPECT_TRUE(contains(with_key(issues, "segregation.k")[0]->message, "missing required key"));
}

// Steady flow needs mu_s < tan(theta) < mu_2: theta in (atan mu_s, atan mu_2).
std::string admissible_range(double mu_s, double mu_2) {
  const double deg = 180.0 / std::numbers::pi;
  return "theta in (" + fmt5(std::atan(mu_s) * deg) + ", " + fmt5(std::atan(mu_2) * deg) + ") deg";
}

TEST(CaseLoader, ShallowInclinationMeansNoFlow) {
  for (const std::string& value : {std::string("20"), std::string("5"), std::string("20.9")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  inclination_deg: " + value;
    const std::string text = edit(kBase, "  inclination_deg: 25", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(
        issues, "flow.inclination_deg", line_number(text, new_line),
        {"no flow", "<= mu_s", "(mu_s, mu_2) = (0.382, 0.643)", admissible_range(0.382, 0.643)});
  }
  // The range follows the rheology given in the case.
  std::string text = edit(kBase, "  inclination_deg: 25", "  inclination_deg: 15");
  const auto issues = issues_of(text);
  expect_issue(issues, "flow.inclination_deg", line_number(text, "  inclination_deg: 15"),
               {"no flow", admissible_range(0.382, 0.643)});
  text = edit(text, "  mu_s: 0.382", "  mu_s: 0.2");
  load_ok(text);
}

TEST(CaseLoader, SteepInclinationMeansAcceleratingFlow) {
  for (const std::string& value : {std::string("35"), std::string("32.75"), std::string("60")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  inclination_deg: " + value;
    const std::string text = edit(kBase, "  inclination_deg: 25", new_line);
    const auto issues = issues_of(text);
    EXPECT_EQ(issues.size(), 1u) << describe(issues);
    expect_issue(issues, "flow.inclination_deg", line_number(text, new_line),
                 {"accelerating flow", ">= mu_2", admissible_range(0.382, 0.643)});
  }
  // Inside the range, close to either end, is accepted.
  load_ok(edit(kBase, "  inclination_deg: 25", "  inclination_deg: 21"));
  load_ok(edit(kBase, "  inclination_deg: 25", "  inclination_deg: 31"));
}

// Just below mu_2 the steady I is so large that phi = phi_max - a I would be negative.
TEST(CaseLoader, SteadyPackingFractionMustBePositive) {
  const std::string text = edit(kBase, "  inclination_deg: 25", "  inclination_deg: 32.5");
  const auto issues = issues_of(text);
  EXPECT_EQ(issues.size(), 1u) << describe(issues);
  expect_issue(issues, "rheology.phi_slope", line_number(text, "  phi_slope: 0.31"),
               {"phi = phi_max - a I = ", "must lie in (0, 1]"});
  // A weaker dilatancy makes the same angle admissible.
  load_ok(edit(text, "  phi_slope: 0.31", "  phi_slope: 0.001"));
}

TEST(CaseLoader, InclinationMustBeAnAngleOfAChute) {
  for (const std::string& value : {std::string("0"), std::string("90"), std::string("-25")}) {
    SCOPED_TRACE(value);
    const std::string new_line = "  inclination_deg: " + value;
    const std::string text = edit(kBase, "  inclination_deg: 25", new_line);
    expect_issue(issues_of(text), "flow.inclination_deg", line_number(text, new_line),
                 {"must lie strictly between 0 and 90"});
  }
}

// ---------------------------------------------------------------- several errors at once

TEST(CaseLoader, EveryErrorOfAFileIsReportedAtOnce) {
  std::string text = kBase;
  text = edit(text, "  size_ratio: 1.5", "  size_ratio: 0.5");
  text = edit(text, "  large_fraction: 0.5", "  large_fraction: 1.5");
  text = edit(text, "  height: 25", "  height: -1");
  text = edit(text, "  drag_coefficient: 3.0", "  drag_coefficient: abc");
  text = edit(text, "  b: 0.042", "  b: 0");
  text = edit(text, "  phi_max: 0.60", "  phi_mx: 0.60");
  text = edit(text, "  points: 51", "  points: many");
  text = edit(text, "output:", "outptu:");
  const auto issues = issues_of(text);
  const std::map<std::string, std::string> expected = {
      {"mixture.size_ratio", "  size_ratio: 0.5"},
      {"mixture.large_fraction", "  large_fraction: 1.5"},
      {"flow.height", "  height: -1"},
      {"segregation.drag_coefficient", "  drag_coefficient: abc"},
      {"diffusion.b", "  b: 0"},
      {"rheology.phi_mx", "  phi_mx: 0.60"},
      {"solver.points", "  points: many"},
      {"outptu", "outptu:"}};
  for (const auto& [key, line] : expected) {
    const auto found = with_key(issues, key);
    ASSERT_EQ(found.size(), 1u) << key << describe(issues);
    EXPECT_EQ(found[0]->file, kSource);
    EXPECT_EQ(found[0]->line, line_number(text, line)) << found[0]->to_string();
  }
  // The missing phi_max is reported too; nothing else.
  EXPECT_EQ(with_key(issues, "rheology.phi_max").size(), 1u) << describe(issues);
  EXPECT_EQ(issues.size(), expected.size() + 1) << describe(issues);
  // The exception's text lists them all, one a line.
  try {
    load_case_text(text, kSource);
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(static_cast<std::size_t>(std::count(what.begin(), what.end(), '\n')),
              issues.size() - 1);
  }
}

// ---------------------------------------------------------------- files

class TempDir {
 public:
  TempDir() {
    const auto base = fs::temp_directory_path();
    for (int i = 0;; ++i) {
      path_ = base /
              ("segrheo_test_case_loader_" + std::to_string(::getpid()) + "_" + std::to_string(i));
      if (fs::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

TEST(CaseLoader, FileIssuesNameThePathAsGiven) {
  TempDir dir;
  const fs::path path = dir.path() / "bad case.yaml";
  const std::string text = edit(kBase, "  height: 25", "  height: 0");
  write_file(path, text);
  try {
    load_case_file(path.string());
    ADD_FAILURE() << "loaded";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << describe(e.issues());
    EXPECT_EQ(e.issues()[0].file, path.string());
    EXPECT_EQ(e.issues()[0].key, "flow.height");
    EXPECT_EQ(e.issues()[0].line, line_number(text, "  height: 0"));
  }
  const std::string missing = (dir.path() / "no such case.yaml").string();
  try {
    load_case_file(missing);
    ADD_FAILURE() << "loaded";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, missing);
    EXPECT_TRUE(contains(e.issues()[0].message, "cannot open")) << e.issues()[0].message;
  }
  // A good file loads and remembers its path.
  write_file(path, kBase);
  EXPECT_EQ(load_case_file(path.string()).value.source, path.string());
}

// ---------------------------------------------------------------- the shipped cases

fs::path cases_dir() { return fs::path(SEGRHEO_SOURCE_DIR) / "cases"; }

std::vector<fs::path> shipped_cases() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(cases_dir()))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedCases, EveryCaseLoadsCleanlyAndWritesToItsOwnDirectory) {
  const auto files = shipped_cases();
  ASSERT_FALSE(files.empty()) << cases_dir();
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    try {
      const LoadedCase loaded = load_case_file(file.string());
      EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
      // ../out/<stem> of cases/: the repository's out/ (paths are relative to the case file).
      EXPECT_EQ(loaded.value.output.directory,
                (cases_dir().parent_path() / "out" / file.stem()).lexically_normal().string());
    } catch (const ConfigError& e) {
      ADD_FAILURE() << describe(e.issues());
    }
  }
}

// Each theory curve of Figs. 2-4 of the paper has a case with the figure's parameters, in two
// versions: the DEM-calibrated inputs (the default) and the literature values (_literature).
TEST(ShippedCases, EachFigureCurveHasItsParameters) {
  struct Curve {
    std::string name;
    double r, f_t, theta;
    std::string alpha;
    double k;  // NaN: no k (constant and linear alpha)
    double m_n;
  };
  const double no_k = std::nan("");
  const std::vector<Curve> curves = {
      {"fig2a_constant", 1.5, 0.5, 25, "constant", no_k, 4.85},
      {"fig2a_linear", 1.5, 0.5, 25, "linear", no_k, 4.85},
      {"fig2a_quadratic", 1.5, 0.5, 25, "quadratic", 1.5, 4.85},
      {"fig2b_theta23", 1.5, 0.5, 23, "quadratic", 1.5, 4.85},
      {"fig2b_theta29", 1.5, 0.5, 29, "quadratic", 1.5, 4.85},
      {"fig3a_fT020", 1.5, 0.2, 25, "quadratic", 1.5, 4.85},
      {"fig3a_fT080", 1.5, 0.8, 25, "quadratic", 1.5, 4.85},
      {"fig3b_fT020", 2.0, 0.2, 25, "quadratic", 2.0, 11.57},
      {"fig3b_fT050", 2.0, 0.5, 25, "quadratic", 2.0, 11.57},
      {"fig3b_fT080", 2.0, 0.8, 25, "quadratic", 2.0, 11.57},
      {"fig4a_theta23", 1.5, 0.5, 23, "quadratic", 1.5, 4.85},
      {"fig4a_theta25", 1.5, 0.5, 25, "quadratic", 1.5, 4.85},
      {"fig4a_theta29", 1.5, 0.5, 29, "quadratic", 1.5, 4.85},
      {"fig4b_fT020", 1.5, 0.2, 25, "quadratic", 1.5, 4.85},
      {"fig4b_fT080", 1.5, 0.8, 25, "quadratic", 1.5, 4.85},
  };
  const LoadedCase reference =
      load_case_file((cases_dir() / "fig2a_quadratic_literature.yaml").string());
  // The DEM-calibrated versions take m_N, c, b and the rheology from validation_data/.
  const auto provided = [](const std::string& calibration, const std::string& section) {
    const YAML::Node n = YAML::LoadFile(
        (cases_dir().parent_path() / "validation_data" / calibration / "run" / "calibration.yaml")
            .string())["provides"][section];
    std::map<std::string, double> out;
    for (const auto& kv : n) out[kv.first.as<std::string>()] = kv.second.as<double>();
    return out;
  };
  const auto rheology = provided("dem_rheology_mono", "rheology");
  for (const auto& curve : curves) {
    for (const bool literature : {true, false}) {
      const std::string name = curve.name + (literature ? "_literature" : "");
      SCOPED_TRACE(name);
      const fs::path file = cases_dir() / (name + ".yaml");
      ASSERT_TRUE(fs::exists(file)) << file;
      const Case c = load_case_file(file.string()).value;
      EXPECT_EQ(c.mixture.size_ratio, curve.r);
      EXPECT_EQ(c.mixture.large_fraction, curve.f_t);
      EXPECT_EQ(c.flow.inclination_deg, curve.theta);
      EXPECT_EQ(c.flow.height, 25.0);  // mixture runs [paper]
      const auto& seg = c.segregation.parameters;
      EXPECT_EQ(c.segregation.model, "force_based");
      EXPECT_EQ(seg.choice("alpha"), curve.alpha);
      if (std::isnan(curve.k))
        EXPECT_FALSE(seg.has("k"));
      else
        EXPECT_EQ(seg.real("k"), curve.k);
      EXPECT_EQ(c.diffusion.model, reference.value.diffusion.model);
      EXPECT_EQ(c.rheology.model, reference.value.rheology.model);
      EXPECT_EQ(c.rheology.parameters.choices, reference.value.rheology.parameters.choices);
      EXPECT_EQ(c.solver.method, "closed_form");
      if (literature) {
        EXPECT_EQ(seg.real("neutral_mass"), curve.m_n);
        // The literature closures are those of fig2a_quadratic_literature.yaml in every case.
        EXPECT_EQ(seg.real("drag_coefficient"),
                  reference.value.segregation.parameters.real("drag_coefficient"));
        EXPECT_EQ(c.diffusion.parameters.reals, reference.value.diffusion.parameters.reals);
        EXPECT_EQ(c.rheology.parameters.reals, reference.value.rheology.parameters.reals);
      } else {
        const auto intruders = provided(
            curve.r == 1.5 ? "dem_intruders_r15" : "dem_intruders_r2_steady", "segregation");
        EXPECT_EQ(seg.real("neutral_mass"), intruders.at("neutral_mass"));
        EXPECT_EQ(seg.real("drag_coefficient"), intruders.at("drag_coefficient"));
        EXPECT_EQ(
            c.diffusion.parameters.real("b"),
            provided(curve.r == 1.5 ? "dem_intruders_r15" : "dem_intruders_r2_steady", "diffusion")
                .at("b"));
        for (const auto& [key, value] : rheology) {
          EXPECT_EQ(c.rheology.parameters.real(key), value) << key;
        }
      }
    }
  }
}

// ---------------------------------------------------------------- round trip

void expect_same_case(const Case& a, const Case& b) {
  EXPECT_EQ(a.mixture.size_ratio, b.mixture.size_ratio);
  EXPECT_EQ(a.mixture.large_fraction, b.mixture.large_fraction);
  EXPECT_EQ(a.flow.inclination_deg, b.flow.inclination_deg);
  EXPECT_EQ(a.flow.height, b.flow.height);
  EXPECT_EQ(a.flow.base_slip, b.flow.base_slip);
  for (const auto& [x, y] :
       {std::pair{&a.segregation, &b.segregation}, std::pair{&a.diffusion, &b.diffusion},
        std::pair{&a.rheology, &b.rheology}}) {
    EXPECT_EQ(x->model, y->model);
    EXPECT_EQ(x->parameters.reals, y->parameters.reals) << x->model;
    EXPECT_EQ(x->parameters.choices, y->parameters.choices) << x->model;
  }
  EXPECT_EQ(a.solver.method, b.solver.method);
  EXPECT_EQ(a.solver.points, b.solver.points);
  if (a.solver.method == "transient") {
    EXPECT_EQ(a.solver.cells, b.solver.cells);
    EXPECT_EQ(a.solver.grid, b.solver.grid);
    EXPECT_EQ(a.solver.scheme, b.solver.scheme);
    EXPECT_EQ(a.solver.momentum, b.solver.momentum);
    EXPECT_EQ(a.solver.rtol, b.solver.rtol);
    EXPECT_EQ(a.solver.atol, b.solver.atol);
    EXPECT_EQ(a.solver.t_end, b.solver.t_end);
    EXPECT_EQ(a.solver.steady_tolerance, b.solver.steady_tolerance);
    EXPECT_EQ(a.solver.max_steps, b.solver.max_steps);
    EXPECT_EQ(a.initial.composition, b.initial.composition);
    EXPECT_EQ(a.output.times, b.output.times);
    if (a.solver.momentum == "inertial") {
      EXPECT_EQ(a.solver.regularization, b.solver.regularization);
      EXPECT_EQ(a.initial.velocity, b.initial.velocity);
    }
  }
  // The resolved case names its directory absolutely (it is read from elsewhere).
  EXPECT_EQ(fs::absolute(a.output.directory).lexically_normal().string(), b.output.directory);
  EXPECT_EQ(a.output.plot, b.output.plot);
}

// resolved_case_yaml(c) loads again to the same values, and resolving that gives the same text.
void expect_round_trip(const Case& c) {
  const std::string yaml = resolved_case_yaml(c);
  LoadedCase again;
  try {
    again = load_case_text(yaml, "resolved.yaml");
  } catch (const ConfigError& e) {
    FAIL() << "the resolved case does not load:" << describe(e.issues()) << "\n" << yaml;
  }
  EXPECT_TRUE(again.warnings.empty());
  expect_same_case(c, again.value);
  again.value.source = c.source;
  EXPECT_EQ(resolved_case_yaml(again.value), yaml);
}

TEST(RoundTrip, EveryShippedCase) {
  for (const auto& file : shipped_cases()) {
    SCOPED_TRACE(file.string());
    expect_round_trip(load_case_file(file.string()).value);
  }
}

TEST(RoundTrip, DefaultsAreFilledInAndSurvive) {
  // No models, no alpha, no mean_diameter, no base_slip, no solver and output sections.
  std::string text = kBase;
  for (const auto& line :
       {"  base_slip: 0", "  model: force_based", "  alpha: quadratic", "  model: shear_scaled",
        "  model: mu_I", "  mean_diameter: volume", "solver:", "  method: closed_form",
        "  points: 51", "output:", "  directory: out/unit", "  plot: false"})
    text = edit(text, line, std::nullopt);
  const Case c = load_ok(text).value;
  EXPECT_EQ(c.segregation.model, "force_based");
  EXPECT_EQ(c.segregation.parameters.choice("alpha"), "quadratic");
  EXPECT_EQ(c.rheology.parameters.choice("mean_diameter"), "volume");
  const std::string yaml = resolved_case_yaml(c);
  for (const auto& part : {"base_slip: 0", "model: force_based", "alpha: quadratic",
                           "model: shear_scaled", "model: mu_I", "mean_diameter: volume",
                           "method: closed_form", "points: ", "directory: ", "plot: "})
    EXPECT_TRUE(contains(yaml, part)) << part << "\n" << yaml;
  expect_round_trip(c);
}

TEST(RoundTrip, AwkwardValuesSurviveExactly) {
  std::string text = kBase;
  text = edit(text, "  large_fraction: 0.5", "  large_fraction: 0.30000000000000004");
  text = edit(text, "  size_ratio: 1.5", "  size_ratio: 1.0000000000000002");
  text = edit(text, "  b: 0.042", "  b: 4.2e-2");
  text = edit(text, "  base_slip: 0", "  base_slip: 1e-300");
  text = edit(text, "  directory: out/unit", "  directory: \"out dir: #1 'q' \\\"x\\\"\"");
  text = edit(text, "  plot: false", "  plot: true");
  const Case c = load_ok(text).value;
  EXPECT_EQ(c.mixture.large_fraction, 0.1 + 0.2);
  EXPECT_EQ(c.output.directory, "inline/out dir: #1 'q' \"x\"");  // beside the case file
  expect_round_trip(c);
}

// ---------------------------------------------------------------- nearest_key

TEST(NearestKey, SuggestsTheClosestCandidate) {
  const std::vector<std::string> mixture = {"size_ratio", "large_fraction"};
  EXPECT_EQ(nearest_key("larg_fraction", mixture), "large_fraction");
  EXPECT_EQ(nearest_key("large_fracton", mixture), "large_fraction");
  EXPECT_EQ(nearest_key("size_raito", mixture), "size_ratio");
  EXPECT_EQ(nearest_key("Size_Ratio", mixture), "size_ratio");  // case-insensitive
  EXPECT_EQ(nearest_key("large_fraction", mixture), "large_fraction");
  const std::vector<std::string> sections = {"description", "mixture",  "flow",   "segregation",
                                             "diffusion",   "rheology", "solver", "output"};
  EXPECT_EQ(nearest_key("solvr", sections), "solver");
  EXPECT_EQ(nearest_key("segregaton", sections), "segregation");
  EXPECT_EQ(nearest_key("rheolgy", sections), "rheology");
  EXPECT_EQ(nearest_key("heigth", {"height", "weight"}), "height");
}

TEST(NearestKey, NothingWhenNoCandidateIsClose) {
  const std::vector<std::string> mixture = {"size_ratio", "large_fraction"};
  EXPECT_EQ(nearest_key("temperature", mixture), "");
  EXPECT_EQ(nearest_key("colour", {"model", "mu_s", "mu_2", "I_0", "phi_max"}), "");
  EXPECT_EQ(nearest_key("anything", {}), "");
}

}  // namespace

// ---------------------------------------------------------------- transient keys

std::string transient_base() {
  return edit(edit(kBase, "  method: closed_form", "  method: transient"), "  points: 51",
              "  cells: 60\n  scheme: sg_logmean\n  momentum: quasi_steady\n  rtol: 1.0e-5\n"
              "initial:\n  composition: small_near_base") +
         "  times: [0, 10, 100]\n";
}

TEST(TransientKeys, ValidTransientCaseLoadsWithItsValues) {
  const LoadedCase loaded = load_ok(transient_base());
  EXPECT_TRUE(loaded.warnings.empty());
  const Case& c = loaded.value;
  EXPECT_EQ(c.solver.method, "transient");
  EXPECT_EQ(c.solver.cells, 60);
  EXPECT_EQ(c.solver.rtol, 1e-5);
  EXPECT_EQ(c.initial.composition, "small_near_base");
  EXPECT_EQ(c.output.times, (std::vector<double>{0.0, 10.0, 100.0}));
  expect_round_trip(c);
}

TEST(TransientKeys, BadValuesAreLocatedAndExplained) {
  const std::string base = transient_base();
  {
    const std::string t = edit(base, "  cells: 60", "  cells: 2");
    expect_issue(issues_of(t), "solver.cells", line_number(t, "  cells: 2"), {"[4, 1000000]"});
  }
  {
    const std::string t = edit(base, "  scheme: sg_logmean", "  scheme: sg_logmaen");
    expect_issue(issues_of(t), "solver.scheme", line_number(t, "  scheme: sg_logmaen"),
                 {"sg_logmean", "upwind", "central", "did you mean 'sg_logmean'"});
  }
  {
    const std::string t = edit(base, "  rtol: 1.0e-5", "  rtol: -1");
    expect_issue(issues_of(t), "solver.rtol", line_number(t, "  rtol: -1"), {"must be > 0"});
  }
  {
    const std::string t = edit(base, "  composition: small_near_base", "  composition: layered");
    expect_issue(issues_of(t), "initial.composition", line_number(t, "  composition: layered"),
                 {"well_mixed", "small_near_base", "large_near_base", "from_file"});
  }
  {
    const std::string t = edit(base, "  composition: small_near_base", "  composition: from_file");
    expect_issue(issues_of(t), "initial.file", line_number(t, "  composition: from_file"), {"CSV"});
  }
  {
    const std::string t = edit(base, "  times: [0, 10, 100]", "  times: [0, -1, abc]");
    const auto issues = issues_of(t);
    EXPECT_EQ(with_key(issues, "output.times").size(), 2u) << describe(issues);
  }
  {
    const std::string t = edit(base, "  times: [0, 10, 100]", "  times: 10");
    expect_issue(issues_of(t), "output.times", line_number(t, "  times: 10"), {"list"});
  }
  {
    const std::string t =
        edit(edit(base, "  alpha: quadratic", "  alpha: constant"), "  k: 1.5", std::nullopt);
    expect_issue(issues_of(t), "segregation.alpha", line_number(t, "  alpha: constant"),
                 {"does not vanish at f = 1", "linear or quadratic"});
  }
}

TEST(TransientKeys, KeysOfTheOtherMethodAreWarnings) {
  // closed_form with transient keys, an initial section and output times.
  const std::string t = edit(edit(transient_base(), "  method: transient", "  method: closed_form"),
                             "  cells: 60", "  cells: 60\n  points: 31");
  const LoadedCase loaded = load_ok(t);
  std::string all;
  for (const auto& w : loaded.warnings) all += w + "\n";
  for (const char* key : {"'solver.cells'", "'solver.scheme'", "'solver.momentum'", "'solver.rtol'",
                          "section 'initial'", "'output.times'"})
    EXPECT_TRUE(contains(all, key)) << key << " not warned about:\n" << all;
  EXPECT_EQ(loaded.value.solver.points, 31);
  // And transient with closed_form's points.
  const LoadedCase t2 = load_ok(edit(transient_base(), "  cells: 60", "  cells: 60\n  points: 31"));
  ASSERT_EQ(t2.warnings.size(), 1u);
  EXPECT_TRUE(contains(t2.warnings.front(), "'solver.points' is ignored"));
}

TEST(TransientKeys, InitialFileIsRelativeToTheCaseFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("segrheo_loader_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "some" / "dir" / "data");
  { std::ofstream(dir / "some" / "dir" / "data" / "start.csv") << "y,f_L\n0,0.5\n1,0.5\n"; }
  const std::string t = edit(transient_base(), "  composition: small_near_base",
                             "  composition: from_file\n  file: data/start.csv");
  const LoadedCase loaded = load_ok(t, (dir / "some" / "dir" / "case.yaml").string());
  const std::filesystem::path file(loaded.value.initial.file);
  EXPECT_TRUE(file.is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(file, dir / "some" / "dir" / "data" / "start.csv"));
  // A file that is not there is reported by `check`, before any run.
  const std::string missing = edit(t, "  file: data/start.csv", "  file: data/none.csv");
  try {
    (void)load_case_text(missing, (dir / "some" / "dir" / "case.yaml").string());
    ADD_FAILURE() << "a missing initial.file should not load";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << describe(e.issues());
    EXPECT_EQ(e.issues()[0].key, "initial.file");
    EXPECT_EQ(e.issues()[0].line, line_number(missing, "  file: data/none.csv"));
    EXPECT_TRUE(contains(e.issues()[0].message, "no such file"));
  }
  std::filesystem::remove_all(dir);
}

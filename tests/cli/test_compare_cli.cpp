// `segrheo compare` and `segrheo fit` end to end: a prediction against a CSV reference and
// against a DEM mixture run directory (a tiny one, run here), the files written, the errors on
// bad references (exit 1, file and line named, nothing written), a scene that differs from the
// case's, and a case file whose name would break out of a gnuplot string.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;

namespace {

using namespace segrheo_cli_test;  // NOLINT(google-build-using-namespace): the fixture

const std::string kQuadratic = (kCases / "fig2a_quadratic_literature.yaml").string();

// The closed form's own profile, every 10th point, as a reference with se 0.01: rms 0 by
// construction, and a fit that must stay where it started.
std::string self_reference(const fs::path& run_dir) {
  const auto lines = lines_of(read_text(run_dir / "profile.csv"));
  std::string out = "# from profile.csv\ny,f_L,u,f_L_se\n";
  int row = 0;
  for (const auto& line : lines) {
    if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
    if (row++ % 10 != 0) continue;
    std::stringstream ss(line);
    std::string y, f, u;
    std::getline(ss, y, ',');
    std::getline(ss, f, ',');
    std::getline(ss, u, ',');
    out += y + "," + f + "," + u + ",0.01\n";
  }
  return out;
}

TEST_F(CliTest, CompareAgainstACsvWritesTheComparisonWhole) {
  ASSERT_EQ(segrheo("run " + quote(kQuadratic) + " --out run --no-plot").status, 0);
  write_text(work() / "ref.csv", self_reference(work() / "run"));
  const Result r = segrheo("compare " + quote(kQuadratic) + " ref.csv --out cmp --no-plot");
  ASSERT_EQ(r.status, 0) << shown(r);
  EXPECT_TRUE(contains(r.out, "layer height h = 25 d_S")) << r.out;
  const YAML::Node y = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  EXPECT_LT(y["f_L_rms"].as<double>(), 1e-9);
  EXPECT_LT(y["u_rms"].as<double>(), 1e-9);
  EXPECT_EQ(y["points"].as<int>(), 21);
  EXPECT_TRUE(y["f_L_chi2_per_point"]);
  EXPECT_FALSE(y["u_chi2_per_point"]);  // no u_se given
  // Provenance: the program and the commit it was built from, in the YAML and every CSV.
  EXPECT_EQ(y["written_by"].as<std::string>().rfind("segrheo 0.", 0), 0U);
  EXPECT_EQ(lines_of(read_text(work() / "cmp" / "comparison.csv"))
                .front()
                .rfind("# written by segrheo ", 0),
            0U);
  const Result version = segrheo("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("segrheo 0.", 0), 0U) << version.out;
  EXPECT_TRUE(contains(version.out, "(commit ")) << version.out;
  EXPECT_EQ(joined(listing(work() / "cmp")),
            "[.segrheo-output, comparison.csv, comparison.yaml, prediction.csv]");
  // The run directory as the prediction gives the same numbers.
  const Result again = segrheo("compare run ref.csv --out cmp2 --no-plot");
  ASSERT_EQ(again.status, 0) << shown(again);
  EXPECT_LT(YAML::LoadFile((work() / "cmp2" / "comparison.yaml").string())["f_L_rms"].as<double>(),
            1e-9);
}

TEST_F(CliTest, CompareRefusesBadReferencesAndWritesNothing) {
  const std::pair<std::string, std::string> bad[] = {
      {"y,u\n1,2\n", "ref.csv:1: the header must name columns y and f_L"},
      {"y,f_L\n1,0.2\n2,x\n", "ref.csv:3: 'f_L': 'x' is not a number"},
      {"y,f_L\n30,0.2\n31,0.3\n", "no reference bin in the range [0, 25]"}};
  for (const auto& [text, message] : bad) {
    write_text(work() / "ref.csv", text);
    const Result r = segrheo("compare " + quote(kQuadratic) + " ref.csv --out cmp --no-plot");
    EXPECT_EQ(r.status, 1) << shown(r);
    EXPECT_TRUE(contains(r.err, message)) << shown(r) << "\nlacks: " << message;
    EXPECT_FALSE(fs::exists(work() / "cmp"));
    EXPECT_FALSE(fs::exists(work() / "cmp.incomplete"));
  }
  write_text(work() / "ref.csv", "y,f_L\n1,0.2\n2,0.3\n");
  const Result range = segrheo("compare " + quote(kQuadratic) + " ref.csv --y-max 30 --no-plot");
  EXPECT_EQ(range.status, 1) << shown(range);
  EXPECT_TRUE(contains(range.err, "lies above the layer")) << shown(range);
}

TEST_F(CliTest, CompareWithATinyDemRunAndASceneThatDiffers) {
  // mixture_tiny: r = 1.5, f_T = 0.5 at 27 deg, three windows of 0.5 (seconds).
  const std::string tiny = (kCases / "dem" / "mixture_tiny.yaml").string();
  const Result dem = segrheo("calibrate " + quote(tiny) + " --out tiny");
  ASSERT_EQ(dem.status, 0) << shown(dem);
  // The Fig. 2(a) case is at 25 deg: refused, naming the key.
  const Result differs =
      segrheo("compare " + quote(kQuadratic) + " tiny --block-time 0.5 --steady-from 1 --no-plot");
  EXPECT_EQ(differs.status, 1) << shown(differs);
  EXPECT_TRUE(contains(differs.err, "'mixture.inclination_deg': the DEM run is at 27 deg"))
      << shown(differs);
  // The same scene at 27 deg: averaged over windows 1-2 (from t = 1.5: two blocks of one window).
  std::string text = read_text(kQuadratic);
  text.replace(text.find("inclination_deg: 25"), 19, "inclination_deg: 27");
  text.replace(text.find("height: 25 "), 11, "height: 8  ");
  write_text(work() / "tiny27.yaml", text);
  const Result r =
      segrheo("compare tiny27.yaml tiny --block-time 0.5 --steady-from 1.5 --out cmp --no-plot");
  ASSERT_EQ(r.status, 0) << shown(r);
  EXPECT_TRUE(contains(r.err, "not shown steady")) << shown(r);
  const YAML::Node y = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  EXPECT_EQ(y["averaged_blocks"].as<int>(), 2);
  EXPECT_TRUE(y["reference_surface"]);
  EXPECT_TRUE(y["u_chi2_per_point"]);
  const double rms = y["f_L_rms"].as<double>();
  EXPECT_TRUE(std::isfinite(rms) && rms > 0.0 && rms < 1.0) << rms;
  // --height-from reference solves on the measured surface, and says so.
  const Result h = segrheo(
      "compare tiny27.yaml tiny --block-time 0.5 --steady-from 1.5 --out cmp "
      "--no-plot --height-from reference");
  ASSERT_EQ(h.status, 0) << shown(h);
  const YAML::Node yh = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  EXPECT_DOUBLE_EQ(yh["layer_height"].as<double>(), yh["reference_surface"].as<double>());
  // A finished steady run of the case: the same profile comparison, phi included (the run's
  // profile.csv holds 12 digits), and no note about time (a steady run has none).
  ASSERT_EQ(segrheo("run tiny27.yaml --out run27 --no-plot").status, 0);
  const Result d =
      segrheo("compare run27 tiny --block-time 0.5 --steady-from 1.5 --out cmp_run --no-plot");
  ASSERT_EQ(d.status, 0) << shown(d);
  EXPECT_FALSE(contains(d.out + d.err, "not in time")) << shown(d);
  const YAML::Node yd = YAML::LoadFile((work() / "cmp_run" / "comparison.yaml").string());
  for (const char* name : {"f_L_rms", "u_rms", "phi_rms"}) {
    ASSERT_TRUE(y[name] && yd[name]) << name;
    EXPECT_NEAR(yd[name].as<double>(), y[name].as<double>(), 1e-6) << name;
  }
}

// Two DEM runs of one scene against each other (another seed here; another box size or LAMMPS
// in validation_data/): agreement.yaml with the combined-error statistics; a run compared with
// itself agrees exactly; runs of different scenes are refused and nothing is written.
TEST_F(CliTest, TwoDemRunsOfOneSceneAreComparedWithEachOther) {
  const std::string tiny = (kCases / "dem" / "mixture_tiny.yaml").string();
  ASSERT_EQ(segrheo("calibrate " + quote(tiny) + " --out tiny_a").status, 0);
  const Result b = segrheo("calibrate " + quote(tiny) + " --out tiny_b --set dem.seed=7");
  ASSERT_EQ(b.status, 0) << shown(b);
  const std::string steady = " --block-time 0.5 --steady-from 1 --no-plot";
  const Result r = segrheo("compare tiny_a tiny_b --out agree" + steady);
  ASSERT_EQ(r.status, 0) << shown(r);
  EXPECT_TRUE(contains(r.out, "two references")) << shown(r);
  const YAML::Node y = YAML::LoadFile((work() / "agree" / "agreement.yaml").string());
  const double rms = y["f_L_rms"].as<double>();
  EXPECT_TRUE(std::isfinite(rms) && rms > 0.0 && rms < 0.5) << rms;
  const double within = y["f_L_within_95"].as<double>();
  EXPECT_GE(within, 0.0);
  EXPECT_LE(within, 1.0);
  EXPECT_TRUE(y["u_chi2_per_point"]);
  EXPECT_TRUE(y["a_steady_shown"] && y["b_steady_shown"]);
  EXPECT_TRUE(fs::exists(work() / "agree" / "agreement.csv"));
  const Result self = segrheo("compare tiny_a tiny_a --out self" + steady);
  ASSERT_EQ(self.status, 0) << shown(self);
  const YAML::Node ys = YAML::LoadFile((work() / "self" / "agreement.yaml").string());
  EXPECT_EQ(ys["f_L_rms"].as<double>(), 0.0);
  EXPECT_EQ(ys["f_L_within_95"].as<double>(), 1.0);
  // Another incline: refused, naming the second run; no output directory.
  ASSERT_EQ(
      segrheo("calibrate " + quote(tiny) + " --out tiny_c --set mixture.inclination_deg=26").status,
      0);
  const Result other = segrheo("compare tiny_a tiny_c --out bad" + steady);
  EXPECT_EQ(other.status, 1) << shown(other);
  EXPECT_TRUE(contains(other.err, "tiny_c") && contains(other.err, "incline")) << shown(other);
  EXPECT_FALSE(fs::exists(work() / "bad"));
  // Options that belong to a case are refused for two runs.
  EXPECT_NE(segrheo("compare tiny_a tiny_b --set flow.height=20" + steady).status, 0);
}

// Several runs of one scene taken together (docs/theory.md, RE1-RE3): a run against the
// ensemble of two others carries the ensemble's kappa on its block errors (the same factor in
// every bin, at least 1); the ensemble's own errors are those of its mean; a case is compared with
// the ensemble as with one run; a run of another scene among them is refused.
TEST_F(CliTest, SeveralRunsOfOneSceneAreTakenTogether) {
  const std::string tiny = (kCases / "dem" / "mixture_tiny.yaml").string();
  for (const auto& [dir, seed] : {std::pair{"tiny_a", 3}, {"tiny_b", 7}, {"tiny_c", 9}})
    ASSERT_EQ(segrheo("calibrate " + quote(tiny) + " --out " + dir +
                      " --set dem.seed=" + std::to_string(seed))
                  .status,
              0);
  const std::string steady = " --block-time 0.5 --steady-from 1 --no-plot";
  ASSERT_EQ(segrheo("compare tiny_a tiny_b --out pair" + steady).status, 0);
  const Result r = segrheo("compare tiny_a tiny_b tiny_c --out ens" + steady);
  ASSERT_EQ(r.status, 0) << shown(r);
  const YAML::Node y = YAML::LoadFile((work() / "ens" / "agreement.yaml").string());
  EXPECT_EQ(y["b_runs"].as<int>(), 2);
  EXPECT_FALSE(y["a_runs"]);
  EXPECT_EQ(y["b_run_scatter"]["runs"].as<int>(), 2);
  const double kappa = y["single_run_error"]["f_L"].as<double>();
  EXPECT_GE(kappa, 1.0);
  EXPECT_NEAR(kappa * kappa, y["b_run_scatter"]["f_L_kappa2"].as<double>(), 1e-3 * kappa * kappa);
  EXPECT_TRUE(y["b_run1_steady_shown"] && y["b_run2_steady_shown"]);
  // Column 3 of agreement.csv is a's error: its block error in the pair, times kappa here.
  const auto column = [&](const fs::path& csv, int k) {
    std::vector<double> out;
    for (const auto& line : lines_of(read_text(csv))) {
      if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
      std::stringstream ss(line);
      std::string c;
      for (int i = 0; i < k; ++i) std::getline(ss, c, ',');
      out.push_back(std::stod(c));
    }
    return out;
  };
  const auto pair_se = column(work() / "pair" / "agreement.csv", 3);
  const auto ens_se = column(work() / "ens" / "agreement.csv", 3);
  ASSERT_EQ(pair_se.size(), ens_se.size());
  for (std::size_t k = 0; k < pair_se.size(); ++k)
    EXPECT_NEAR(ens_se[k], kappa * pair_se[k], 1e-4 * (ens_se[k] + 1e-12)) << "bin " << k;
  // A case against the ensemble.
  std::string text = read_text(kCases / "transient_fig2a_well_mixed.yaml");
  text.replace(text.find("inclination_deg: 25"), 19, "inclination_deg: 27");
  text.replace(text.find("height: 25 "), 11, "height: 8  ");
  write_text(work() / "case27.yaml", text);
  const Result c = segrheo("compare case27.yaml tiny_b tiny_c --out cmp" + steady);
  ASSERT_EQ(c.status, 0) << shown(c);
  const YAML::Node yc = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  EXPECT_TRUE(yc["run_scatter"]) << read_text(work() / "cmp" / "comparison.yaml");
  EXPECT_TRUE(contains(read_text(work() / "cmp" / "comparison.yaml"), "tiny_b + tiny_c"));
  // A run of another incline among them: refused, nothing written.
  ASSERT_EQ(segrheo("calibrate " + quote(tiny) + " --out tiny_26 --set mixture.inclination_deg=26")
                .status,
            0);
  const Result bad = segrheo("compare tiny_a tiny_b tiny_26 --out bad" + steady);
  EXPECT_EQ(bad.status, 1) << shown(bad);
  EXPECT_TRUE(contains(bad.err, "tiny_26") && contains(bad.err, "incline")) << shown(bad);
  EXPECT_FALSE(fs::exists(work() / "bad"));
}

// A mixture of three species, DEM (the tiny scene with sizes 1, 1.5, 2 in equal volumes) against
// the continuum's ternary case on the same scene: every species both name is compared on its
// share, the largest's being f_L, and the separation of the largest and the smallest species in
// time; two such runs agree species by species.
TEST_F(CliTest, ThreeSpeciesAreComparedSpeciesBySpecies) {
  std::string dem = read_text(kCases / "dem" / "mixture_tiny.yaml");
  const std::string binary = "  size_ratio: 1.5\n  large_fraction: 0.5\n";
  ASSERT_NE(dem.find(binary), std::string::npos);
  dem.replace(dem.find(binary), binary.size(),
              "  species: [{name: small, diameter: 1}, {name: medium, diameter: 1.5}, {name: "
              "large, diameter: 2}]\n  fractions: [0.333333333333333, 0.333333333333333, "
              "0.333333333333334]\n");
  dem.replace(dem.find("windows: 3"), 10, "windows: 6");
  write_text(work() / "dem3.yaml", dem);
  ASSERT_EQ(segrheo("calibrate dem3.yaml --out dem3").status, 0);
  ASSERT_EQ(segrheo("calibrate dem3.yaml --out dem3b --set dem.seed=8").status, 0);
  // Species named small and large are the binary keys of summary.yaml's windows: each key once.
  const std::string summary = read_text(work() / "dem3" / "summary.yaml");
  const std::string first = summary.substr(summary.find("  - {window: 0"));
  const std::string line = first.substr(0, first.find('\n'));
  auto count = [&](const std::string& key) {
    std::size_t n = 0;
    for (auto at = line.find(key); at != std::string::npos; at = line.find(key, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("centre_large:"), 1u) << line;
  EXPECT_EQ(count("centre_small:"), 1u) << line;
  EXPECT_EQ(count("centre_medium:"), 1u) << line;
  std::string c = read_text(kCases / "ternary_equal_volumes.yaml");
  c.replace(c.find("inclination_deg: 25"), 19, "inclination_deg: 27");
  c.replace(c.find("height: 25"), 10, "height: 8");
  for (std::size_t at; (at = c.find("../validation_data")) != std::string::npos;)
    c.replace(at, 18, (kCases.parent_path() / "validation_data").string());
  write_text(work() / "ternary27.yaml", c);
  const std::string steady = " --block-time 1 --steady-from 1.5 --no-plot";
  const Result r = segrheo("compare ternary27.yaml dem3 --out cmp" + steady);
  ASSERT_EQ(r.status, 0) << shown(r);
  EXPECT_TRUE(contains(r.out, "f_medium: rms")) << r.out;
  const YAML::Node y = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  for (const char* name : {"f_small_rms", "f_medium_rms", "f_large_rms"}) {
    ASSERT_TRUE(y[name]) << name;
    EXPECT_GT(y[name].as<double>(), 0.0);
  }
  EXPECT_EQ(y["f_large_rms"].as<double>(), y["f_L_rms"].as<double>());
  EXPECT_FALSE(y["species_not_compared"]);
  // comparison.csv holds every species' share bin by bin: the rms of its f_medium_diff column
  // is the YAML's.
  std::vector<std::string> rows;
  for (const auto& l : lines_of(read_text(work() / "cmp" / "comparison.csv")))
    if (!l.empty() && l[0] != '#') rows.push_back(l);
  ASSERT_GE(rows.size(), 2U);
  const std::string medium = "f_medium_ref,f_medium_se,f_medium_pred,f_medium_diff";
  ASSERT_TRUE(contains(rows[0], "f_small_ref,") && contains(rows[0], medium) &&
              contains(rows[0], ",f_large_diff"))
      << rows[0];
  std::size_t diff_column = 0;
  for (std::size_t at = 0; at < rows[0].find(medium); at = rows[0].find(',', at) + 1) ++diff_column;
  diff_column += 3;
  double sum2 = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::string cell = rows[k];
    for (std::size_t n = 0; n < diff_column; ++n) cell = cell.substr(cell.find(',') + 1);
    const double d = std::stod(cell.substr(0, cell.find(',')));
    sum2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(rows.size() - 1)),
              y["f_medium_rms"].as<double>(), 1e-8);
  // The mixture's own diffusivity (SA3) of every species by name, and of the mixture.
  // (Each key once: the species small and large are b_small and b_large.)
  const std::string cmp_text = read_text(work() / "cmp" / "comparison.yaml");
  const std::string b_line = cmp_text.substr(cmp_text.find("dem_diffusivity:"));
  EXPECT_EQ(b_line.find("b_small:"), b_line.rfind("b_small:", b_line.find('\n')))
      << b_line.substr(0, b_line.find('\n'));
  EXPECT_EQ(b_line.find("b_large:"), b_line.rfind("b_large:", b_line.find('\n')))
      << b_line.substr(0, b_line.find('\n'));
  const YAML::Node b = y["dem_diffusivity"];
  ASSERT_TRUE(b) << read_text(work() / "cmp" / "comparison.yaml");
  for (const char* name : {"b_small", "b_medium", "b_large", "b_mix"}) {
    ASSERT_TRUE(b[name]) << name;
    EXPECT_GT(b[name][0].as<double>(), 0.0) << name;
  }
  // In time too: the separation of the largest and the smallest species' centres.
  ASSERT_TRUE(y["separation_rms"]) << read_text(work() / "cmp" / "comparison.yaml");
  EXPECT_GT(y["separation_rms"].as<double>(), 0.0);
  // And each pair adjacent in size on its own separation, smallest first.
  const YAML::Node pairs = y["pair_separations"];
  ASSERT_TRUE(pairs && pairs.size() == 2) << read_text(work() / "cmp" / "comparison.yaml");
  EXPECT_EQ(pairs[0]["upper"].as<std::string>(), "medium");
  EXPECT_EQ(pairs[0]["lower"].as<std::string>(), "small");
  EXPECT_EQ(pairs[1]["upper"].as<std::string>(), "large");
  EXPECT_EQ(pairs[1]["lower"].as<std::string>(), "medium");
  for (const auto& p : pairs) EXPECT_GE(p["rms"].as<double>(), 0.0);
  EXPECT_TRUE(
      contains(read_text(work() / "cmp" / "separation.csv"),
               "\nt,s_ref,s_pred,s_medium_small_ref,s_medium_small_pred,s_large_medium_ref"))
      << read_text(work() / "cmp" / "separation.csv");
  // A finished run of the ternary case: species by species from its profile.csv, as the case
  // solved on the fly (the file holds 12 digits), and said to be not in time.
  ASSERT_EQ(segrheo("run ternary27.yaml --out t27 --no-plot").status, 0);
  const Result from_dir = segrheo("compare t27 dem3 --out cmp_dir" + steady);
  ASSERT_EQ(from_dir.status, 0) << shown(from_dir);
  EXPECT_TRUE(contains(from_dir.out, "not in time")) << from_dir.out;
  const YAML::Node yd = YAML::LoadFile((work() / "cmp_dir" / "comparison.yaml").string());
  for (const char* name : {"f_small_rms", "f_medium_rms", "f_large_rms", "f_L_rms", "phi_rms"}) {
    ASSERT_TRUE(yd[name]) << name << "\n" << read_text(work() / "cmp_dir" / "comparison.yaml");
    EXPECT_NEAR(yd[name].as<double>(), y[name].as<double>(), 1e-6) << name;
  }
  EXPECT_FALSE(yd["species_not_compared"]);
  // The run's profile.csv is also a CSV reference of three species by name: the case it came
  // from meets it species by species to the file's digits; a binary case is another scene.
  const Result csv = segrheo("compare ternary27.yaml t27/profile.csv --out cmp_csv --no-plot");
  ASSERT_EQ(csv.status, 0) << shown(csv);
  const YAML::Node yc = YAML::LoadFile((work() / "cmp_csv" / "comparison.yaml").string());
  for (const char* name : {"f_small_rms", "f_medium_rms", "f_large_rms"}) {
    ASSERT_TRUE(yc[name]) << name << "\n" << read_text(work() / "cmp_csv" / "comparison.yaml");
    EXPECT_LT(yc[name].as<double>(), 1e-9) << name;
  }
  const Result csv_binary =
      segrheo("compare " + quote(kQuadratic) + " t27/profile.csv --out bad_csv --no-plot");
  EXPECT_EQ(csv_binary.status, 1) << shown(csv_binary);
  EXPECT_TRUE(contains(csv_binary.err, "the reference has 3 species")) << shown(csv_binary);
  EXPECT_FALSE(fs::exists(work() / "bad_csv"));
  // A pair's parameter fitted on every species' share; the fitted case runs as it is.
  const Result fit =
      segrheo("fit ternary27.yaml dem3 --free 'segregation.pairs[1].k' --out fit" + steady);
  ASSERT_EQ(fit.status, 0) << shown(fit);
  EXPECT_TRUE(contains(fit.out, "2 of the 3 species")) << fit.out;
  const YAML::Node fy = YAML::LoadFile((work() / "fit" / "fit.yaml").string());
  ASSERT_TRUE(fy["parameters"]["segregation.pairs[1].k"]) << read_text(work() / "fit" / "fit.yaml");
  const Result again = segrheo("run fit/fitted_case.yaml --out fitted --no-plot");
  ASSERT_EQ(again.status, 0) << shown(again);
  // A binary case of the same largest size ratio, f_T and incline: another scene, refused.
  const Result binary_case =
      segrheo("compare " + quote(kQuadratic) +
              " dem3 --out bad --set mixture.size_ratio=2 --set segregation.neutral_mass=10.88 "
              "--set mixture.large_fraction=0.333333333333334 "
              "--set flow.inclination_deg=27 --set flow.height=8" +
              steady);
  EXPECT_EQ(binary_case.status, 1) << shown(binary_case);
  EXPECT_TRUE(contains(binary_case.err, "3 species")) << shown(binary_case);
  EXPECT_FALSE(fs::exists(work() / "bad"));
  const Result two = segrheo("compare dem3 dem3b --out agree" + steady);
  ASSERT_EQ(two.status, 0) << shown(two);
  const YAML::Node a = YAML::LoadFile((work() / "agree" / "agreement.yaml").string());
  EXPECT_EQ(a["f_large_rms"].as<double>(), a["f_L_rms"].as<double>());
  EXPECT_TRUE(a["f_small_chi2_per_point"] && a["f_medium_within_95"]);
}

TEST_F(CliTest, ATransientCaseIsComparedInTimeWithADemRunFromItsStart) {
  const std::string tiny = (kCases / "dem" / "mixture_tiny.yaml").string();
  ASSERT_EQ(segrheo("calibrate " + quote(tiny) + " --out tiny").status, 0);
  std::string text = read_text(kCases / "transient_fig2a_well_mixed.yaml");
  text.replace(text.find("inclination_deg: 25"), 19, "inclination_deg: 27");
  text.replace(text.find("height: 25 "), 11, "height: 8  ");
  write_text(work() / "transient27.yaml", text);
  const Result r = segrheo(
      "compare transient27.yaml tiny --block-time 0.5 --steady-from 1.5 --out cmp --no-plot");
  ASSERT_EQ(r.status, 0) << shown(r);
  EXPECT_TRUE(contains(r.out, "separation y_L - y_S: rms")) << r.out;
  std::vector<std::string> rows;  // the header and the three windows' midpoints
  for (const auto& line : lines_of(read_text(work() / "cmp" / "separation.csv"))) {
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 4U);
  EXPECT_EQ(rows[0], "t,s_ref,s_pred");
  EXPECT_EQ(rows[1].substr(0, 5), "1.25,");
  // From a well-mixed start the prediction's separation grows with time.
  const auto cell = [](const std::string& row, int k) {
    std::stringstream ss(row);
    std::string c;
    for (int i = 0; i <= k; ++i) std::getline(ss, c, ',');
    return std::stod(c);
  };
  EXPECT_GT(cell(rows[3], 2), cell(rows[1], 2));
  EXPECT_GT(cell(rows[1], 2), 0.0);
  const YAML::Node y = YAML::LoadFile((work() / "cmp" / "comparison.yaml").string());
  EXPECT_TRUE(y["separation_rms"]);
}

TEST_F(CliTest, FitRecoversTheCaseItsReferenceCameFrom) {
  // Reference from k = 0.8; the fit starts from the case's k = 1.5.
  std::string text = read_text(kQuadratic);
  text.replace(text.find("k: 1.5 "), 7, "k: 0.8 ");
  write_text(work() / "truth.yaml", text);
  ASSERT_EQ(segrheo("run truth.yaml --out truth --no-plot").status, 0);
  write_text(work() / "ref.csv", self_reference(work() / "truth"));
  const Result r =
      segrheo("fit " + quote(kQuadratic) + " ref.csv --free segregation.k --out fit --no-plot");
  ASSERT_EQ(r.status, 0) << shown(r);
  const YAML::Node y = YAML::LoadFile((work() / "fit" / "fit.yaml").string());
  EXPECT_NEAR(y["parameters"]["segregation.k"]["value"].as<double>(), 0.8, 1e-4);
  EXPECT_LT(y["rms_after"]["f_L"].as<double>(), 1e-5);
  EXPECT_GT(y["rms_before"]["f_L"].as<double>(), 0.01);
  // The fitted case runs as it is.
  EXPECT_EQ(segrheo("run fit/fitted_case.yaml --out again --no-plot").status, 0);
  const Result bad = segrheo("fit " + quote(kQuadratic) + " ref.csv --free segregation.kk");
  EXPECT_EQ(bad.status, 64) << shown(bad);
  EXPECT_TRUE(contains(bad.err, "'segregation.kk' is not a real parameter")) << shown(bad);
}

TEST_F(CliTest, ACaseNamedToBreakOutOfAGnuplotStringRunsNoCommand) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot is not on PATH";
  const std::string name = "q'; system('touch PWNED'); x='`touch PWNED2`.yaml";
  write_text(work() / name, read_text(kQuadratic));
  ASSERT_EQ(segrheo("run " + quote(name) + " --out run --no-plot").status, 0);
  write_text(work() / "ref.csv", self_reference(work() / "run"));
  const Result r = segrheo("compare " + quote(name) + " ref.csv --out cmp");
  ASSERT_EQ(r.status, 0) << shown(r);
  const Result run = segrheo("run " + quote(name) + " --out run2");
  ASSERT_EQ(run.status, 0) << shown(run);
  EXPECT_TRUE(fs::is_regular_file(work() / "cmp" / "f_L.png"));
  EXPECT_FALSE(fs::exists(work() / "PWNED"));
  EXPECT_FALSE(fs::exists(work() / "cmp" / "PWNED"));
  EXPECT_FALSE(fs::exists(work() / "run2" / "PWNED"));
  EXPECT_FALSE(fs::exists(work() / "cmp" / "PWNED2"));
}

}  // namespace

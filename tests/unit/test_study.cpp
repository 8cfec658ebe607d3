// The study layer: reading reference CSVs (errors with file, column and line), the steady
// average of DEM mixture windows (its standard errors' coverage, the plateau fit against a known
// approach), the per-bin comparison against hand-computed metrics, and the fit, which recovers
// known parameters from noisy synthetic profiles with intervals that cover them 95% of the time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/reference_reader.hpp"
#include "segrheo/study/case_parameters.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/comparison_files.hpp"
#include "segrheo/study/least_squares.hpp"
#include "segrheo/study/profile_comparison.hpp"
#include "segrheo/study/profile_fit.hpp"
#include "segrheo/study/reference_agreement.hpp"
#include "segrheo/study/run_ensemble.hpp"
#include "segrheo/study/steady_average.hpp"
#include "segrheo/study/uncertainty_band.hpp"
#include "ternary_case_text.hpp"
#include "test_files.hpp"

namespace segrheo {
namespace {

namespace fs = std::filesystem;
using segrheo::testing::write_text;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("segrheo_test_study_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string issue_text(const ConfigError& e) {
  std::string s;
  for (const auto& i : e.issues()) s += i.to_string() + "\n";
  return s;
}

TEST(ReferenceCsv, ReadsColumnsByNameAndSkipsComments) {
  const fs::path f = scratch("read") / "ref.csv";
  write_text(f,
             "# DEM chunks\n# y: d_S\nz,y,f_L,u,f_L_se\n9,0.5,0.1,0.2,0.01\n9,1.5,0.3,0.6,0.02\n");
  const ReferenceProfile r = read_reference_csv(f.string());
  ASSERT_EQ(r.size(), 2U);
  EXPECT_DOUBLE_EQ(r.y[1], 1.5);
  EXPECT_DOUBLE_EQ(r.f_L[0], 0.1);
  EXPECT_DOUBLE_EQ(r.u[1], 0.6);
  EXPECT_DOUBLE_EQ(r.f_L_se[1], 0.02);
  EXPECT_TRUE(r.u_se.empty());
  EXPECT_EQ(r.lines[1], 5);
}

// Three or more shares by name beside f_L are a mixture of that many species, each with its
// standard error where given; one such column (f_S of a binary file) is no species at all.
TEST(ReferenceCsv, ReadsTheSharesOfThreeOrMoreSpeciesByName) {
  const fs::path dir = scratch("species");
  write_text(dir / "ternary.csv",
             "y,f_small,f_medium,f_medium_se,f_large,f_L,f_L_se\n0.5,0.7,0.2,0.01,0.1,0.1,0.02\n"
             "1.5,0.3,0.3,0.02,0.4,0.4,0.03\n");
  const ReferenceProfile r = read_reference_csv((dir / "ternary.csv").string());
  ASSERT_EQ(r.species_names, (std::vector<std::string>{"small", "medium", "large"}));
  ASSERT_EQ(r.species_count, std::optional<std::size_t>{3});
  ASSERT_EQ(r.species_f.size(), 3U);
  EXPECT_DOUBLE_EQ(r.species_f[0][1], 0.3);
  EXPECT_DOUBLE_EQ(r.species_f[2][1], 0.4);
  EXPECT_TRUE(r.species_f_se[0].empty());
  ASSERT_EQ(r.species_f_se[1].size(), 2U);
  EXPECT_DOUBLE_EQ(r.species_f_se[1][1], 0.02);
  EXPECT_DOUBLE_EQ(r.f_L_se[0], 0.02);
  write_text(dir / "binary.csv", "y,f_L,f_S\n0.5,0.1,0.9\n");
  const ReferenceProfile b = read_reference_csv((dir / "binary.csv").string());
  EXPECT_TRUE(b.species_names.empty());
  EXPECT_FALSE(b.species_count.has_value());
  // A share outside [0, 1] names its column; a solver's slack is clipped into it.
  write_text(dir / "over.csv", "y,f_a,f_b,f_c,f_L\n0.5,0.5,0.5000004,-0.0000004,0.5\n");
  try {
    (void)read_reference_csv((dir / "over.csv").string());
    ADD_FAILURE() << "accepted f_c = -4e-7";
  } catch (const ConfigError& e) {
    EXPECT_NE(issue_text(e).find(":2: 'f_c': f_c = -4e-07 must lie in [0, 1]"), std::string::npos)
        << issue_text(e);
  }
  const ReferenceProfile clipped = read_reference_csv((dir / "over.csv").string(), {1e-3, {}});
  EXPECT_EQ(clipped.species_f[2][0], 0.0);
  EXPECT_THROW((void)read_reference_csv((dir / "over.csv").string(), {1e-7, {}}), ConfigError);
  // Columns derived from a share are no species: a compare's own prediction.csv (f_L_low,
  // f_L_high) and comparison.csv (f_<name>_ref, _pred, _diff) name three species each.
  write_text(dir / "derived.csv",
             "y,f_L,f_L_low,f_L_high,f_a,f_b,f_c,f_a_ref,f_a_pred,f_a_diff,f_b_low\n"
             "0.5,0.2,nan,nan,0.5,0.3,0.2,0.5,0.4,-0.1,0.1\n");
  const ReferenceProfile d = read_reference_csv((dir / "derived.csv").string());
  EXPECT_EQ(d.species_names, (std::vector<std::string>{"a", "b", "c"}));
  // A known case names its species: exactly those columns are read, a missing one is an error.
  const ReferenceProfile named =
      read_reference_csv((dir / "derived.csv").string(), {1e-9, {"c", "a"}});
  EXPECT_EQ(named.species_names, (std::vector<std::string>{"c", "a"}));
  EXPECT_DOUBLE_EQ(named.species_f[0][0], 0.2);
  try {
    (void)read_reference_csv((dir / "derived.csv").string(), {1e-9, {"a", "z"}});
    ADD_FAILURE() << "accepted a species without its column";
  } catch (const ConfigError& e) {
    EXPECT_NE(issue_text(e).find(":1: 'f_z': no column f_z for the species z"), std::string::npos)
        << issue_text(e);
  }
  // A species' standard error is an error: >= 0, named by its column.
  write_text(dir / "se.csv", "y,f_L,f_a,f_b,f_c,f_b_se\n0.5,0.2,0.5,0.3,0.2,-0.01\n");
  try {
    (void)read_reference_csv((dir / "se.csv").string());
    ADD_FAILURE() << "accepted f_b_se = -0.01";
  } catch (const ConfigError& e) {
    EXPECT_NE(issue_text(e).find(":2: 'f_b_se': a standard error must be >= 0"), std::string::npos)
        << issue_text(e);
  }
}

TEST(ReferenceCsv, BadFilesNameTheColumnAndTheLine) {
  const fs::path dir = scratch("bad");
  const std::pair<std::string, std::string> cases[] = {
      {"y,u\n0.5,0.1\n", ":1: the header must name columns y and f_L"},
      {"y,f_L\n0.5,0.1\n1.0,abc\n", ":3: 'f_L': 'abc' is not a number"},
      {"y,f_L\n0.5,1.2\n", ":2: 'f_L': f_L = 1.2 must lie in [0, 1]"},
      {"y,f_L\n0.5,0.1\n0.4,0.2\n", ":3: 'y': y must increase"},
      {"y,f_L\n0.5,0.1,7\n", ":2: expected 2 fields, got 3"},
      {"y,f_L,f_L_se\n0.5,0.1,-1\n", ":2: 'f_L_se': a standard error must be >= 0"},
      {"# only comments\n", "no header line"},
      {"y,f_L\n", "no rows of data"}};
  int k = 0;
  for (const auto& [text, expected] : cases) {
    const fs::path f = dir / ("bad" + std::to_string(k++) + ".csv");
    write_text(f, text);
    try {
      (void)read_reference_csv(f.string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(issue_text(e).find(expected), std::string::npos)
          << issue_text(e) << " lacks " << expected;
      EXPECT_NE(issue_text(e).find(f.string()), std::string::npos);
    }
  }
}

TEST(ReferenceProfile, HalfBulkHeightInterpolatesTheSurface) {
  std::vector<double> y, phi;
  for (int b = 0; b < 30; ++b) {
    y.push_back(0.5 * b + 0.25);
    phi.push_back(y.back() < 12.0 ? 0.58 : 0.0);
  }
  phi[24] = 0.2;  // y = 12.25: half of 0.58 falls between y = 11.75 and 12.25
  const auto h = half_bulk_height(y, phi);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(*h, 11.75 + 0.5 * (0.58 - 0.29) / (0.58 - 0.2), 1e-12);
}

// Windows of a synthetic "DEM run": phi = 0.6, f_L(y) = y / 10 and u = y plus independent
// Gaussian noise per window (independent from window to window), and the species' centres from
// the profile.
std::vector<dem::CycleRecord> synthetic_windows(int count, double window, double noise,
                                                std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<dem::CycleRecord> out;
  for (int k = 0; k < count; ++k) {
    dem::CycleRecord r;
    r.cycle = k;
    r.start_time = 10.0 + window * k;
    for (int b = 0; b < 20; ++b) {
      const double y = 0.5 * b + 0.25;
      r.profile.y.push_back(y);
      r.profile.phi.push_back(0.6);
      r.profile.large_fraction.push_back(y / 10.0 + n(rng));
      r.profile.u.push_back(y + n(rng));
      r.profile.stress_xy.push_back(0.0);
      r.profile.stress_yy.push_back(0.0);
    }
    out.push_back(std::move(r));
  }
  return out;
}

// The steady average of `windows` (f_L = y / 10 in truth) with SA4's errors and with SA2's:
// counts the bins whose 95% interval (q standard errors) covers the truth with each, and adds
// up SA4's g of f_L. Checks that SA4's errors are SA2's times sqrt(max(1, g)).
struct Coverage {
  int sa4 = 0, sa2 = 0, total = 0;
  double g_sum = 0.0;
  int blocks = 0, long_blocks = 0;
  double long_block_time = 0.0;
  [[nodiscard]] double sa4_share() const { return static_cast<double>(sa4) / total; }
  [[nodiscard]] double sa2_share() const { return static_cast<double>(sa2) / total; }
};

void count_coverage(const std::vector<dem::CycleRecord>& windows, double q, Coverage& c) {
  SteadyAverageOptions o;
  o.steady_from = 0.0;
  const SteadyAverage a = steady_average(windows, 20.0, o);
  o.correct_for_correlation = false;
  const SteadyAverage plain = steady_average(windows, 20.0, o);
  ASSERT_TRUE(a.correlation.has_value());
  ASSERT_TRUE(plain.correlation.has_value());
  EXPECT_DOUBLE_EQ(plain.correlation->f_L, a.correlation->f_L);
  c.blocks = a.blocks;
  c.long_blocks = a.correlation->long_blocks;
  c.long_block_time = a.correlation->long_block_time;
  c.g_sum += a.correlation->f_L;
  for (std::size_t b = 0; b < a.profile.size(); ++b) {
    const double d = std::abs(a.profile.f_L[b] - a.profile.y[b] / 10.0);
    EXPECT_NEAR(a.profile.f_L_se[b],
                plain.profile.f_L_se[b] * std::sqrt(std::max(1.0, a.correlation->f_L)), 1e-15);
    c.sa4 += d <= q * a.profile.f_L_se[b] ? 1 : 0;
    c.sa2 += d <= q * plain.profile.f_L_se[b] ? 1 : 0;
    ++c.total;
  }
}

TEST(SteadyAverage, StandardErrorsCoverTheTrueProfile95PercentOfTheTime) {
  std::mt19937_64 rng(7);
  Coverage c;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    // 100 windows of 20 = 20 blocks of 100.
    count_coverage(synthetic_windows(100, 20.0, 0.05, rng), t_quantile_975(19), c);
    ASSERT_EQ(c.blocks, 20);
  }
  const double share = c.sa4_share(), plain_share = c.sa2_share();
  std::printf(
      "steady average: 95%% intervals cover f_L in %.4f (SA2) and %.4f (SA4) of %d bins; "
      "mean g %.3f\n",
      plain_share, share, c.total, c.g_sum / trials);
  // Binomial sd of the share over 6000 bins (correlated in blocks of 20 per trial): < 0.01.
  EXPECT_NEAR(plain_share, 0.95, 0.02);
  EXPECT_NEAR(share, 0.95, 0.025);  // max(1, g) errs on the wide side when g is noise
  EXPECT_NEAR(c.g_sum / trials, 1.0, 0.1);
}

// A flow that fluctuates more slowly than a block: f_L of every bin an AR(1) series with a
// correlation time of 100 (a block), half of it common to all bins as the layer's slow modes
// are. SA2's errors then cover the truth about 75% of the time; SA4's, about 90% (it corrects
// to blocks of 600, not beyond: docs/theory.md, SA4).
TEST(SteadyAverage, CorrelationBeyondABlockWidensTheErrorsTowardTheirCoverage) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  const double rho = std::exp(-20.0 / 100.0), kick = std::sqrt(1.0 - rho * rho);
  Coverage c;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    auto windows = synthetic_windows(150, 20.0, 0.0, rng);  // 30 blocks of 100
    std::vector<double> x(20);
    for (auto& v : x) v = n(rng);
    double common = n(rng);
    for (auto& w : windows) {
      common = rho * common + kick * n(rng);
      for (std::size_t b = 0; b < 20; ++b) {
        x[b] = rho * x[b] + kick * n(rng);
        w.profile.large_fraction[b] += 0.05 * std::sqrt(0.5) * (x[b] + common);
      }
    }
    count_coverage(windows, 1.96, c);
    EXPECT_EQ(c.long_blocks, 5);
    EXPECT_DOUBLE_EQ(c.long_block_time, 600.0);
  }
  const double raw_share = c.sa2_share(), share = c.sa4_share();
  std::printf(
      "steady average, correlated flow: 95%% intervals cover f_L in %.3f (SA2) and %.3f "
      "(SA4) of %d bins; mean g %.2f\n",
      raw_share, share, c.total, c.g_sum / trials);
  // The common mode makes the bins of one trial move together: the shares' sd is about 0.015.
  EXPECT_LT(raw_share, 0.85);
  EXPECT_GT(share, 0.86);
  EXPECT_LT(share, 0.97);
  EXPECT_GT(c.g_sum / trials, 1.5);
}

TEST(SteadyAverage, AveragesOnlyWholeBlocksAfterTheSteadyTime) {
  std::mt19937_64 rng(3);
  const auto windows = synthetic_windows(23, 20.0, 0.0, rng);
  SteadyAverageOptions o;
  o.steady_from = 100.0;  // windows starting at 110 on: 18 of them, three whole blocks
  const SteadyAverage a = steady_average(windows, 20.0, o);
  EXPECT_EQ(a.blocks, 3);
  EXPECT_EQ(a.windows, 15);
  EXPECT_DOUBLE_EQ(a.steady_from, 110.0);
  EXPECT_NEAR(a.profile.f_L[7], a.profile.y[7] / 10.0, 1e-14);
  EXPECT_EQ(a.profile.t.size(), 23U);  // the centres from the start
  o.steady_from = 430.0;
  EXPECT_THROW((void)steady_average(windows, 20.0, o), std::invalid_argument);
}

// Three species: each species' share is averaged as f_L is (f_L the largest's, exactly), the
// shares sum to 1 in every bin, and two runs are compared species by species by name.
TEST(SteadyAverage, EverySpeciesOfThreeIsAveragedAndComparedByName) {
  std::mt19937_64 rng(13);
  auto windows = synthetic_windows(50, 20.0, 0.02, rng);  // 10 blocks: SA4 applies
  for (auto& w : windows) {
    auto& p = w.profile;
    p.species_fractions.assign(3, {});
    for (std::size_t b = 0; b < p.y.size(); ++b) {
      const double large = p.large_fraction[b], medium = 0.5 * (1.0 - large);
      p.species_fractions[0].push_back(1.0 - large - medium);
      p.species_fractions[1].push_back(medium);
      p.species_fractions[2].push_back(large);
    }
  }
  SteadyAverageOptions o;
  o.steady_from = 0.0;
  const SteadyAverage a = steady_average(windows, 20.0, o);
  const ReferenceProfile& r = a.profile;
  ASSERT_EQ(r.species_f.size(), 3U);
  ASSERT_EQ(r.species_f_se.size(), 3U);
  for (std::size_t b = 0; b < r.size(); ++b) {
    EXPECT_NEAR(r.species_f[2][b], r.f_L[b], 1e-15);
    EXPECT_NEAR(r.species_f_se[2][b], r.f_L_se[b], 1e-15);
    EXPECT_NEAR(r.species_f[0][b] + r.species_f[1][b] + r.species_f[2][b], 1.0, 1e-14);
    EXPECT_NEAR(r.species_f_se[1][b], 0.5 * r.f_L_se[b], 1e-14);
  }
  // SA4's g is that of f_L for every share here (each an affine map of f_L).
  ASSERT_TRUE(a.correlation.has_value());
  ASSERT_EQ(a.correlation->species.size(), 3U);
  for (const double g : a.correlation->species) EXPECT_NEAR(g, a.correlation->f_L, 1e-9);
  // Fewer than ten blocks: no check, and a note says so.
  const SteadyAverage few = steady_average(std::span(windows).first(45), 20.0, o);
  EXPECT_FALSE(few.correlation.has_value());
  EXPECT_TRUE(std::any_of(few.notes.begin(), few.notes.end(), [](const std::string& n) {
    return n.find("not checked against longer blocks") != std::string::npos;
  }));
  ReferenceProfile named = r, other = r;
  named.species_names = {"fine", "mid", "coarse"};
  other.species_names = {"fine", "coarse", "odd"};  // mid is missing; coarse at another place
  std::swap(other.species_f[1], other.species_f[2]);
  std::swap(other.species_f_se[1], other.species_f_se[2]);
  for (auto& f : other.species_f[1]) f += 0.1;  // coarse moved by 0.1
  const ReferenceAgreement g = compare_references(named, other);
  ASSERT_EQ(g.species.size(), 2U);
  EXPECT_EQ(g.species[0].first, "fine");
  EXPECT_EQ(g.species[0].second.rms, 0.0);
  EXPECT_EQ(g.species[1].first, "coarse");
  EXPECT_NEAR(g.species[1].second.rms, 0.1, 1e-12);
}

// Three species whose largest and smallest settle apart within T = 100 while the large and the
// medium keep sorting with T = 1,000 (the medium then overshoots and falls back, as the ternary
// DEM run does): shares 1/3 + e_n(t) g(y), g odd about mid-height, so that each centre is linear
// in its e_n. The average waits for the slow pair's 98%, and a run too short for it is not
// shown steady.
std::vector<dem::CycleRecord> sorting_ternary(int count, std::mt19937_64& rng,
                                              double slow_time = 1000.0) {
  std::normal_distribution<double> n(0.0, 1e-3);
  std::vector<dem::CycleRecord> out;
  for (int k = 0; k < count; ++k) {
    dem::CycleRecord r;
    r.cycle = k;
    r.start_time = 10.0 + 20.0 * k;
    const double t = r.start_time + 10.0;
    const double outer = 0.3 * (1.0 - std::exp(-t / 100.0));  // 2 e_L + e_M: largest - smallest
    const double upper = 0.15 * (1.0 - std::exp(-t / slow_time));  // e_L - e_M: large - medium
    const double e_l = (outer + upper) / 3.0 + n(rng), e_m = (outer - 2.0 * upper) / 3.0 + n(rng);
    r.profile.species_fractions.assign(3, {});
    for (int b = 0; b < 20; ++b) {
      const double y = 0.5 * b + 0.25, g = (y - 5.0) / 5.0;
      r.profile.y.push_back(y);
      r.profile.phi.push_back(0.6);
      const double f_l = 1.0 / 3.0 + e_l * g, f_m = 1.0 / 3.0 + e_m * g;
      r.profile.species_fractions[0].push_back(1.0 - f_l - f_m);
      r.profile.species_fractions[1].push_back(f_m);
      r.profile.species_fractions[2].push_back(f_l);
      r.profile.large_fraction.push_back(f_l);
      r.profile.u.push_back(y);
      r.profile.stress_xy.push_back(0.0);
      r.profile.stress_yy.push_back(0.0);
    }
    out.push_back(std::move(r));
  }
  return out;
}

TEST(SteadyAverage, ThreeSpeciesWaitForTheSlowestPairAdjacentInSize) {
  std::mt19937_64 rng(4);
  const auto windows = sorting_ternary(250, rng);
  const SteadyAverage a = steady_average(windows, 20.0);
  EXPECT_NEAR(a.plateau.time_constant, 100.0, 10.0);
  ASSERT_EQ(a.pair_plateaus.size(), 2U);
  // Both pairs carry the slow sorting: the large and the medium from the start, the medium and
  // the small (fitted from its overshoot on, at t of about 330) as it falls back.
  double latest = 0.0;
  for (const PlateauFit& pair : a.pair_plateaus) {
    ASSERT_TRUE(pair.determined);
    EXPECT_NEAR(pair.time_constant, 1000.0, 60.0);
    latest = std::max(latest, pair.t_first + pair.time_constant * std::log(50.0));
  }
  EXPECT_GT(a.pair_plateaus[0].t_first, 200.0);
  EXPECT_LT(a.pair_plateaus[1].t_first, 30.0);
  EXPECT_TRUE(a.shown_steady);
  // The latest pair's t_1 + T ln 50, about 4,400, against about 410 for the outer one.
  EXPECT_GT(latest, 3800.0);
  EXPECT_GE(a.steady_from, latest - 20.0);
  EXPECT_LT(a.steady_from, latest + 20.0);
  EXPECT_TRUE(std::any_of(a.notes.begin(), a.notes.end(), [](const std::string& note) {
    return note.find("has made 98% of its approach") != std::string::npos;
  })) << (a.notes.empty() ? std::string() : a.notes.front());
  // 2,400 time units: the outer pair settled, the slow one 91% of the way: not steady.
  const SteadyAverage early = steady_average(std::span(windows).first(120), 20.0);
  EXPECT_GT(early.plateau.approach, 0.98);
  EXPECT_FALSE(early.shown_steady);
  const auto said = [](const SteadyAverage& x, const std::string& part) {
    return std::any_of(x.notes.begin(), x.notes.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
  };
  EXPECT_TRUE(said(early, "the species 1 and 2 by size (made")) << early.notes.back();
  EXPECT_FALSE(said(early, "has made 98% of its approach"));
  // A neighbour pair still sorting in a straight line (T far beyond the run, not determined by
  // it) keeps the run from being shown steady as well.
  std::mt19937_64 rng2(5);
  const SteadyAverage straight = steady_average(sorting_ternary(250, rng2, 1e6), 20.0);
  EXPECT_GT(straight.plateau.approach, 0.98);
  EXPECT_FALSE(straight.shown_steady);
  EXPECT_TRUE(said(straight, "not shown steady")) << straight.notes.back();
}

TEST(SteadyAverage, DiffusivityOfTheMixtureFromEachSpeciesDisplacement) {
  // u = y (gammadot 1), f_L = y / 10 (0.5 at the band's centre y = 5), D_S = 0.05 and
  // D_L = 0.1125 = 0.05 r^2 for r = 1.5: b_S = b_L = 0.05, b_mix = (0.5 D_L + 0.5 D_S) / 1.25^2.
  std::mt19937_64 rng(1);
  auto windows = synthetic_windows(20, 20.0, 0.0, rng);
  for (auto& w : windows) {
    w.msd_diffusion = 0.05;
    w.msd_tracked = 100;
    w.msd_diffusion_large = 0.1125;
    w.msd_tracked_large = 30;
    w.msd_height = 5.0;
  }
  SteadyAverageOptions o;
  o.steady_from = 0.0;
  o.size_ratio = 1.5;
  o.msd_band = 1.5;
  const SteadyAverage a = steady_average(windows, 20.0, o);
  ASSERT_TRUE(a.diffusivity.has_value());
  EXPECT_NEAR(a.diffusivity->shear_rate.mean, 1.0, 1e-12);
  EXPECT_NEAR(a.diffusivity->b_small.mean, 0.05, 1e-12);
  EXPECT_NEAR(a.diffusivity->b_large.mean, 0.05, 1e-12);
  EXPECT_NEAR(a.diffusivity->b_mix.mean, (0.5 * 0.1125 + 0.5 * 0.05) / (1.25 * 1.25), 1e-12);
  EXPECT_EQ(a.diffusivity->b_small.n, 20);
  o.size_ratio = 0.0;  // no r: no b
  EXPECT_FALSE(steady_average(windows, 20.0, o).diffusivity.has_value());
}

// SA3 for three species by hand: u = y (gammadot 1), shares 0.5, 0.3, 0.2 in every bin, sizes 1,
// 1.5, 2 with D_n = b_n d_n^2 for b_n = 0.05, 0.04, 0.02: each b back, and b_mix = sum f_n D_n /
// d_mix^2 with d_mix = 0.5 + 0.45 + 0.4 = 1.35.
TEST(SteadyAverage, DiffusivityOfAMixtureOfThreeSpecies) {
  std::mt19937_64 rng(1);
  auto windows = synthetic_windows(20, 20.0, 0.0, rng);
  const std::vector<double> d{1.0, 1.5, 2.0}, b{0.05, 0.04, 0.02}, f{0.5, 0.3, 0.2};
  std::vector<double> diffusion;
  for (std::size_t n = 0; n < 3; ++n) diffusion.push_back(b[n] * d[n] * d[n]);
  for (auto& w : windows) {
    w.profile.species_fractions.assign(3, {});
    for (std::size_t k = 0; k < w.profile.y.size(); ++k) {
      w.profile.large_fraction[k] = f[2];
      for (std::size_t n = 0; n < 3; ++n) w.profile.species_fractions[n].push_back(f[n]);
    }
    w.msd_diffusion = diffusion[0];
    w.msd_diffusion_large = diffusion[2];
    w.msd_tracked = 100;
    w.msd_tracked_large = 20;
    w.msd_diffusion_species = diffusion;
    w.msd_tracked_species = {100, 40, 20};
    w.msd_height = 5.0;
  }
  SteadyAverageOptions o;
  o.steady_from = 0.0;
  o.diameters = d;
  const SteadyAverage a = steady_average(windows, 20.0, o);
  ASSERT_TRUE(a.diffusivity.has_value());
  ASSERT_EQ(a.diffusivity->b_species.size(), 3U);
  for (std::size_t n = 0; n < 3; ++n) EXPECT_NEAR(a.diffusivity->b_species[n].mean, b[n], 1e-12);
  EXPECT_NEAR(a.diffusivity->b_small.mean, 0.05, 1e-12);
  EXPECT_NEAR(a.diffusivity->b_large.mean, 0.02, 1e-12);
  const double flux = 0.5 * diffusion[0] + 0.3 * diffusion[1] + 0.2 * diffusion[2];
  EXPECT_NEAR(a.diffusivity->b_mix.mean, flux / (1.35 * 1.35), 1e-12);
  EXPECT_EQ(a.diffusivity->b_mix.n, 20);
  // Records without every species' displacement give no b.
  for (auto& w : windows) w.msd_diffusion_species.clear();
  EXPECT_FALSE(steady_average(windows, 20.0, o).diffusivity.has_value());
}

TEST(PlateauFit, RecoversAKnownApproachAndItsIntervalsCoverIt) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 0.03);
  const int trials = 100;
  int s_in = 0, t_in = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> t, s;
    for (int k = 0; k < 250; ++k) {
      t.push_back(20.0 + 20.0 * k);
      s.push_back(4.0 - 4.2 * std::exp(-(t.back() - 20.0) / 900.0) + n(rng));
    }
    const PlateauFit f = fit_plateau(t, s);
    ASSERT_TRUE(f.converged);
    const double q = t_quantile_975(247);
    s_in += std::abs(f.s_inf - 4.0) <= q * f.s_inf_se ? 1 : 0;
    t_in += std::abs(f.time_constant - 900.0) <= q * f.time_constant_se ? 1 : 0;
    EXPECT_NEAR(f.approach, 1.0 - std::exp(-4980.0 / f.time_constant), 1e-12);
    EXPECT_LT(f.s_inf_se, 0.01);
    if (trial == 0) {
      std::printf("plateau: s_inf %.4f +- %.4f, T %.1f +- %.1f, approach %.4f\n", f.s_inf,
                  f.s_inf_se, f.time_constant, f.time_constant_se, f.approach);
    }
  }
  std::printf("plateau: 95%% intervals cover s_inf in %d and T in %d of %d trials\n", s_in, t_in,
              trials);
  // At a true coverage of 0.95, 100 trials give 89 or fewer with probability 1.1%.
  EXPECT_GE(s_in, 90);
  EXPECT_GE(t_in, 90);
}

// The separation of successive windows is correlated in a DEM run: with AR(1) noise of
// correlation time 9 windows (rho = 0.8) the least-squares errors alone cover the truth about
// half the time; scaled by the residuals' tau (SA5) about 83%: the fit absorbs part of the slow
// noise, so the residuals' tau comes out near 6, short of 9 (docs/theory.md, SA5).
TEST(PlateauFit, CorrelatedNoiseWidensItsIntervalsByTheResidualsCorrelationTime) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> n(0.0, 1.0);
  const double rho = 0.8;
  const int trials = 200;
  int raw = 0, corrected = 0;
  double tau_sum = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> t, s;
    double e = n(rng);
    for (int k = 0; k < 400; ++k) {
      e = rho * e + std::sqrt(1.0 - rho * rho) * n(rng);
      t.push_back(20.0 + 20.0 * k);
      s.push_back(4.0 - 4.2 * std::exp(-(t.back() - 20.0) / 900.0) + 0.03 * e);
    }
    const PlateauFit f = fit_plateau(t, s);
    ASSERT_TRUE(f.converged);
    const double g = std::max(1.0, f.residual_tau);
    tau_sum += f.residual_tau;
    const double d = std::abs(f.s_inf - 4.0);
    raw += d <= 1.96 * f.s_inf_se / std::sqrt(g) ? 1 : 0;
    corrected += d <= 1.96 * f.s_inf_se ? 1 : 0;
  }
  std::printf(
      "plateau, correlated noise: s_inf covered in %d (least squares) and %d (SA5) of %d "
      "trials; mean tau %.2f (true 9)\n",
      raw, corrected, trials, tau_sum / trials);
  // Binomial sd of the counts about 5-7: each bound is two or more of them from what it holds.
  EXPECT_GE(corrected, 155);
  EXPECT_LT(raw, 110);
  EXPECT_GE(corrected - raw, 50);
  EXPECT_GT(tau_sum / trials, 4.5);
  EXPECT_LT(tau_sum / trials, 9.5);
}

TEST(PlateauFit, CorrelationTimeOfIndependentAndOfAR1Series) {
  std::mt19937_64 rng(29);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> iid(20000), ar(20000);
  double e = 0.0;
  for (std::size_t i = 0; i < iid.size(); ++i) {
    iid[i] = n(rng);
    e = 0.5 * e + std::sqrt(0.75) * n(rng);
    ar[i] = e;
  }
  EXPECT_NEAR(integrated_correlation_time(iid), 1.0, 0.1);
  // (1 + rho) / (1 - rho); the estimate's sd at 20,000 points is about 0.17.
  EXPECT_NEAR(integrated_correlation_time(ar), 3.0, 0.45);
  EXPECT_DOUBLE_EQ(integrated_correlation_time(std::vector<double>(50, 2.0)), 1.0);
}

TEST(ProfileComparison, MetricsAreThoseComputedByHand) {
  Prediction p;
  p.y = {0.0, 10.0};
  p.f_L = {0.0, 1.0};  // f = y / 10
  p.u = {0.0, 5.0};    // u = y / 2
  p.height = 10.0;
  ReferenceProfile r;
  r.source = "hand";
  r.y = {1.0, 5.0, 9.0, 10.5};
  r.f_L = {0.2, 0.5, 0.8, 1.0};  // differences -0.1, 0, +0.1 inside the layer
  r.f_L_se = {0.05, 0.05, 0.1, 0.1};
  r.u = {0.5, 2.0, 4.5, 5.0};  // differences 0, 0.5, 0
  const ProfileComparison c = compare_profiles(p, r);
  ASSERT_EQ(c.bins.size(), 3U);
  EXPECT_EQ(c.skipped, 1);  // y = 10.5 lies above the layer
  EXPECT_NEAR(c.f_L.rms, std::sqrt(0.02 / 3.0), 1e-14);
  EXPECT_NEAR(c.f_L.max_abs, 0.1, 1e-14);
  ASSERT_TRUE(c.f_L.chi2_per_point.has_value());
  EXPECT_NEAR(*c.f_L.chi2_per_point, (4.0 + 0.0 + 1.0) / 3.0, 1e-12);
  ASSERT_TRUE(c.u.has_value());
  EXPECT_NEAR(c.u->rms, std::sqrt(0.25 / 3.0), 1e-14);
  EXPECT_FALSE(c.u->chi2_per_point.has_value());  // no u_se
  EXPECT_NEAR(c.f_L_above_base.rms, std::sqrt(0.02 / 3.0), 1e-14);
  ComparisonOptions o;
  o.y_min = 4.0;
  const ProfileComparison upper = compare_profiles(p, r, o);
  EXPECT_EQ(upper.bins.size(), 2U);
  EXPECT_NEAR(upper.f_L.rms, std::sqrt(0.01 / 2.0), 1e-14);
  o.y_min = 9.5;  // no bin left in [9.5, 10]
  EXPECT_THROW((void)compare_profiles(p, r, o), ConfigError);
  o.y_min.reset();
  o.y_max = 12.0;  // above the layer
  EXPECT_THROW((void)compare_profiles(p, r, o), ConfigError);
}

// Three species: each one both sides name is compared in every bin (the reference's species in
// another order than the prediction's, one name on each side only), and the files carry every
// species' four columns, read back here by name, and its overlay.
TEST(ProfileComparison, EachSpeciesIsComparedBinByBinAndWrittenByName) {
  Prediction p;
  p.y = {0.0, 10.0};
  p.f_L = {0.0, 0.6};
  p.height = 10.0;
  p.species = {{"fine", {0.8, 0.1}}, {"mid", {0.2, 0.3}}, {"coarse", {0.0, 0.6}}};
  ReferenceProfile r;
  r.source = "hand";
  r.y = {2.0, 5.0, 12.0};  // the last above the layer
  r.f_L = {0.1, 0.3, 0.6};
  r.species_names = {"coarse", "other", "fine"};
  r.species_f = {{0.1, 0.3, 0.6}, {0.0, 0.0, 0.0}, {0.7, 0.5, 0.1}};
  r.species_f_se = {{0.01, 0.02, 0.01}, {0.0, 0.0, 0.0}, {0.05, 0.05, 0.05}};
  const ProfileComparison c = compare_profiles(p, r);
  ASSERT_EQ(c.bins.size(), 2U);
  ASSERT_EQ(c.species.size(), 2U);  // in the prediction's order
  const ComparedSpecies& fine = c.species[0];
  const ComparedSpecies& coarse = c.species[1];
  EXPECT_EQ(fine.name, "fine");
  EXPECT_EQ(coarse.name, "coarse");
  // fine: prediction 0.8 - 0.07 y = 0.66, 0.45 against 0.7, 0.5; coarse: 0.06 y = 0.12, 0.3.
  EXPECT_NEAR(fine.prediction[0], 0.66, 1e-14);
  EXPECT_NEAR(fine.difference(1), -0.05, 1e-14);
  EXPECT_DOUBLE_EQ(fine.se[1], 0.05);
  EXPECT_NEAR(fine.stats.rms, std::sqrt((0.04 * 0.04 + 0.05 * 0.05) / 2.0), 1e-14);
  ASSERT_TRUE(fine.stats.chi2_per_point.has_value());
  EXPECT_NEAR(*fine.stats.chi2_per_point, (0.64 + 1.0) / 2.0, 1e-12);
  EXPECT_NEAR(coarse.difference(0), 0.02, 1e-14);
  EXPECT_NEAR(coarse.difference(1), 0.0, 1e-14);
  EXPECT_EQ(c.unmatched_species, (std::vector<std::string>{"mid", "other"}));

  // comparison.csv: the binary view's eleven columns, then f_<name>_ref, _se, _pred, _diff.
  const std::string csv = comparison_csv(c);
  std::vector<std::string> lines;
  for (std::size_t at = 0, next; (next = csv.find('\n', at)) != std::string::npos; at = next + 1)
    if (csv[at] != '#') lines.push_back(csv.substr(at, next - at));
  ASSERT_EQ(lines.size(), 3U);  // header and two bins
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::size_t at = 0;
    for (std::size_t next; (next = line.find(',', at)) != std::string::npos; at = next + 1)
      out.push_back(line.substr(at, next - at));
    out.push_back(line.substr(at));
    return out;
  };
  const std::vector<std::string> header = cells(lines[0]);
  ASSERT_EQ(header.size(), 11U + 8U);
  EXPECT_EQ(header[11], "f_fine_ref");
  EXPECT_EQ(header[18], "f_coarse_diff");
  const std::vector<std::string> second = cells(lines[2]);
  EXPECT_NEAR(std::stod(second[11]), 0.5, 1e-12);   // f_fine_ref at y = 5
  EXPECT_NEAR(std::stod(second[13]), 0.45, 1e-12);  // f_fine_pred
  EXPECT_NEAR(std::stod(second[15]), 0.3, 1e-12);   // f_coarse_ref
  EXPECT_NEAR(std::stod(second[16]), 0.02, 1e-12);  // f_coarse_se
  EXPECT_NEAR(std::stod(second[12]), 0.05, 1e-12);  // f_fine_se
  // prediction.csv: one f_<name> per predicted species after the seven of the binary view.
  const std::string pred = prediction_csv(p);
  EXPECT_NE(pred.find("y,f_L,u,f_L_low,f_L_high,u_low,u_high,f_fine,f_mid,f_coarse\n"),
            std::string::npos)
      << pred;
  // The overlay draws each compared species from those columns: coarse is the prediction's
  // third species (column 10) and the comparison's second (columns 16-19).
  const std::string plot = comparison_plot_script("t", c, p, false);
  EXPECT_NE(plot.find("set output 'f_species.png'"), std::string::npos);
  EXPECT_NE(plot.find("'prediction.csv' using 10:1 with lines"), std::string::npos) << plot;
  EXPECT_NE(plot.find("'comparison.csv' using 16:1:(column(17)"), std::string::npos) << plot;
  EXPECT_EQ(plot.find("using 9:1"), std::string::npos) << plot;  // mid: not in the reference
}

// Three species in time: each pair adjacent in size (the reference's order, smallest first) on
// its own separation at the reference's times within the prediction's; a pair whose species the
// prediction lacks is left out.
TEST(ProfileComparison, EachPairAdjacentInSizeIsComparedInTime) {
  Prediction p;
  p.y = {0.0, 10.0};
  p.f_L = {0.0, 0.6};
  p.height = 10.0;
  p.t = {0.0, 100.0};
  p.separation = {0.0, 4.0};
  p.centres = {{"coarse", {5.0, 8.0}}, {"fine", {5.0, 3.0}}, {"mid", {5.0, 5.0}}};
  ReferenceProfile r;
  r.source = "hand";
  r.y = {5.0};
  r.f_L = {0.3};
  r.species_names = {"fine", "mid", "coarse"};
  r.species_f = {{0.4}, {0.3}, {0.3}};
  r.t = {10.0, 50.0, 90.0, 95.0, 150.0};  // the last after the prediction's end
  r.centre_small = {5.0, 4.0, 3.0, 3.0, 3.0};
  r.centre_large = {5.0, 7.0, 8.0, 8.0, 8.0};
  r.species_centre = {r.centre_small, {5.0, 5.5, 5.5, 5.5, 5.5}, r.centre_large};
  const ProfileComparison c = compare_profiles(p, r);
  ASSERT_EQ(c.t.size(), 4U);
  ASSERT_EQ(c.pair_separations.size(), 2U);
  const ComparedSeparation& low = c.pair_separations[0];
  const ComparedSeparation& high = c.pair_separations[1];
  ASSERT_EQ(low.s_ref.size(), 4U);
  ASSERT_EQ(high.s_pred.size(), 4U);
  EXPECT_FALSE(low.overshoots);  // too short a series to tell
  EXPECT_EQ(low.lower, "fine");
  EXPECT_EQ(low.upper, "mid");
  EXPECT_EQ(high.upper, "coarse");
  // mid - fine: prediction 2 t / 100 at t = 10, 50, 90, 95 against 0, 1.5, 2.5, 2.5.
  const double d_low[] = {0.2, -0.5, -0.7, -0.6};
  // coarse - mid: prediction 3 t / 100 against 0, 1.5, 2.5, 2.5.
  const double d_high[] = {0.3, 0.0, 0.2, 0.35};
  double s_low = 0.0, s_high = 0.0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(low.s_pred[k] - low.s_ref[k], d_low[k], 1e-12) << k;
    EXPECT_NEAR(high.s_pred[k] - high.s_ref[k], d_high[k], 1e-12) << k;
    s_low += d_low[k] * d_low[k];
    s_high += d_high[k] * d_high[k];
  }
  EXPECT_NEAR(low.rms, std::sqrt(s_low / 4.0), 1e-12);
  EXPECT_NEAR(high.rms, std::sqrt(s_high / 4.0), 1e-12);
  EXPECT_TRUE(low.fit_ref.has_value() && low.fit_pred.has_value());
  // Without the prediction's mid, neither pair has both of its species.
  Prediction no_mid = p;
  no_mid.centres.pop_back();
  EXPECT_TRUE(compare_profiles(no_mid, r).pair_separations.empty());
  // separation.csv carries each pair's two columns after the three of y_L - y_S.
  const std::string csv = separation_csv(c);
  EXPECT_NE(csv.find("t,s_ref,s_pred,s_mid_fine_ref,s_mid_fine_pred,s_coarse_mid_ref,"
                     "s_coarse_mid_pred\n"),
            std::string::npos)
      << csv;
}

// Two separations that approach their plateaus with T = 500 (prediction) and 1,000 (reference):
// the fits of SA1 over the reference's times find each, and their ratio 0.5.
TEST(ProfileComparison, SeparationsInTimeHaveTheirApproachesFittedAndCompared) {
  Prediction p;
  p.y = {0.0, 10.0};
  p.f_L = {0.0, 1.0};
  p.height = 10.0;
  for (int k = 0; k <= 400; ++k) {
    p.t.push_back(10.0 * k);
    p.separation.push_back(9.0 - 8.0 * std::exp(-p.t.back() / 500.0));
  }
  ReferenceProfile r;
  r.y = {5.0};
  r.f_L = {0.5};
  for (int k = 1; k <= 150; ++k) {
    const double t = 20.0 * k;
    r.t.push_back(t);
    r.centre_large.push_back(10.0 + 0.5 * (10.0 - 9.0 * std::exp(-t / 1000.0)));
    r.centre_small.push_back(10.0 - 0.5 * (10.0 - 9.0 * std::exp(-t / 1000.0)));
  }
  const ProfileComparison c = compare_profiles(p, r);
  ASSERT_TRUE(c.separation_fit_ref.has_value());
  ASSERT_TRUE(c.separation_fit_pred.has_value());
  EXPECT_EQ(c.t.size(), 150U);
  EXPECT_TRUE(c.separation_fit_ref->determined && c.separation_fit_pred->determined);
  EXPECT_NEAR(c.separation_fit_ref->time_constant, 1000.0, 1e-3);
  EXPECT_NEAR(c.separation_fit_ref->s_inf, 10.0, 1e-6);
  // Linear interpolation of the prediction between its 10-unit steps: T to 1e-3 relative.
  EXPECT_NEAR(c.separation_fit_pred->time_constant, 500.0, 0.5);
  EXPECT_NEAR(c.separation_fit_pred->s_inf, 9.0, 1e-3);
  EXPECT_NEAR(c.separation_fit_pred->time_constant / c.separation_fit_ref->time_constant, 0.5,
              1e-3);
  // A prediction that does not segregate leaves its T undetermined: no ratio is claimed.
  Prediction flat = p;
  for (auto& v : flat.separation) v = 1.0;
  const ProfileComparison none = compare_profiles(flat, r);
  ASSERT_TRUE(none.separation_fit_pred.has_value());
  EXPECT_FALSE(none.separation_fit_pred->determined);
  EXPECT_TRUE(none.separation_fit_ref->determined);
  // Fewer than four common times: no fit.
  r.t.resize(3);
  r.centre_large.resize(3);
  r.centre_small.resize(3);
  EXPECT_FALSE(compare_profiles(p, r).separation_fit_ref.has_value());
}

TEST(ProfileComparison, BandShareCountsReferenceBinsInsideTheBand) {
  Prediction p;
  p.y = {0.0, 10.0};
  p.f_L = {0.5, 0.5};
  p.f_L_low = {0.4, 0.4};
  p.f_L_high = {0.6, 0.6};
  p.height = 10.0;
  ReferenceProfile r;
  r.y = {1.0, 2.0, 3.0, 4.0};
  r.f_L = {0.45, 0.59, 0.65, 0.3};
  r.f_L_se = {0.01, 0.01, 0.01, 0.01};  // 0.65 is 0.05 above, more than 1.96 se: outside
  const ProfileComparison c = compare_profiles(p, r);
  ASSERT_TRUE(c.f_in_band_share.has_value());
  EXPECT_DOUBLE_EQ(*c.f_in_band_share, 0.5);
}

std::string fig2a_text(double k, double b) {
  return "mixture: {size_ratio: 1.5, large_fraction: 0.5}\n"
         "flow: {inclination_deg: 25, height: 25}\n"
         "segregation: {model: force_based, neutral_mass: 4.85, alpha: quadratic, k: " +
         std::to_string(k) +
         ", drag_coefficient: 3}\n"
         "diffusion: {model: shear_scaled, b: " +
         std::to_string(b) +
         "}\n"
         "rheology: {model: mu_I, mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, "
         "phi_slope: 0.31}\n"
         "solver: {method: closed_form, points: 201}\n";
}

TEST(SolveCase, ANonFiniteSolutionIsASolverErrorEvenForACaseBuiltInCode) {
  // The loader refuses h = 1e300; a Case made in code never meets the loader, and its solution
  // overflows (P ~ h): solve_case reports it instead of returning inf.
  Case c = load_case_text(fig2a_text(1.5, 0.042), "<test>").value;
  c.flow.height = 1e300;
  try {
    (void)solve_case(c);
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("outside what the numbers can represent"),
              std::string::npos)
        << e.what();
  }
}

TEST(CaseParameters, ReadAndSetByDottedKey) {
  Case c = load_case_text(fig2a_text(1.5, 0.042), "<test>").value;
  EXPECT_DOUBLE_EQ(case_parameter(c, "segregation.k"), 1.5);
  set_case_parameter(c, "diffusion.b", 0.05);
  EXPECT_DOUBLE_EQ(c.diffusion.parameters.real("b"), 0.05);
  set_case_parameter(c, "flow.height", 20.0);
  EXPECT_DOUBLE_EQ(c.flow.height, 20.0);
  try {
    (void)case_parameter(c, "segregation.kk");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segregation.k,"), std::string::npos) << e.what();
  }
}

// Synthetic DEM: the closed form at (k, b) = (0.8, 0.06) on 0.5 d_S bins, noise sd 0.02.
ReferenceProfile noisy_reference(const Case& truth, std::mt19937_64& rng) {
  const SolverResult r = solve_case(truth);
  std::normal_distribution<double> n(0.0, 0.02);
  ReferenceProfile ref;
  ref.source = "synthetic";
  for (double y = 0.25; y < 25.0; y += 0.5) {
    ref.y.push_back(y);
    ref.f_L.push_back(interpolate(r.profile.y, r.profile.f_L, y) + n(rng));
    ref.f_L_se.push_back(0.02);
  }
  return ref;
}

TEST(ProfileFit, RecoversKnownParametersAndItsIntervalsCoverThem) {
  const Case truth = load_case_text(fig2a_text(0.8, 0.06), "<truth>").value;
  const Case start = load_case_text(fig2a_text(1.5, 0.042), "<start>").value;
  std::mt19937_64 rng(5);
  FitOptions o;
  o.free = {"segregation.k", "diffusion.b"};
  const int trials = 40;
  int k_in = 0, b_in = 0;
  std::vector<double> ks, bs, reported;
  for (int t = 0; t < trials; ++t) {
    const ReferenceProfile ref = noisy_reference(truth, rng);
    const ProfileFit f = fit_case(start, ref, o);
    ASSERT_TRUE(f.converged) << f.status;
    ASSERT_EQ(f.parameters.size(), 2U);
    ASSERT_EQ(f.correlation.size(), 2U);
    EXPECT_EQ(f.correlation[0][0], 1.0);
    EXPECT_EQ(f.correlation[1][1], 1.0);
    EXPECT_EQ(f.correlation[0][1], f.correlation[1][0]);
    ks.push_back(f.parameters[0].value);
    bs.push_back(f.parameters[1].value);
    reported.push_back(f.correlation[0][1]);
    k_in += f.parameters[0].ci_low <= 0.8 && 0.8 <= f.parameters[0].ci_high ? 1 : 0;
    b_in += f.parameters[1].ci_low <= 0.06 && 0.06 <= f.parameters[1].ci_high ? 1 : 0;
    EXPECT_LT(f.after.f_L.rms, 0.03);
    EXPECT_LT(f.after.f_L.rms, f.before.f_L.rms);
    if (t == 0) {
      std::printf("fit: k = %.4f [%.4f, %.4f], b = %.5f [%.5f, %.5f], rms %.4f -> %.4f\n",
                  f.parameters[0].value, f.parameters[0].ci_low, f.parameters[0].ci_high,
                  f.parameters[1].value, f.parameters[1].ci_low, f.parameters[1].ci_high,
                  f.before.f_L.rms, f.after.f_L.rms);
      ASSERT_TRUE(f.A && f.A_low && f.A_high);
      EXPECT_LT(*f.A_low, *f.A);
      EXPECT_GT(*f.A_high, *f.A);
    }
  }
  // The reported correlation of k and b is that of the estimates over the trials: the sample
  // correlation of 40 pairs has a standard error of about (1 - r^2) / sqrt(40).
  const auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (const double x : v) m += x;
    return m / static_cast<double>(v.size());
  };
  const double mk = mean(ks), mb = mean(bs), r_reported = mean(reported);
  double skb = 0.0, skk = 0.0, sbb = 0.0;
  for (int t = 0; t < trials; ++t) {
    skb += (ks[t] - mk) * (bs[t] - mb);
    skk += (ks[t] - mk) * (ks[t] - mk);
    sbb += (bs[t] - mb) * (bs[t] - mb);
  }
  const double r_sample = skb / std::sqrt(skk * sbb);
  std::printf("fit: correlation of k and b reported %.3f, over the trials %.3f\n", r_reported,
              r_sample);
  EXPECT_NEAR(r_sample, r_reported, 3.0 * (1.0 - r_reported * r_reported) / std::sqrt(40.0));
  std::printf("fit: 95%% intervals cover k in %d and b in %d of %d trials\n", k_in, b_in, trials);
  // At a true coverage of 0.95, 40 trials give 34 or fewer with probability 1.4%.
  EXPECT_GE(k_in, 35);
  EXPECT_GE(b_in, 35);
}

// Three species: the pairs' parameters by their keys, fitted on every species' share. A
// synthetic reference from the truth's own profile on 0.5 d_S bins gives the truth back; with
// noise (sd 0.01 in each share, which then sum to 1 only on average) the truth lies inside the
// 95% intervals.
std::string ternary_text(double m_large_small, double m_large_medium) {
  return segrheo::testing::ternary_case_text(m_large_small, m_large_medium);
}

ReferenceProfile ternary_reference(const Case& truth, double noise, std::mt19937_64& rng) {
  const SolverResult r = solve_case(truth);
  std::normal_distribution<double> n(0.0, noise);
  ReferenceProfile ref;
  ref.source = "synthetic ternary";
  ref.species_names = {"small", "medium", "large"};
  ref.species_f.assign(3, {});
  ref.species_f_se.assign(3, {});
  for (double y = 0.25; y < 25.0; y += 0.5) {
    ref.y.push_back(y);
    for (std::size_t s = 0; s < 3; ++s) {
      ref.species_f[s].push_back(interpolate(r.profile.y, r.profile.species[s].values, y) +
                                 (noise > 0.0 ? n(rng) : 0.0));
      ref.species_f_se[s].push_back(noise > 0.0 ? noise : 0.01);
    }
    ref.f_L.push_back(ref.species_f[2].back());
    ref.f_L_se.push_back(ref.species_f_se[2].back());
  }
  return ref;
}

TEST(ProfileFit, ThreeSpeciesFitThePairsOnEverySpeciesShare) {
  const Case truth = load_case_text(ternary_text(11.5, 3.0), "<truth>").value;
  const Case start = load_case_text(ternary_text(10.88, 2.876), "<start>").value;
  EXPECT_DOUBLE_EQ(case_parameter(start, "segregation.pairs[1].neutral_mass"), 10.88);
  EXPECT_DOUBLE_EQ(case_parameter(start, "segregation.pairs[1].drag_coefficient"), 2.765);
  EXPECT_THROW((void)case_parameter(start, "segregation.pairs[0].drag_coefficient"),
               std::invalid_argument);  // the pair takes the section's c
  EXPECT_THROW((void)case_parameter(start, "segregation.pairs[3].k"), std::invalid_argument);
  Case negative = start;  // a fit's trial below zero is refused, not read as the section's c
  set_case_parameter(negative, "segregation.pairs[1].drag_coefficient", -1.0);
  EXPECT_THROW(check_case_parameters(negative), std::invalid_argument);
  FitOptions o;
  o.free = {"segregation.pairs[1].neutral_mass", "segregation.pairs[2].neutral_mass"};
  std::mt19937_64 rng(3);
  const ProfileFit exact = fit_case(start, ternary_reference(truth, 0.0, rng), o);
  ASSERT_TRUE(exact.converged) << exact.status;
  EXPECT_NEAR(exact.parameters[0].value, 11.5, 1e-4);
  EXPECT_NEAR(exact.parameters[1].value, 3.0, 1e-4);
  EXPECT_NE(
      std::find_if(exact.notes.begin(), exact.notes.end(),
                   [](const std::string& n) { return n.find("2 of the 3 species") != n.npos; }),
      exact.notes.end());
  const ProfileFit noisy = fit_case(start, ternary_reference(truth, 0.01, rng), o);
  ASSERT_TRUE(noisy.converged) << noisy.status;
  for (std::size_t k = 0; k < 2; ++k) {
    const double t = k == 0 ? 11.5 : 3.0;
    EXPECT_LE(noisy.parameters[k].ci_low, t) << k;
    EXPECT_GE(noisy.parameters[k].ci_high, t) << k;
    EXPECT_LT(noisy.parameters[k].ci_high - noisy.parameters[k].ci_low, 0.2 * t) << k;
  }
  std::printf(
      "ternary fit: m_N(large, small) %.4f [%.4f, %.4f], m_N(large, medium) %.4f "
      "[%.4f, %.4f]\n",
      noisy.parameters[0].value, noisy.parameters[0].ci_low, noisy.parameters[0].ci_high,
      noisy.parameters[1].value, noisy.parameters[1].ci_low, noisy.parameters[1].ci_high);
}

TEST(ProfileFit, SaysWhenParametersAreNotSeparatelyDetermined) {
  const Case truth = load_case_text(fig2a_text(0.8, 0.06), "<truth>").value;
  const Case start = load_case_text(fig2a_text(1.5, 0.042), "<start>").value;
  std::mt19937_64 rng(9);
  FitOptions o;
  // b and c enter the steady f_L only as their product (A of Eq. 7).
  o.free = {"diffusion.b", "segregation.drag_coefficient"};
  const ProfileFit f = fit_case(start, noisy_reference(truth, rng), o);
  bool said = false;
  bool why = false;
  for (const auto& n : f.notes) {
    said = said || n.find("not separately determined") != n.npos;
    why = why || n.find("only through A") != n.npos;
  }
  EXPECT_TRUE(said);
  EXPECT_TRUE(why);
  for (const auto& p : f.parameters) EXPECT_FALSE(p.determined) << p.key;
  ASSERT_EQ(f.correlation.size(), 2U);
  EXPECT_TRUE(std::isnan(f.correlation[0][1])) << f.correlation[0][1];
  EXPECT_TRUE(std::isnan(f.correlation[1][1])) << f.correlation[1][1];
  ASSERT_TRUE(f.A.has_value());
  // A, their combination, keeps an interval.
  ASSERT_TRUE(f.A_low && f.A_high);
  EXPECT_LT(*f.A_low, *f.A);
  EXPECT_GT(*f.A_high, *f.A);
  // With k free as well, k is determined and b, c still are not.
  o.free = {"segregation.k", "diffusion.b", "segregation.drag_coefficient"};
  const ProfileFit three = fit_case(start, noisy_reference(truth, rng), o);
  EXPECT_TRUE(three.parameters[0].determined);
  EXPECT_TRUE(std::isfinite(three.parameters[0].ci_low));
  EXPECT_NEAR(three.parameters[0].value, 0.8, 4.0 * three.parameters[0].se);
  EXPECT_FALSE(three.parameters[1].determined);
  EXPECT_FALSE(three.parameters[2].determined);
  EXPECT_TRUE(std::isnan(three.correlation[0][1]));
  EXPECT_EQ(three.correlation[0][0], 1.0);
  EXPECT_LT(f.after.f_L.rms, 0.06);  // the misfit of k = 1.5 against 0.8, not of A
}

// Two references of one scene: a synthetic run's bins (logistic f_L, linear u) with standard
// errors, and noisy copies of it.
ReferenceProfile synthetic_run(std::mt19937& rng, double noise, double f_t = 0.5) {
  ReferenceProfile r;
  r.source = "synthetic";
  r.size_ratio = 1.5;
  r.large_fraction = f_t;
  r.inclination_deg = 25.0;
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const double y = 0.25 + 0.5 * i;
    const double f_se = 0.01 + 0.01 * (i % 3), u_se = 0.05;
    r.y.push_back(y);
    r.f_L.push_back(1.0 / (1.0 + std::exp(-(y - 12.5) / 3.0)) + noise * f_se * unit(rng));
    r.f_L_se.push_back(f_se);
    r.u.push_back(0.4 * y + noise * u_se * unit(rng));
    r.u_se.push_back(u_se);
  }
  return r;
}

TEST(ReferenceAgreement, IdenticalRunsAgreeExactly) {
  std::mt19937 rng(3);
  const ReferenceProfile a = synthetic_run(rng, 1.0);
  const ReferenceAgreement r = compare_references(a, a);
  EXPECT_EQ(r.bins.size(), 50u);
  EXPECT_EQ(r.f_L.rms, 0.0);
  EXPECT_EQ(*r.f_L.chi2_per_point, 0.0);
  EXPECT_EQ(*r.f_L.within_95, 1.0);
  ASSERT_TRUE(r.u);
  EXPECT_EQ(r.u->max_abs, 0.0);
  EXPECT_EQ(r.unmatched, 0);
}

// Independent runs of the same truth: (b - a) / sqrt(se_a^2 + se_b^2) is standard normal, so
// over many pairs the share within 1.96 is 0.95 and chi2 per point 1 (RA1's coverage).
TEST(ReferenceAgreement, IndependentRunsOfOneTruthAgreeWithinTheirErrorBars95PercentOfTheTime) {
  std::mt19937 rng(11);
  double within = 0.0, chi2 = 0.0, u_within = 0.0;
  const int pairs = 400;
  for (int k = 0; k < pairs; ++k) {
    const ReferenceAgreement r =
        compare_references(synthetic_run(rng, 1.0), synthetic_run(rng, 1.0));
    within += *r.f_L.within_95;
    chi2 += *r.f_L.chi2_per_point;
    u_within += *r.u->within_95;
  }
  // 20,000 bins: the share's standard error is 0.0015.
  EXPECT_NEAR(within / pairs, 0.95, 0.006);
  EXPECT_NEAR(u_within / pairs, 0.95, 0.006);
  EXPECT_NEAR(chi2 / pairs, 1.0, 0.03);
  // A real difference (b shifted by three combined errors) is seen.
  ReferenceProfile a = synthetic_run(rng, 0.0), b = a;
  for (std::size_t i = 0; i < b.size(); ++i) b.f_L[i] += 3.0 * std::sqrt(2.0) * b.f_L_se[i];
  const ReferenceAgreement shifted = compare_references(a, b);
  EXPECT_EQ(*shifted.f_L.within_95, 0.0);
  EXPECT_NEAR(*shifted.f_L.chi2_per_point, 9.0, 1e-9);
}

TEST(ReferenceAgreement, BinsRangeAndSceneAreChecked) {
  std::mt19937 rng(5);
  ReferenceProfile a = synthetic_run(rng, 1.0), b = synthetic_run(rng, 1.0);
  // b's top ten bins are missing and one bin sits elsewhere: those have no partner.
  b.y.resize(40);
  b.f_L.resize(40);
  b.f_L_se.resize(40);
  b.u.resize(40);
  b.u_se.resize(40);
  b.y[3] += 0.1;
  ReferenceAgreement r = compare_references(a, b);
  EXPECT_EQ(r.unmatched, 10 + 2);  // a's ten top bins, and bin 3 of each
  EXPECT_EQ(r.bins.size(), 39u);
  EXPECT_FALSE(r.notes.empty());
  // The lower surface bounds the default range.
  a.surface_height = 30.0;
  b.surface_height = 10.1;
  r = compare_references(a, b);
  EXPECT_LE(r.bins.back().y, 10.1);
  EXPECT_DOUBLE_EQ(r.y_max, 10.1);
  // Another f_T, or no common bin: errors that name the second reference.
  ReferenceProfile other = synthetic_run(rng, 1.0, 0.2);
  other.source = "the other run";
  try {
    (void)compare_references(a, other);
    ADD_FAILURE() << "another scene was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the other run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("f_T"), std::string::npos) << e.what();
  }
  ReferenceProfile shifted = synthetic_run(rng, 1.0);
  for (double& y : shifted.y) y += 0.2;
  EXPECT_THROW((void)compare_references(a, shifted), ConfigError);
}

// RE1-RE3 on three runs of two bins, by hand: bin 1 has f = 0.1, 0.2, 0.3 (m = 0.2, v = 0.01)
// with se 0.01 (w = 1e-4); bin 2 has 0.5, 0.5, 0.8 (m = 0.6, v = 0.03) with se 0.02 (w = 4e-4):
// kappa^2 = 0.04 / 5e-4 = 80.
TEST(RunEnsemble, MeanScatterAndKappaAreThoseComputedByHand) {
  std::vector<ReferenceProfile> runs(3);
  const double f[3][2] = {{0.1, 0.5}, {0.2, 0.5}, {0.3, 0.8}};
  for (int i = 0; i < 3; ++i) {
    runs[i].source = "run " + std::to_string(i + 1);
    runs[i].large_fraction = 0.5;
    runs[i].y = {0.25, 0.75};
    runs[i].f_L = {f[i][0], f[i][1]};
    runs[i].f_L_se = {0.01, 0.02};
  }
  // A bin only the first run has is left out, and said so.
  runs[0].y.push_back(1.25);
  runs[0].f_L.push_back(0.9);
  runs[0].f_L_se.push_back(0.01);
  const RunEnsemble e = combine_runs(runs);
  const ReferenceProfile& p = e.profile;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.runs, 3);
  EXPECT_NEAR(p.f_L[0], 0.2, 1e-15);
  EXPECT_NEAR(p.f_L[1], 0.6, 1e-15);
  EXPECT_TRUE(e.f_L.pooled);
  EXPECT_NEAR(e.f_L.ratio, 80.0, 1e-9);
  EXPECT_NEAR(e.f_L.kappa2, 80.0, 1e-9);
  EXPECT_NEAR(p.f_L_scatter, std::sqrt(80.0), 1e-9);
  EXPECT_NEAR(p.f_L_se[0], std::sqrt(80.0 * 1e-4 / 3.0), 1e-12);
  EXPECT_NEAR(p.f_L_se[1], std::sqrt(80.0 * 4e-4 / 3.0), 1e-12);
  EXPECT_NEAR(p.f_L_run_sd[1], std::sqrt(80.0 * 4e-4), 1e-12);
  EXPECT_TRUE(p.u.empty());
  EXPECT_EQ(p.source, "run 1 + run 2 + run 3");
  ASSERT_FALSE(e.notes.empty());
  EXPECT_NE(e.notes.front().find("1 bin(s)"), std::string::npos) << e.notes.front();

  // Runs alike keep their block errors (the floor of RE2).
  const std::vector<ReferenceProfile> alike{runs[1], runs[1]};
  const RunEnsemble same = combine_runs(alike);
  EXPECT_EQ(same.f_L.ratio, 0.0);
  EXPECT_EQ(same.f_L.kappa2, 1.0);
  EXPECT_NEAR(same.profile.f_L_se[1], 0.02 / std::sqrt(2.0), 1e-15);

  // Without block errors each bin's own scatter is used.
  for (auto& r : runs) r.f_L_se.clear();
  const RunEnsemble bare = combine_runs(runs);
  EXPECT_FALSE(bare.f_L.pooled);
  EXPECT_EQ(bare.profile.f_L_scatter, 0.0);
  EXPECT_NEAR(bare.profile.f_L_se[1], std::sqrt(0.03 / 3.0), 1e-12);
}

// Runs of one scene that scatter about it by more than their block errors (a slow mode of
// standard deviation 2 e per bin besides the time average's e: true kappa^2 = 5). Each run's
// block errors alone fail the agreement of two runs (chi2 near 5); the ensemble of three covers
// the scene's profile 95% of the time, and a fourth run agrees with it within RE3's errors 95% of
// the time, in f_L and u.
TEST(RunEnsemble, ErrorsCoverTheSceneProfileAndANewRun95PercentOfTheTime) {
  std::mt19937 rng(17);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double slow = 2.0;
  const ReferenceProfile truth = synthetic_run(rng, 0.0);
  const auto run = [&](const std::string& name) {
    ReferenceProfile r = synthetic_run(rng, 1.0);
    r.source = name;
    for (std::size_t k = 0; k < r.size(); ++k) {
      r.f_L[k] += slow * r.f_L_se[k] * unit(rng);
      r.u[k] += slow * r.u_se[k] * unit(rng);
    }
    return r;
  };
  const int trials = 400;
  double covered = 0.0, u_covered = 0.0, within = 0.0, chi2 = 0.0, u_within = 0.0, kappa2 = 0.0,
         pair_chi2 = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<ReferenceProfile> runs{run("a"), run("b"), run("c")};
    const RunEnsemble e = combine_runs(runs);
    const ReferenceProfile& m = e.profile;
    kappa2 += e.f_L.kappa2;
    int in = 0, u_in = 0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (std::abs(m.f_L[k] - truth.f_L[k]) <= 1.96 * m.f_L_se[k]) ++in;
      if (std::abs(m.u[k] - truth.u[k]) <= 1.96 * m.u_se[k]) ++u_in;
    }
    covered += static_cast<double>(in) / static_cast<double>(m.size());
    u_covered += static_cast<double>(u_in) / static_cast<double>(m.size());
    const ReferenceAgreement fourth = compare_references(run("d"), m);
    within += *fourth.f_L.within_95;
    chi2 += *fourth.f_L.chi2_per_point;
    u_within += *fourth.u->within_95;
    pair_chi2 += *compare_references(runs[0], runs[1]).f_L.chi2_per_point;
  }
  EXPECT_NEAR(pair_chi2 / trials, 1.0 + slow * slow, 0.3);
  EXPECT_NEAR(kappa2 / trials, 1.0 + slow * slow, 0.15);
  // 20,000 bins in all, kappa estimated from 100 values per trial: within about 0.01.
  EXPECT_NEAR(covered / trials, 0.95, 0.01);
  EXPECT_NEAR(u_covered / trials, 0.95, 0.01);
  EXPECT_NEAR(within / trials, 0.95, 0.01);
  EXPECT_NEAR(u_within / trials, 0.95, 0.01);
  EXPECT_NEAR(chi2 / trials, 1.0, 0.06);
  // The same fourth run against one run with block errors alone fails.
  const ReferenceAgreement naive = compare_references(run("d"), run("e"));
  EXPECT_GT(*naive.f_L.chi2_per_point, 2.5);
}

// Runs of three species: each species' share is combined as f_L is (the largest's share is f_L,
// so the two agree exactly), and runs that name other species keep theirs apart.
TEST(RunEnsemble, EachSpeciesShareIsCombinedAsFLIs) {
  std::mt19937 rng(29);
  std::vector<ReferenceProfile> runs;
  for (int i = 0; i < 3; ++i) {
    ReferenceProfile r = synthetic_run(rng, 1.0);
    r.species_names = {"fine", "mid", "coarse"};
    r.species_f = {{}, {}, r.f_L};
    r.species_f_se = {{}, {}, r.f_L_se};
    for (std::size_t k = 0; k < r.size(); ++k) {
      r.species_f[1].push_back(0.5 * (1.0 - r.f_L[k]));
      r.species_f[0].push_back(1.0 - r.f_L[k] - r.species_f[1][k]);
      r.species_f_se[0].push_back(0.5 * r.f_L_se[k]);
      r.species_f_se[1].push_back(0.5 * r.f_L_se[k]);
    }
    runs.push_back(r);
  }
  const RunEnsemble e = combine_runs(runs);
  ASSERT_EQ(e.profile.species_f.size(), 3U);
  EXPECT_EQ(e.profile.species_names, runs[0].species_names);
  for (std::size_t k = 0; k < e.profile.size(); ++k) {
    EXPECT_NEAR(e.profile.species_f[2][k], e.profile.f_L[k], 1e-15);
    EXPECT_NEAR(e.profile.species_f_se[2][k], e.profile.f_L_se[k], 1e-15);
    EXPECT_NEAR(e.profile.species_f[0][k] + e.profile.species_f[1][k] + e.profile.species_f[2][k],
                1.0, 1e-14);
  }
  // A run listing its species in another order (a CSV file's columns) is matched by name.
  std::vector<ReferenceProfile> reordered = runs;
  ReferenceProfile& last = reordered[2];
  last.species_names = {"coarse", "fine", "mid"};
  last.species_f = {runs[2].species_f[2], runs[2].species_f[0], runs[2].species_f[1]};
  last.species_f_se = {runs[2].species_f_se[2], runs[2].species_f_se[0], runs[2].species_f_se[1]};
  const RunEnsemble by_name = combine_runs(reordered);
  ASSERT_EQ(by_name.profile.species_f.size(), 3U);
  for (std::size_t n = 0; n < 3; ++n) {
    EXPECT_EQ(by_name.profile.species_f[n], e.profile.species_f[n]) << n;
    EXPECT_EQ(by_name.profile.species_f_se[n], e.profile.species_f_se[n]) << n;
  }
  runs[2].species_names[1] = "other";
  const RunEnsemble apart = combine_runs(runs);
  EXPECT_TRUE(apart.profile.species_f.empty());
  EXPECT_FALSE(apart.notes.empty());
}

TEST(RunEnsemble, RunsOfAnotherSceneOrWithoutCommonBinsAreRefused) {
  std::mt19937 rng(23);
  const ReferenceProfile a = synthetic_run(rng, 1.0);
  EXPECT_THROW((void)combine_runs(std::vector<ReferenceProfile>{a}), std::invalid_argument);
  ReferenceProfile other = synthetic_run(rng, 1.0, 0.2);
  other.source = "the f_T = 0.2 run";
  try {
    (void)combine_runs(std::vector<ReferenceProfile>{a, a, other});
    ADD_FAILURE() << "a run of another scene was combined";
  } catch (const ConfigError& e) {
    EXPECT_NE(issue_text(e).find("the f_T = 0.2 run"), std::string::npos) << issue_text(e);
  }
  ReferenceProfile shifted = synthetic_run(rng, 1.0);
  for (double& y : shifted.y) y += 0.2;
  EXPECT_THROW((void)combine_runs(std::vector<ReferenceProfile>{a, shifted}), ConfigError);
}

// A model that refuses x > 1 (as the case rules refuse a parameter beyond its bound) whose data
// want x = 1.3: the fit stops at the edge, says so, and its Jacobian there is the model's
// one-sided slope, not a difference across the refusal (which made the interval vanish).
TEST(LeastSquares, AParameterPushedToTheEdgeOfItsRangeIsReportedAtItsLimit) {
  const Eigen::Index m = 20;
  Eigen::VectorXd t(m), data(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    t[i] = 0.1 * static_cast<double>(i);
    data[i] = 1.3 * t[i] + 0.01 * std::sin(3.0 * static_cast<double>(i));
  }
  const ResidualFunction residual = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    if (x[0] > 1.0) throw std::invalid_argument("x > 1");
    return x[0] * t - data;
  };
  const LeastSquaresResult r = least_squares(residual, Eigen::VectorXd::Constant(1, 0.5), m,
                                             Eigen::VectorXd::Constant(1, 1e-3));
  EXPECT_GT(r.x[0], 0.99);
  EXPECT_LE(r.x[0], 1.0);
  ASSERT_EQ(r.at_limit.size(), 1u);
  EXPECT_EQ(r.at_limit[0], 0);
  // dr/dx = t exactly for this model.
  for (Eigen::Index i = 0; i < m; ++i) EXPECT_NEAR(r.jacobian(i, 0), t[i], 1e-9);
  const double se = std::sqrt(r.covariance(0, 0));
  EXPECT_GT(se, 1e-4);  // the residual spread over sum t^2: not the 1e-15 of a refused step
  // Inside its range nothing is at a limit.
  const ResidualFunction free = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return x[0] * t - data;
  };
  EXPECT_TRUE(
      least_squares(free, Eigen::VectorXd::Constant(1, 0.5), m, Eigen::VectorXd::Constant(1, 1e-3))
          .at_limit.empty());
}

TEST(UncertaintyBand, OneMonotoneParameterGivesTheProfilesAtItsIntervalsEnds) {
  // f_L at a fixed height moves monotonically with b, so the band's quantiles are the profiles
  // at the quantiles of b, which the split normal puts at the interval's ends.
  const Case c = load_case_text(fig2a_text(1.5, 0.042), "<band>").value;
  const std::vector<double> y = {5.0, 12.5, 20.0};
  BandOptions o;
  o.vary = {parse_varied_parameter("diffusion.b=0.035:0.052")};
  o.samples = 600;
  const UncertaintyBand band = uncertainty_band(c, y, o);
  EXPECT_EQ(band.used, 600);
  Case lo = c, hi = c;
  set_case_parameter(lo, "diffusion.b", 0.035);
  set_case_parameter(hi, "diffusion.b", 0.052);
  const SolverResult r_lo = solve_case(lo), r_hi = solve_case(hi), r = solve_case(c);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double a = interpolate(r_lo.profile.y, r_lo.profile.f_L, y[k]);
    const double b = interpolate(r_hi.profile.y, r_hi.profile.f_L, y[k]);
    const double mid = interpolate(r.profile.y, r.profile.f_L, y[k]);
    const double width = std::abs(b - a);
    std::printf("band at y = %.1f: [%.4f, %.4f], profiles at the ends %.4f, %.4f\n", y[k],
                band.f_L_low[k], band.f_L_high[k], std::min(a, b), std::max(a, b));
    EXPECT_NEAR(band.f_L_low[k], std::min(a, b), 0.1 * width);
    EXPECT_NEAR(band.f_L_high[k], std::max(a, b), 0.1 * width);
    EXPECT_LE(band.f_L_low[k], mid);
    EXPECT_GE(band.f_L_high[k], mid);
  }
  // Draws outside the model's range are refused and counted; an interval that misses the value,
  // and a malformed one, are errors.
  o.vary = {parse_varied_parameter("diffusion.b=-0.02:0.05")};
  o.samples = 200;
  const UncertaintyBand wide = uncertainty_band(c, y, o);
  EXPECT_GT(wide.refused, 0);
  EXPECT_EQ(wide.used + wide.refused, 200);
  o.vary = {parse_varied_parameter("diffusion.b=0.05:0.06")};
  EXPECT_THROW((void)uncertainty_band(c, y, o), std::invalid_argument);
  EXPECT_THROW((void)parse_varied_parameter("diffusion.b=0.05"), std::invalid_argument);
  EXPECT_THROW((void)parse_varied_parameter("diffusion.b=x:0.06"), std::invalid_argument);
}

}  // namespace
}  // namespace segrheo

// LAMMPS runs into the calibration (lammps_calibration.hpp): the tiny intruder case
// (cases/dem/intruders_tiny.yaml, profiles sampled more often) exported, run by `lmp` when it is on
// PATH (skipped otherwise; about 7 s serial) and read back as cycle records that have the engine's
// shapes, a plausible packing, a pressure near the base equal to the weight of the grains above it
// and their momentum change (which checks the sign and units of LAMMPS's per-atom stress), and that
// the calibration analysis and `segrheo dem analyse-lammps`'s files accept. Without lmp: the
// reader's refusals.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "segrheo/calibrate/calibration_run.hpp"
#include "segrheo/calibrate/dem_case_loader.hpp"
#include "segrheo/calibrate/lammps_calibration.hpp"
#include "segrheo/calibrate/lammps_case_export.hpp"
#include "segrheo/calibrate/mixture_run_reader.hpp"
#include "segrheo/dem/measure/depth_profiles.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace segrheo {
namespace {

using testing::read_text;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("the tiny case has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

// The tiny case with its profiles every 0.05 rather than 0.25: the pressure of the thin layer
// fluctuates by 20% from frame to frame, and it breathes (the momentum term below).
DemCase tiny_case() {
  const fs::path path = fs::path(SEGRHEO_SOURCE_DIR) / "cases" / "dem" / "intruders_tiny.yaml";
  return load_dem_case_text(
      replaced(read_text(path), "profile_interval: 0.25", "profile_interval: 0.05"), path.string());
}

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

class LammpsCalibrationTest : public ::testing::Test {
 protected:
  // One LAMMPS run for the whole suite.
  static void SetUpTestSuite() {
    if (!have_lmp()) return;
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("segrheo_test_lammps_calibration_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    case_ = new DemCase(tiny_case());
    export_lammps_case(*case_, (*dir_ / "run").string());
    const std::string command = "cd '" + (*dir_ / "run").string() +
                                "' && OMP_NUM_THREADS=1 lmp -in in.segrheo -log log.lammps "
                                "-screen none > lmp.out 2>&1";
    ran_ = std::system(command.c_str()) == 0;
  }
  static void TearDownTestSuite() {
    if (dir_ != nullptr) fs::remove_all(*dir_);
    delete dir_;
    delete case_;
    dir_ = nullptr;
    case_ = nullptr;
  }
  void SetUp() override {
    if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
    ASSERT_TRUE(ran_) << read_text(*dir_ / "run" / "lmp.out");
  }
  static fs::path run() { return *dir_ / "run"; }

  static fs::path* dir_;
  static DemCase* case_;
  static bool ran_;
};

fs::path* LammpsCalibrationTest::dir_ = nullptr;
DemCase* LammpsCalibrationTest::case_ = nullptr;
bool LammpsCalibrationTest::ran_ = false;

TEST_F(LammpsCalibrationTest, RecordsHaveTheEngineShapes) {
  const auto records = read_lammps_cycles(*case_, run().string());
  const auto& p = case_->protocol;
  ASSERT_EQ(records.size(), 2u);
  const double dt = case_->scene.simulation.dt;
  // The releases: after start-up and first hold, and one hold + track later.
  EXPECT_NEAR(records[0].start_time, p.start_time + p.start_hold_time, 0.5 * dt);
  EXPECT_NEAR(records[1].start_time, records[0].start_time + p.track_time + p.hold_time, 0.5 * dt);
  const auto frames = static_cast<std::size_t>(std::lround(p.track_time / p.sample_interval)) + 1;
  for (const auto& r : records) {
    ASSERT_EQ(r.trajectories.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& t = r.trajectories[k];
      EXPECT_EQ(t.intruder, k);
      // The script's rotation of the masses [4, 16]: intruder k gets masses[(k + cycle) % 2].
      EXPECT_DOUBLE_EQ(t.mass, p.masses[(k + static_cast<std::size_t>(r.cycle)) % 2]);
      EXPECT_DOUBLE_EQ(t.diameter, 2.0);
      ASSERT_EQ(t.t.size(), frames);
      ASSERT_EQ(t.y.size(), frames);
      EXPECT_DOUBLE_EQ(t.t.back(), static_cast<double>(frames - 1) * p.sample_interval);
      // Released from the tether (y relative to the base's top).
      EXPECT_NEAR(t.y.front(), p.tether_height, 1.0);
    }
    // Bins from the base up past the layer's surface (7 d_S deep at rest).
    ASSERT_GE(r.profile.y.size(), 7u);
    ASSERT_EQ(r.profile.phi.size(), r.profile.y.size());
    ASSERT_EQ(r.profile.stress_yy.size(), r.profile.y.size());
    EXPECT_DOUBLE_EQ(r.profile.y.front(), 0.5 * p.profile_bin_width);
    for (std::size_t b = 1; b < 5; ++b) {
      EXPECT_GT(r.profile.phi[b], 0.45) << b;
      EXPECT_LT(r.profile.phi[b], 0.65) << b;
      // Compressive positive, and lighter with height.
      EXPECT_GT(r.profile.stress_yy[b], 0.0) << b;
      EXPECT_LT(r.profile.stress_yy[b], r.profile.stress_yy[b - 1]) << b;
    }
    // Flowing downslope faster at the top; dragged downslope by the layer above: sigma_xy < 0.
    EXPECT_GT(r.profile.u[5], r.profile.u[1]);
    EXPECT_GT(r.profile.u[1], 0.0);
    EXPECT_LT(r.profile.stress_xy[2], 0.0);
  }
}

// sigma_yy of the lowest bin against the momentum balance of the grains above it: the contacts
// across a plane y carry the weight of the grains whose centres are above it, W(y) = g cos(theta)
// sum_{i: y_i > y} m_i / A, plus the rate of change of their vertical momentum (the thin layer
// breathes: its centre of mass moves up or down by a few percent of g over a track). Averaged
// over the bin's planes, W_b = g cos(theta) sum_i m_i clamp((y_i - y_lo) / dy, 0, 1) / A; averaged
// over the track, the momentum term is (p_y(end) - p_y(start)) / (A T). This checks the minus sign
// and the stress x volume units of LAMMPS's per-atom stress.
TEST_F(LammpsCalibrationTest, PressureNearTheBaseIsTheWeightAbove) {
  const auto records = read_lammps_cycles(*case_, run().string());
  const LammpsCycleContext context = lammps_cycle_context(*case_);
  const double cos_theta = std::cos(case_->protocol.incline_degrees * std::numbers::pi / 180.0);
  const double dy = case_->protocol.profile_bin_width;
  double weight = 0.0, momentum = 0.0, pressure = 0.0;
  for (int c = 0; c < 2; ++c) {
    pressure += records[static_cast<std::size_t>(c)].profile.stress_yy[0] / 2.0;
    const auto frames =
        dem::read_lammps_dump((run() / ("grains." + std::to_string(c) + ".dump")).string());
    ASSERT_GE(frames.size(), 2u);
    std::vector<double> p_y;
    double w = 0.0, area = 0.0;
    for (const auto& f : frames) {
      area = (f.hi[0] - f.lo[0]) * (f.hi[2] - f.lo[2]);
      const auto c_type = static_cast<std::size_t>(f.column("type"));
      const auto c_mass = static_cast<std::size_t>(f.column("mass"));
      const auto c_vy = static_cast<std::size_t>(f.column("vy"));
      double p = 0.0;
      for (std::size_t i = 0; i < f.atoms(); ++i) {
        if (std::lround(f.value(i, c_type)) == dem::kBaseType + 1) continue;
        const double m = f.value(i, c_mass);
        w += m * std::clamp((f.coordinate(i, 1) - context.base_top) / dy, 0.0, 1.0);
        p += m * f.value(i, c_vy);
      }
      p_y.push_back(p);
    }
    weight += cos_theta * w / (area * static_cast<double>(frames.size())) / 2.0;
    momentum += (p_y.back() - p_y.front()) / (area * case_->protocol.track_time) / 2.0;
  }
  EXPECT_GT(weight, 4.0);  // about 6 d_S of grains at phi ~ 0.57 and rho_p = 6/pi
  EXPECT_NEAR(pressure / (weight + momentum), 1.0, 0.10)
      << "sigma_yy " << pressure << ", weight " << weight << ", momentum " << momentum;
}

TEST_F(LammpsCalibrationTest, AnalysisWritesTheCalibrationFiles) {
  const fs::path out = *dir_ / "analysis";
  const auto report = analyse_lammps_run(*case_, run().string(), out.string());
  EXPECT_EQ(report.calibration.cycles, 2);
  EXPECT_EQ(report.calibration.trajectories, 4u);
  EXPECT_GT(report.calibration.phi, 0.45);
  EXPECT_LT(report.calibration.phi, 0.65);
  EXPECT_GT(report.calibration.inertial_number, 0.0);
  ASSERT_EQ(report.calibration.velocities.size(), 2u);  // masses 4 and 16
  EXPECT_GT(report.grains, 400u);                       // the mobile grains, not the base
  for (const char* f : {"calibration.yaml", "points.csv", "trajectories.csv", "profile.csv",
                        "cycles/cycle_0000.txt", "cycles/cycle_0001.txt"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const YAML::Node cal = YAML::LoadFile((out / "calibration.yaml").string());
  EXPECT_EQ(cal["conditions"]["cycles"].as<int>(), 2);
  EXPECT_EQ(cal["conditions"]["trajectories"].as<int>(), 4);
  EXPECT_NE(read_text(out / "calibration.yaml").find("segrheo dem analyse-lammps"),
            std::string::npos);
}

// A mixture case exported and run by lmp in dir/run, its dumps analysed into dir/analysis, and
// the same case run by the engine into dir/engine. Throws std::runtime_error (with lmp's output)
// when lmp fails.
struct LammpsAndEngine {
  LammpsAnalysisReport lammps;
  CalibrationReport engine;
};
LammpsAndEngine lammps_and_engine(const DemCase& c, const std::string& case_text,
                                  const fs::path& dir) {
  export_lammps_case(c, (dir / "run").string());
  const std::string command = "cd '" + (dir / "run").string() +
                              "' && OMP_NUM_THREADS=1 lmp -in in.segrheo -log log.lammps "
                              "-screen none > lmp.out 2>&1";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("lmp failed: " + read_text(dir / "run" / "lmp.out"));
  LammpsAndEngine out;
  out.lammps = analyse_lammps_run(c, (dir / "run").string(), (dir / "analysis").string());
  CalibrationRunOptions options;
  options.output_directory = (dir / "engine").string();
  out.engine = run_calibration(c, case_text, options);
  return out;
}

// A mixture (cases/dem/mixture_tiny.yaml, 214 grains, three windows of 0.5 after a fall of 1)
// exported, run by lmp (about a second) and read back: the same scene from the same start, so
// over these 2.5 time units LAMMPS and the engine give the same phi(y) and f_L(y) to round-off
// grown by the contacts (seen: 3e-5 in the first window, 3.5e-3 in the third), and the analysis is
// a run directory `segrheo compare` reads.
TEST(LammpsMixture, ExportRunAndAnalysisGiveTheEnginesProfiles) {
  if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
  const fs::path dir =
      fs::temp_directory_path() / ("segrheo_test_lammps_mixture_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path path = fs::path(SEGRHEO_SOURCE_DIR) / "cases" / "dem" / "mixture_tiny.yaml";
  const DemCase c = load_dem_case_file(path.string());
  const auto [lammps, engine] = lammps_and_engine(c, read_text(path), dir);
  ASSERT_EQ(lammps.windows.size(), 3U);
  ASSERT_EQ(engine.windows.size(), 3U);
  EXPECT_EQ(lammps.grains, engine.grains);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& a = lammps.windows[k].profile;
    const auto& b = engine.windows[k].profile;
    EXPECT_DOUBLE_EQ(lammps.windows[k].start_time, engine.windows[k].start_time);
    ASSERT_EQ(a.y.size(), b.y.size());
    ASSERT_EQ(a.large_fraction.size(), a.y.size());
    double worst_phi = 0.0, worst_f = 0.0;
    for (std::size_t bin = 0; bin < a.y.size(); ++bin) {
      worst_phi = std::max(worst_phi, std::abs(a.phi[bin] - b.phi[bin]));
      worst_f = std::max(worst_f, std::abs(a.large_fraction[bin] - b.large_fraction[bin]));
    }
    std::printf("LAMMPS against the engine, mixture window %zu: max |d phi| %.2e, |d f_L| %.2e\n",
                k, worst_phi, worst_f);
    // The two codes' round-off differences grow through the contacts (chaotically): the first
    // window agrees closely, the later ones still within a few 1e-3.
    const double tolerance = k == 0 ? 1e-3 : 2e-2;
    EXPECT_LT(worst_phi, tolerance);
    EXPECT_LT(worst_f, tolerance);
  }
  const MixtureRunRecords read = read_mixture_run((dir / "analysis").string());
  EXPECT_EQ(read.windows.size(), 3U);
  EXPECT_TRUE(read.complete);

  // The same run stopped after window 0 (-var stop_after 0) and resumed from its restart file by
  // in.resume.segrheo: the same profiles as the run that was not stopped, to the dumps' digits.
  export_lammps_case(c, (dir / "split").string());
  const std::string split = "cd '" + (dir / "split").string() + "' && OMP_NUM_THREADS=1 lmp ";
  ASSERT_EQ(std::system((split + "-in in.segrheo -var stop_after 0 -log log.lammps -screen none "
                                 "> lmp.out 2>&1")
                            .c_str()),
            0)
      << read_text(dir / "split" / "lmp.out");
  EXPECT_EQ(read_text(dir / "split" / "windows_done.txt"), "1\n");
  EXPECT_TRUE(fs::exists(dir / "split" / "grains.0.dump"));
  EXPECT_FALSE(fs::exists(dir / "split" / "grains.1.dump"));
  // Analysed in parts, as a long run is (its dumps removed once analysed): the first part stays
  // unfinished in split_analysis.incomplete, the next analysis goes on from its records.
  const LammpsAnalysisReport part =
      analyse_lammps_run(c, (dir / "split").string(), (dir / "split_analysis").string());
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.windows.size(), 1U);
  EXPECT_FALSE(fs::exists(dir / "split_analysis"));
  EXPECT_TRUE(fs::exists(dir / "split_analysis.incomplete" / "cycles" / "cycle_0000.txt"));
  fs::remove(dir / "split" / "grains.0.dump");
  ASSERT_EQ(std::system((split + "-in in.resume.segrheo -var from 1 -log log.resume -screen none "
                                 "> lmp.out 2>&1")
                            .c_str()),
            0)
      << read_text(dir / "split" / "lmp.out");
  EXPECT_EQ(read_text(dir / "split" / "windows_done.txt"), "3\n");
  EXPECT_EQ(read_text(dir / "split" / "log.resume").find("Unused restart"), std::string::npos);
  const LammpsAnalysisReport resumed =
      analyse_lammps_run(c, (dir / "split").string(), (dir / "split_analysis").string());
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.analysed, 2);
  EXPECT_EQ(resumed.grains, lammps.grains);
  ASSERT_EQ(resumed.windows.size(), 3U);
  EXPECT_TRUE(read_mixture_run((dir / "split_analysis").string()).complete);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& a = lammps.windows[k].profile;
    const auto& b = resumed.windows[k].profile;
    ASSERT_EQ(a.y.size(), b.y.size());
    for (std::size_t bin = 0; bin < a.y.size(); ++bin) {
      EXPECT_NEAR(a.phi[bin], b.phi[bin], 1e-8) << "window " << k << ", bin " << bin;
      EXPECT_NEAR(a.large_fraction[bin], b.large_fraction[bin], 1e-8)
          << "window " << k << ", bin " << bin;
    }
  }
  fs::remove_all(dir);
}

// Three species (the tiny scene with sizes 1, 1.5 and 2, the largest twice as dense): one LAMMPS
// type per species, and the analysis gives every species' share per bin as the engine does, to
// round-off in the first window.
TEST(LammpsMixture, ThreeSpeciesExportAndAnalysisGiveTheEnginesShares) {
  if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
  const fs::path dir =
      fs::temp_directory_path() / ("segrheo_test_lammps_ternary_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text =
      read_text(fs::path(SEGRHEO_SOURCE_DIR) / "cases" / "dem" / "mixture_tiny.yaml");
  const std::string binary = "  size_ratio: 1.5\n  large_fraction: 0.5\n";
  ASSERT_NE(text.find(binary), std::string::npos);
  text.replace(text.find(binary), binary.size(),
               "  species: [{name: a, diameter: 1}, {name: b, diameter: 1.5}, {name: c, diameter: "
               "2, density: 2}]\n  fractions: [0.4, 0.3, 0.3]\n");
  { std::ofstream(dir / "three.yaml") << text; }
  const DemCase c = load_dem_case_file((dir / "three.yaml").string());
  ASSERT_EQ(c.scene.species.size(), 3U);
  const auto [lammps, engine] = lammps_and_engine(c, text, dir);
  ASSERT_EQ(lammps.windows.size(), 3U);
  EXPECT_EQ(lammps.grains, engine.grains);
  const auto& a = lammps.windows[0].profile;
  const auto& b = engine.windows[0].profile;
  ASSERT_EQ(a.species_fractions.size(), 3U);
  ASSERT_EQ(b.species_fractions.size(), 3U);
  ASSERT_EQ(a.y.size(), b.y.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t bin = 0; bin < a.y.size(); ++bin)
      worst = std::max(worst, std::abs(a.species_fractions[k][bin] - b.species_fractions[k][bin]));
  std::printf("LAMMPS against the engine, three species, window 0: max |d f_n| %.2e\n", worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(a.large_fraction, a.species_fractions[2]);
  EXPECT_EQ(
      read_mixture_run((dir / "analysis").string()).windows[2].profile.species_fractions.size(),
      3U);
  fs::remove_all(dir);
}

// Without lmp: a directory without the dumps, and dumps cut short, are refused by name.
TEST(LammpsCalibrationReader, RefusesMissingAndShortDumps) {
  const fs::path dir = fs::temp_directory_path() /
                       ("segrheo_test_lammps_calibration_missing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const DemCase c = tiny_case();
  try {
    (void)read_lammps_cycles(c, dir.string());
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("intruders.0.dump"), std::string::npos) << e.what();
  }
  // An intruder dump of one frame, where the track has 11.
  std::ofstream(dir / "intruders.0.dump") << "ITEM: TIMESTEP\n30000\nITEM: NUMBER OF ATOMS\n1\n"
                                             "ITEM: BOX BOUNDS pp mm pp\n0 8\n0 10\n0 8\n"
                                             "ITEM: ATOMS id type y\n597 4 5.2\n";
  std::ofstream(dir / "grains.0.dump") << "";
  const auto frames = dem::read_lammps_dump((dir / "intruders.0.dump").string());
  try {
    (void)lammps_cycle_record(0, frames, {}, lammps_cycle_context(c), "test");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 frames, the track has 11"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace segrheo

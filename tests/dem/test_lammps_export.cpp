// LAMMPS export: the data file parses back to the same grains (masses through
// the per-atom density), the tsuji argument reproduces C(e) of (SD5), the script rejects what it
// cannot express; and, when `lmp` (LAMMPS 29 Sep 2021) is on PATH, the exported per-pair damping
// gives e_n = 0.88 for S-S and S-L collisions exactly as the engine does, and the exported
// intruder protocol runs and its dump feeds a TrajectoryRecorder that follows the engine's run of
// the same protocol.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/spring_dashpot.hpp"
#include "segrheo/dem/io/lammps_dump.hpp"
#include "segrheo/dem/io/lammps_export.hpp"
#include "segrheo/dem/protocol/intruder_hold.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace segrheo::dem {
namespace {

namespace fs = std::filesystem;

ChuteSceneSettings tiny_scene() {
  ChuteSceneSettings s;
  s.lx = 8.0;
  s.lz = 8.0;
  s.depth = 5.0;
  s.seed = 3;
  s.intruder_heights = {3.0, 3.0};
  s.intruder_ratio = 2.0;
  s.jitter = 0.02;
  return s;
}

struct DataAtom {
  int type = 0;
  double diameter = 0.0, density = 0.0;
  Vec3 x, v, w;
};

// A minimal reader of the data files write_lammps_data writes: header counts, box, Atoms,
// Velocities.
std::vector<DataAtom> parse_data(std::istream& in, int& types, std::array<double, 6>& bounds) {
  std::string line;
  std::getline(in, line);  // title
  std::size_t atoms = 0;
  std::vector<DataAtom> out;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (line.find(" atoms") != std::string::npos && line.find("types") == std::string::npos) {
      s >> atoms;
      out.resize(atoms);
    } else if (line.find("atom types") != std::string::npos) {
      s >> types;
    } else if (line.find("xlo xhi") != std::string::npos) {
      s >> bounds[0] >> bounds[1];
    } else if (line.find("ylo yhi") != std::string::npos) {
      s >> bounds[2] >> bounds[3];
    } else if (line.find("zlo zhi") != std::string::npos) {
      s >> bounds[4] >> bounds[5];
    } else if (line.rfind("Atoms", 0) == 0 || line.rfind("Velocities", 0) == 0) {
      const bool velocities = line[0] == 'V';
      std::getline(in, line);  // blank
      for (std::size_t k = 0; k < atoms; ++k) {
        std::getline(in, line);
        std::istringstream a(line);
        std::size_t id = 0;
        a >> id;
        DataAtom& d = out.at(id - 1);
        if (velocities) {
          a >> d.v.x >> d.v.y >> d.v.z >> d.w.x >> d.w.y >> d.w.z;
        } else {
          a >> d.type >> d.diameter >> d.density >> d.x.x >> d.x.y >> d.x.z;
        }
        EXPECT_TRUE(a && (a >> std::ws).eof()) << line;
      }
    }
  }
  return out;
}

TEST(LammpsExport, DataFileReadsBackAsTheSameGrains) {
  ChuteSceneResult scene = make_chute_scene(tiny_scene());
  Simulation& sim = scene.simulation;
  sim.run(20);
  sim.particles().set_mass(scene.intruders[1], 12.0);  // a released intruder: m != d^3
  sim.particles().angular_velocity()[5] = {0.1, -0.2, 0.3};
  std::stringstream text;
  write_lammps_data(text, sim.particles(), sim.box());
  int types = 0;
  std::array<double, 6> bounds{};
  const auto atoms = parse_data(text, types, bounds);
  const ParticleStore& p = sim.particles();
  ASSERT_EQ(atoms.size(), p.size());
  EXPECT_EQ(types, kIntruderType + 1);
  EXPECT_EQ(bounds[0], 0.0);
  EXPECT_EQ(bounds[1], 8.0);
  EXPECT_EQ(bounds[5], 8.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const DataAtom& a = atoms[i];
    EXPECT_EQ(a.type, p.type()[i] + 1);
    EXPECT_EQ(a.diameter, 2.0 * p.radius()[i]);
    // LAMMPS's mass: density (4 pi / 3) r^3.
    const double mass = a.density * 4.0 / 3.0 * std::numbers::pi * std::pow(0.5 * a.diameter, 3);
    EXPECT_NEAR(mass, p.mass()[i], 1e-14 * p.mass()[i]) << i;
    const Vec3 x = sim.box().wrap(p.position()[i]);
    EXPECT_EQ(a.x.x, x.x);
    EXPECT_EQ(a.x.y, x.y);
    EXPECT_EQ(a.x.z, x.z);
    EXPECT_GT(a.x.y, bounds[2]);
    EXPECT_LT(a.x.y, bounds[3]);
    EXPECT_EQ(norm(a.v - p.velocity()[i]), 0.0);
    EXPECT_EQ(norm(a.w - p.angular_velocity()[i]), 0.0);
  }
  EXPECT_NEAR(atoms[scene.intruders[1]].density, 12.0 / 8.0 * 6.0 / std::numbers::pi, 1e-15);
}

TEST(LammpsExport, TsujiArgumentGivesTheDampingOfSD5) {
  for (const double e : {0.3, 0.88, 0.95, 0.999}) {
    const double a = lammps_tsuji_argument(e);
    const double p = 1.2728 - 4.2783 * a + 11.087 * a * a - 22.348 * a * a * a +
                     27.467 * std::pow(a, 4) - 18.022 * std::pow(a, 5) + 4.8218 * std::pow(a, 6);
    EXPECT_NEAR(p, damping_rate_for_restitution(e, 1.0, 1.0), 1e-14) << e;  // P's cancellation
  }
  EXPECT_NEAR(lammps_tsuji_argument(0.88), 0.85142351081447, 1e-13);
  EXPECT_THROW((void)lammps_tsuji_argument(1.0), std::invalid_argument);
  EXPECT_THROW((void)lammps_tsuji_argument(0.9999), std::invalid_argument);
  EXPECT_THROW((void)lammps_tsuji_argument(0.0), std::invalid_argument);
}

TEST(LammpsExport, ScriptNamesTheLawAndRejectsWhatItCannotExpress) {
  ChuteSceneResult scene = make_chute_scene(tiny_scene());
  const ParticleStore& p = scene.simulation.particles();
  const Box& box = scene.simulation.box();
  LammpsRun run{scene.simulation.settings(), scene.intruders, scene.base_top, {}};
  LammpsExportSettings settings;
  std::ostringstream fixed;
  write_lammps_input(fixed, p, box, run, settings);
  EXPECT_NE(fixed.str().find("pair_style      hybrid/overlay granular table linear 10000"),
            std::string::npos);
  EXPECT_NE(fixed.str().find("damping tsuji tangential linear_history"), std::string::npos);
  EXPECT_NE(fixed.str().find("boundary        p m p"), std::string::npos);
  EXPECT_NE(fixed.str().find("fix             base frozen freeze"), std::string::npos);
  EXPECT_NE(fixed.str().find("intruders.0.dump id type y"), std::string::npos);
  // Every grain with its per-atom stress during each track (lammps_calibration.hpp reads them).
  EXPECT_NE(fixed.str().find("compute         grain_stress all stress/atom NULL virial"),
            std::string::npos);
  EXPECT_NE(fixed.str().find("grains.0.dump id type radius mass x y z vx vy vz c_grain_stress[1]"),
            std::string::npos);
  EXPECT_NE(fixed.str().find("undump          grains"), std::string::npos);
  LammpsExportSettings no_grains = settings;
  no_grains.grain_dump.clear();
  std::ostringstream without;
  write_lammps_input(without, p, box, run, no_grains);
  EXPECT_EQ(without.str().find("grain_stress"), std::string::npos);

  run.simulation.contact = HookeHistoryParameters::lammps(2e5, 51.43, 0.5 * 51.43, 0.5);
  run.intruders.clear();
  std::ostringstream plain;
  write_lammps_input(plain, p, box, run, settings);
  EXPECT_NE(plain.str().find("pair_style      gran/hooke/history 200000 "), std::string::npos);
  EXPECT_EQ(plain.str().find("table"), std::string::npos);

  std::ostringstream sink;
  run.intruders = {scene.intruders[0]};  // the other intruder has the same type
  EXPECT_THROW(write_lammps_input(sink, p, box, run, settings), std::invalid_argument);
  run.intruders = scene.intruders;
  run.protocol.track_time = 1.00005;  // not a whole number of steps
  EXPECT_THROW(write_lammps_input(sink, p, box, run, settings), std::invalid_argument);
  ParticleStore mixed = p;
  mixed.set_frozen(mixed.size() - 1, true);  // a frozen grain of a mobile type
  run.protocol = {};
  EXPECT_THROW(write_lammps_input(sink, mixed, box, run, settings), std::invalid_argument);
}

// ---- with LAMMPS --------------------------------------------------------------------------------

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("segrheo_lammps_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs lmp on `input` in `dir` (one process, one thread); true on success, else prints the log.
bool run_lmp(const fs::path& dir, const std::string& input) {
  const std::string command = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 lmp -in " + input +
                              " -log log.lammps -screen none > lmp.out 2>&1";
  if (std::system(command.c_str()) == 0) return true;
  std::ifstream log(dir / "log.lammps");
  std::stringstream text;
  text << log.rdbuf();
  ADD_FAILURE() << "lmp failed in " << dir << ":\n" << text.str();
  return false;
}

TEST(LammpsExport, PerPairDampingGivesTheEnginesRestitutionInLammps) {
  if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
  for (const double d1 : {1.0, 2.0}) {
    const double v_n = 0.5;
    ParticleStore pair = testing::colliding_pair(1.0, d1, v_n, 0.0, 1e-3, {5.0, 0.0, 5.0});
    SimulationSettings s;  // fixed_restitution, e_n = 0.88
    s.g = 0.0;
    const Box box = Box::chute(10.0, 10.0);
    const fs::path dir = scratch("pair");
    LammpsExportSettings settings;
    settings.run_time = 0.06;  // 600 steps: the contact lasts ~ 100
    settings.snapshot_dump = "pair.dump";
    settings.snapshot_interval = 0.06;
    export_lammps((dir / "in.pair").string(), pair, box, {s, {}, 0.0, {}}, settings);
    ASSERT_TRUE(run_lmp(dir, "in.pair"));
    const auto frames = read_lammps_dump((dir / "pair.dump").string());
    ASSERT_EQ(frames.size(), 2U);
    const LammpsDumpFrame& f = frames[1];
    ASSERT_EQ(f.timestep, 600);
    const int vx = f.column("vx");
    const double v_after = f.value(f.atom(1), static_cast<std::size_t>(vx)) -
                           f.value(f.atom(2), static_cast<std::size_t>(vx));
    const double e = -v_after / v_n;

    Simulation engine(pair, box, s);
    engine.run(600);
    const auto v = engine.particles().velocity();
    const double e_engine = -(v[0].x - v[1].x) / v_n;
    std::printf("d = 1, %.0f: e_n LAMMPS %.15f, engine %.15f\n", d1, e, e_engine);
    EXPECT_NEAR(e, 0.88, 5e-3) << d1;  // one collision: off by up to gamma dt (1 + e) / 2
    EXPECT_NEAR(e, e_engine, 1e-12) << d1;
    fs::remove_all(dir);
  }
}

TEST(LammpsExport, ProtocolRunsInLammpsAndFeedsTrajectories) {
  if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
  ChuteSceneSettings scene_settings = tiny_scene();
  scene_settings.simulation.contact = HookeHistoryParameters::lammps(2e5, 51.43, 0.5 * 51.43, 0.5);
  ChuteSceneResult scene = make_chute_scene(scene_settings);
  IntruderProtocolSettings protocol;
  protocol.start_time = 0.02;
  protocol.start_hold_time = 0.02;
  protocol.track_time = 0.02;
  protocol.sample_interval = 0.005;
  // The tether 0.5 below the intruders' start pulls them by ~6e-4 in the hold, far beyond the
  // tolerance; the intruders are 5 apart, out of the repulsion's reach (see the next test).
  protocol.tether_height = 2.5;
  protocol.tether_stiffness = 50.0;
  protocol.repulsion_range = 3.5;
  protocol.repulsion_stiffness = 20.0;
  protocol.masses = {4.0, 16.0};
  Simulation& sim = scene.simulation;
  const LammpsRun run{sim.settings(), scene.intruders, scene.base_top, protocol};
  const fs::path dir = scratch("protocol");
  LammpsExportSettings settings;
  settings.snapshot_dump = "all.dump";
  settings.snapshot_interval = 0.02;
  export_lammps((dir / "in.run").string(), sim.particles(), sim.box(), run, settings);
  ASSERT_TRUE(run_lmp(dir, "in.run"));
  const auto frames = read_lammps_dump((dir / "intruders.0.dump").string());
  ASSERT_EQ(frames.size(), 5U);  // release at step 400, then every 50 steps to 600
  EXPECT_EQ(frames.front().timestep, 400);
  EXPECT_EQ(frames.back().timestep, 600);
  const std::vector<std::int64_t> ids{static_cast<std::int64_t>(scene.intruders[0]) + 1,
                                      static_cast<std::int64_t>(scene.intruders[1]) + 1};
  const TrajectoryRecorder lammps =
      trajectories_from_lammps_dump(frames, ids, sim.settings().dt, scene.base_top);
  const auto snapshots = read_lammps_dump((dir / "all.dump").string());
  EXPECT_EQ(snapshots.size(), 4U);  // steps 0, 200, 400, 600
  EXPECT_EQ(snapshots.back().atoms(), sim.particles().size());

  // The same protocol in the engine. LAMMPS recomputes the forces at the start of every run, so
  // after each change of gravity, tether or mass its first half kick sees the new forces where the
  // engine's sees the old ones: a difference of dt/2 F/m once per change, ~1e-6 in y here.
  ParticleStore& p = sim.particles();
  sim.set_incline(testing::degrees(protocol.start_incline_degrees));
  sim.run(200);
  sim.set_incline(testing::degrees(protocol.incline_degrees));
  for (const std::size_t i : scene.intruders) p.set_mass(i, 8.0);
  sim.set_external_force(IntruderHold(
      scene.intruders, {scene.base_top + protocol.tether_height, protocol.tether_stiffness,
                        protocol.repulsion_range, protocol.repulsion_stiffness}));
  sim.run(200);
  sim.set_external_force({});
  p.set_mass(scene.intruders[0], 4.0);
  p.set_mass(scene.intruders[1], 16.0);
  TrajectoryRecorder engine(scene.intruders);
  for (int k = 0; k < 5; ++k) {
    if (k > 0) sim.run(50);
    engine.record(sim);
  }
  ASSERT_EQ(lammps.frames(), engine.frames());
  for (std::size_t f = 0; f < lammps.frames(); ++f) {
    EXPECT_DOUBLE_EQ(lammps.times()[f], engine.times()[f]);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(lammps.y(f, k), engine.y(f, k) - scene.base_top, 1e-5) << f << ' ' << k;
    }
  }
  std::printf("v_L over the track: LAMMPS %.6f, engine %.6f\n", lammps.mean_velocity(),
              engine.mean_velocity());
  EXPECT_NEAR(lammps.mean_velocity(), engine.mean_velocity(), 1e-3);
  fs::remove_all(dir);
}

// Two intruders alone, 3.04 apart, held with the repulsion (R = 4, k_r = 20: F ~ 19, a push of
// ~0.01 over the hold) and a tether at their height, then released with masses 4 and 16.
TEST(LammpsExport, TetherAndRepulsionMatchTheEngine) {
  if (!have_lmp()) GTEST_SKIP() << "lmp is not on PATH";
  ParticleStore p;
  const std::size_t a = p.add_sphere({3.0, 5.0, 5.0}, 2.0, kIntruderType);
  const std::size_t b = p.add_sphere({6.0, 5.5, 5.0}, 2.0, kIntruderType);
  p.velocity()[a] = {0.1, 0.0, 0.0};
  const Box box = Box::chute(10.0, 10.0);
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  IntruderProtocolSettings protocol;
  protocol.start_time = 0.01;
  protocol.start_hold_time = 0.1;
  protocol.track_time = 0.05;
  protocol.sample_interval = 0.05;
  protocol.tether_height = 0.25;  // above base_top = 5
  protocol.tether_stiffness = 50.0;
  protocol.repulsion_range = 4.0;
  protocol.repulsion_stiffness = 20.0;
  protocol.masses = {4.0, 16.0};
  const double base_top = 5.0;
  const fs::path dir = scratch("hold");
  export_lammps((dir / "in.hold").string(), p, box, {s, {a, b}, base_top, protocol}, {});
  ASSERT_TRUE(run_lmp(dir, "in.hold"));
  const auto frames = read_lammps_dump((dir / "intruders.0.dump").string());
  ASSERT_EQ(frames.size(), 2U);

  Simulation sim(p, box, s);
  sim.set_incline(testing::degrees(30.0));
  sim.run(100);
  sim.set_incline(testing::degrees(25.0));
  sim.set_external_force(IntruderHold({a, b}, {base_top + 0.25, 50.0, 4.0, 20.0}));
  sim.run(1000);
  const double distance_at_release =
      norm(sim.box().minimum_image(sim.particles().position()[b] - sim.particles().position()[a]));
  sim.set_external_force({});
  sim.particles().set_mass(a, 4.0);
  sim.particles().set_mass(b, 16.0);
  // LAMMPS recomputes the forces when a run starts, so the half kick after the tether comes on
  // sees it, the engine's not: dt/2 F/m ~ 8e-5 in v_y (F ~ 12.5), ~8e-6 in y after the hold.
  const double tolerance = 2e-5;
  const std::vector<std::int64_t> ids{1, 2};
  const TrajectoryRecorder lammps = trajectories_from_lammps_dump(frames, ids, 1e-4, base_top);
  EXPECT_NEAR(lammps.y(0, 0), sim.particles().position()[a].y - base_top, tolerance);
  EXPECT_NEAR(lammps.y(0, 1), sim.particles().position()[b].y - base_top, tolerance);
  sim.run(500);
  const LammpsDumpFrame& end = frames[1];
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec3 x = sim.box().wrap(sim.particles().position()[k]);
    EXPECT_NEAR(end.coordinate(end.atom(static_cast<std::int64_t>(k) + 1), 1), x.y, tolerance) << k;
  }
  std::printf("separation at release %.6f (from 3.041); y at the end %.9f %.9f\n",
              distance_at_release, sim.particles().position()[a].y,
              sim.particles().position()[b].y);
  EXPECT_GT(distance_at_release, 3.05);  // the repulsion pushed them apart
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace segrheo::dem

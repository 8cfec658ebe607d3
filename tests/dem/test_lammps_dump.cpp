// LAMMPS dump files: a snapshot reads back exactly (%.17g), the reader finds
// columns by name in any order with scaled or unwrapped coordinates over several frames, names the
// file and line of malformed input, and frames become a TrajectoryRecorder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/io/lammps_dump.hpp"

namespace segrheo::dem {
namespace {

Simulation small_chute() {
  testing::ChuteScene scene = testing::tiny_chute(6.0, 3, 5);
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  Simulation sim(std::move(scene.particles), scene.box, s);
  sim.run(50);
  return sim;
}

TEST(LammpsDump, SnapshotReadsBackExactly) {
  const Simulation sim = small_chute();
  std::stringstream text;
  write_lammps_dump_frame(text, sim);
  const auto frames = read_lammps_dump(text, "snapshot");
  ASSERT_EQ(frames.size(), 1U);
  const LammpsDumpFrame& f = frames[0];
  const ParticleStore& p = sim.particles();
  EXPECT_EQ(f.timestep, 50);
  EXPECT_EQ(f.boundary[0], "pp");
  EXPECT_EQ(f.boundary[1], "ff");
  EXPECT_EQ(f.boundary[2], "pp");
  EXPECT_EQ(f.lo[0], 0.0);
  EXPECT_EQ(f.hi[0], 6.0);
  EXPECT_EQ(f.hi[2], 6.0);
  const std::vector<std::string> columns{"id", "type", "radius", "x", "y", "z", "vx", "vy", "vz"};
  EXPECT_EQ(f.columns, columns);
  ASSERT_EQ(f.atoms(), p.size());
  double y_lo = 1e300, y_hi = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t a = f.atom(static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(a, i);
    EXPECT_EQ(f.value(a, 1), p.type()[i] + 1);
    EXPECT_EQ(f.value(a, 2), p.radius()[i]);
    const Vec3 x = sim.box().wrap(p.position()[i]);
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(f.coordinate(a, axis), x[axis]) << i;
    EXPECT_EQ(f.value(a, 6), p.velocity()[i].x);
    EXPECT_EQ(f.value(a, 7), p.velocity()[i].y);
    EXPECT_EQ(f.value(a, 8), p.velocity()[i].z);
    y_lo = std::min(y_lo, x.y - p.radius()[i]);
    y_hi = std::max(y_hi, x.y + p.radius()[i]);
  }
  EXPECT_EQ(f.lo[1], y_lo);  // the open axis: the extent of the grains
  EXPECT_EQ(f.hi[1], y_hi);

  // The file writer: the same text, and no temporary left behind.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("segrheo_dump_" + std::to_string(::getpid()) + ".dump"))
                               .string();
  write_lammps_dump(path, sim);
  std::ifstream in(path);
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_EQ(file.str(), text.str());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(read_lammps_dump(path).size(), 1U);
  std::filesystem::remove(path);
}

// Two frames as LAMMPS writes them with `dump_modify time yes` (ITEM: TIME), columns in another
// order, ids unsorted, x scaled, y unwrapped, z missing.
constexpr const char* kTwoFrames =
    "ITEM: TIME\n0.5\nITEM: TIMESTEP\n5000\nITEM: NUMBER OF ATOMS\n3\n"
    "ITEM: BOX BOUNDS pp mm pp\n0 10\n-1 7.5\n0 4\n"
    "ITEM: ATOMS yu id xs type\n"
    "3.25 7 0.5 4\n"
    "1.5 2 0.25 1\n"
    "-0.75 3 1e-1 1\n"
    "\n"
    "ITEM: TIME\n1.0\nITEM: TIMESTEP\n10000\nITEM: NUMBER OF ATOMS\n3\n"
    "ITEM: BOX BOUNDS pp mm pp\n0 10\n-1 7.5\n0 4\n"
    "ITEM: ATOMS yu id xs type\n"
    "1.75 3 0.2 1\n"
    "4.25 7 0.5 4\n"
    "2.0 2 0.3 1\n";

TEST(LammpsDump, ColumnsByNameFramesAndScaledCoordinates) {
  std::istringstream in(kTwoFrames);
  const auto frames = read_lammps_dump(in, "two.dump");
  ASSERT_EQ(frames.size(), 2U);
  const LammpsDumpFrame& f = frames[0];
  EXPECT_EQ(f.timestep, 5000);
  EXPECT_EQ(f.boundary[1], "mm");
  EXPECT_EQ(f.ids, (std::vector<std::int64_t>{2, 3, 7}));
  EXPECT_EQ(f.column("type"), 3);
  EXPECT_EQ(f.column("vx"), -1);
  EXPECT_EQ(f.value(f.atom(7), 3), 4.0);
  EXPECT_DOUBLE_EQ(f.coordinate(f.atom(7), 0), 5.0);  // xs 0.5 of [0, 10]
  EXPECT_DOUBLE_EQ(f.coordinate(f.atom(3), 0), 1.0);
  EXPECT_EQ(f.coordinate(f.atom(3), 1), -0.75);  // yu as is
  EXPECT_THROW((void)f.coordinate(0, 2), std::out_of_range);
  EXPECT_THROW((void)f.atom(4), std::out_of_range);
  EXPECT_EQ(frames[1].timestep, 10000);
  EXPECT_EQ(frames[1].coordinate(frames[1].atom(2), 1), 2.0);
}

TEST(LammpsDump, TrajectoriesFromFrames) {
  std::istringstream in(kTwoFrames);
  const auto frames = read_lammps_dump(in, "two.dump");
  const std::vector<std::int64_t> ids{7, 3};
  const TrajectoryRecorder t = trajectories_from_lammps_dump(frames, ids, 1e-4, 0.25);
  ASSERT_EQ(t.frames(), 2U);
  EXPECT_EQ(t.ids()[0], 6U);  // ours = LAMMPS id - 1
  EXPECT_EQ(t.ids()[1], 2U);
  EXPECT_DOUBLE_EQ(t.times()[0], 0.5);
  EXPECT_DOUBLE_EQ(t.times()[1], 1.0);
  EXPECT_DOUBLE_EQ(t.y(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(t.y(1, 0), 4.0);
  EXPECT_DOUBLE_EQ(t.y(0, 1), -1.0);
  EXPECT_DOUBLE_EQ(t.y(1, 1), 1.5);
  EXPECT_DOUBLE_EQ(t.mean_velocity(), (1.0 + 2.5) / 2.0 / 0.5);
  const std::vector<std::int64_t> absent{7, 5};
  EXPECT_THROW((void)trajectories_from_lammps_dump(frames, absent, 1e-4, 0.0), std::runtime_error);
  EXPECT_THROW((void)trajectories_from_lammps_dump(frames, {}, 1e-4, 0.0), std::invalid_argument);
  EXPECT_THROW((void)trajectories_from_lammps_dump(frames, ids, 0.0, 0.0), std::invalid_argument);
}

// The reader's error for `text`, which must name the file and the line.
std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)read_lammps_dump(in, "bad.dump");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(LammpsDump, MalformedInputNamesFileAndLine) {
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n";
  const std::string box = "ITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n0 1\n";
  const std::string good = head + box + "ITEM: ATOMS id type y\n1 1 0.5\n2 1 0.25\n";
  EXPECT_EQ(error_of(good), "no error");
  const auto expect_at = [](const std::string& text, const std::string& where,
                            const std::string& what) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind(where, 0), 0U) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect_at("ITEM: TIMESTEPS\n0\n", "bad.dump:1:", "ITEM: TIMESTEP");
  expect_at("ITEM: TIMESTEP\nzero\n", "bad.dump:2:", "timestep");
  expect_at(head + box + "ITEM: ATOMS id type y\n1 1 0.5\n2 1\n",
            "bad.dump:11:", "expected 3 values");
  expect_at(head + box + "ITEM: ATOMS id type y\n1 1 0.5\n2 1 0.2x5\n", "bad.dump:11:", "0.2x5");
  expect_at(head + box + "ITEM: ATOMS id type y\n1 1 0.5\n", "bad.dump:10:", "ends");
  expect_at(head + box + "ITEM: ATOMS id type y\n1 1 0.5\n1 1 0.25\n",
            "bad.dump:11:", "appears twice");
  expect_at(head + box + "ITEM: ATOMS type y\n1 0.5\n1 0.25\n", "bad.dump:9:", "\"id\"");
  expect_at(head + "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 1 0\n", "bad.dump:5:", "triclinic");
  expect_at(head + "ITEM: BOX BOUNDS pp ff pp\n0 1\n0\n", "bad.dump:7:", "lo hi");
  expect_at(good + "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n", "bad.dump:14:", "ends");
  EXPECT_THROW((void)read_lammps_dump("/nonexistent/segrheo.dump"), std::runtime_error);
}

}  // namespace
}  // namespace segrheo::dem

// Checkpoint and resume: a run split in two with a checkpoint in between is bit for bit the
// uninterrupted run (one thread), including forces, torques, shear histories and the list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/io/checkpoint.hpp"

namespace segrheo::dem {
namespace {

SimulationSettings chute_settings() {
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  return s;
}

// 286 grains; by step 35000 (t = 3.5) the layer has collapsed onto the base and shears.
Simulation chute() {
  testing::ChuteScene scene = testing::tiny_chute(6.0, 10, 9);
  // One intruder-like heavy grain, so that a non-default mass is saved and restored too.
  scene.particles.set_mass(scene.particles.size() - 1, 6.5);
  return {std::move(scene.particles), scene.box, chute_settings()};
}

template <class T>
bool same_bits(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

void expect_identical(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  const ParticleStore& p = a.particles();
  const ParticleStore& q = b.particles();
  EXPECT_TRUE(same_bits(p.position(), q.position()));
  EXPECT_TRUE(same_bits(p.velocity(), q.velocity()));
  EXPECT_TRUE(same_bits(p.angular_velocity(), q.angular_velocity()));
  EXPECT_TRUE(same_bits(p.force(), q.force()));
  EXPECT_TRUE(same_bits(p.torque(), q.torque()));
  EXPECT_TRUE(same_bits(p.mass(), q.mass()));
  EXPECT_TRUE(same_bits(p.id(), q.id()));  // the grains' order in memory after the sorts
  EXPECT_TRUE(same_bits(a.neighbours().partners(), b.neighbours().partners()));
  EXPECT_TRUE(same_bits(a.history().shear(), b.history().shear()));
  EXPECT_EQ(a.neighbours().builds(), b.neighbours().builds());
}

TEST(Checkpoint, ResumedRunIsBitIdenticalToTheUninterruptedOne) {
  Simulation whole = chute();
  whole.run(37000);

  Simulation first = chute();
  first.run(35000);
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, first);
  Simulation second = read_checkpoint(file, chute_settings());
  expect_identical(first, second);
  const std::int64_t builds_at_checkpoint = second.neighbours().builds();
  second.run(2000);

  EXPECT_GT(whole.history().nonzero_entries(), 80u);  // many sliding or sticking contacts
  EXPECT_GT(second.neighbours().builds(), builds_at_checkpoint);  // rebuilt after the restart
  // The checkpoint holds sorted grains (SimulationSettings::sort_every), and the resumed run sorts
  // again: at least one sort between checkpoint and end.
  EXPECT_FALSE(std::is_sorted(first.particles().id().begin(), first.particles().id().end()));
  EXPECT_GE(second.neighbours().builds() / chute_settings().sort_every,
            builds_at_checkpoint / chute_settings().sort_every + 1);
  expect_identical(whole, second);
}

TEST(Checkpoint, RoundTripsThroughAFile) {
  Simulation sim = chute();
  sim.run(200);
  const auto path = std::filesystem::temp_directory_path() / "segrheo_dem_checkpoint_test.bin";
  write_checkpoint(path.string(), sim);
  Simulation back = read_checkpoint(path.string(), chute_settings());
  std::filesystem::remove(path);
  expect_identical(sim, back);
  sim.run(100);
  back.run(100);
  expect_identical(sim, back);
}

TEST(Checkpoint, RefusesOtherSettingsAndDamagedFiles) {
  Simulation sim = chute();
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, sim);
  const std::string bytes = file.str();

  SimulationSettings other = chute_settings();
  other.dt = 2e-4;
  std::stringstream a(bytes);
  EXPECT_THROW((void)read_checkpoint(a, other), std::runtime_error);

  std::stringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW((void)read_checkpoint(truncated, chute_settings()), std::runtime_error);

  std::string garbled = bytes;
  garbled[3] = 'x';
  std::stringstream b(garbled);
  EXPECT_THROW((void)read_checkpoint(b, chute_settings()), std::runtime_error);
}

// A version 1 file (before grains were sorted: no ids) is still read, with id = index, so that a
// calibration run checkpointed by an older segrheo can be continued; ids that are not a
// permutation are refused.
TEST(Checkpoint, ReadsVersionOneFilesAndRefusesBadIds) {
  Simulation sim = chute();  // not run: every id is its index
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, sim);
  const std::string bytes = file.str();
  const std::size_t n = sim.particles().size();
  // Header to N: magic 16, version and byte-order marker 8, step 8, dt/skin/incline 24, lengths
  // 24, periodic 3, N 8; then per grain 5 Vec3, 3 doubles, an int and a byte; then the ids.
  const std::size_t ids_at = 91 + n * (5 * 24 + 3 * 8 + 4 + 1);
  std::string v1 = bytes.substr(0, ids_at) + bytes.substr(ids_at + 8 * n);
  const std::uint32_t one = 1;
  std::memcpy(v1.data() + 16, &one, sizeof one);
  std::stringstream old(v1);
  const Simulation restored = read_checkpoint(old, chute_settings());
  expect_identical(sim, restored);

  std::string duplicated = bytes;  // grain 1 given grain 0's id
  std::memcpy(duplicated.data() + ids_at + 8, bytes.data() + ids_at, 8);
  std::stringstream bad(duplicated);
  EXPECT_THROW((void)read_checkpoint(bad, chute_settings()), std::runtime_error);
}

}  // namespace
}  // namespace segrheo::dem

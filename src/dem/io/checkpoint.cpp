#include "segrheo/dem/io/checkpoint.hpp"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace segrheo::dem {
namespace {

constexpr char kMagic[16] = {'S', 'E', 'G', 'R', 'H', 'E', 'O', '-',
                             'D', 'E', 'M', '-', 'C', 'K', 'P', 'T'};
constexpr char kEnd[4] = {'E', 'N', 'D', '.'};
// Version 2 added the grains' ids (a sort reorders them, particle_store.hpp); a version 1 file,
// written before grains were ever sorted, has id = index.
constexpr std::uint32_t kVersion = 2;
constexpr std::uint32_t kByteOrder = 0x01020304;
static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_trivially_copyable_v<Vec3>);

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(values.data()),
               static_cast<std::streamsize>(values.size_bytes()));
  }
  void bytes(const char* data, std::size_t n) { out_.write(data, static_cast<std::streamsize>(n)); }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}
  template <class T>
  T value() {
    T v{};
    read(reinterpret_cast<char*>(&v), sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> array(std::size_t n) {
    std::vector<T> v(n);
    read(reinterpret_cast<char*>(v.data()), n * sizeof(T));
    return v;
  }
  void read(char* data, std::size_t n) {
    in_.read(data, static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in_.gcount()) != n) fail("truncated");
  }
  [[noreturn]] static void fail(const std::string& what) {
    throw std::runtime_error("checkpoint: " + what);
  }

 private:
  std::istream& in_;
};

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void require_same(double saved, double given, const char* name) {
  if (!same_bits(saved, given)) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "%s = %.17g in the checkpoint but %.17g in the settings",
                  name, saved, given);
    Reader::fail(buffer);
  }
}

}  // namespace

void write_checkpoint(std::ostream& out, const Simulation& simulation) {
  Writer w(out);
  const ParticleStore& p = simulation.particles();
  const NeighbourList& list = simulation.neighbours();
  const Box& box = simulation.box();
  w.bytes(kMagic, sizeof kMagic);
  w.value(kVersion);
  w.value(kByteOrder);
  w.value(static_cast<std::int64_t>(simulation.step_count()));
  w.value(simulation.settings().dt);
  w.value(simulation.settings().skin);
  w.value(simulation.settings().incline);
  for (int a = 0; a < 3; ++a) w.value(box.length(a));
  for (int a = 0; a < 3; ++a) w.value(static_cast<std::uint8_t>(box.periodic(a) ? 1 : 0));
  w.value(static_cast<std::uint64_t>(p.size()));
  w.array(p.position());
  w.array(p.velocity());
  w.array(p.angular_velocity());
  w.array(p.force());
  w.array(p.torque());
  w.array(p.radius());
  w.array(p.mass());
  w.array(p.inertia());
  w.array(p.type());
  w.array(p.frozen());
  std::vector<std::uint64_t> ids(p.id().begin(), p.id().end());
  w.array(std::span<const std::uint64_t>(ids));
  w.value(static_cast<std::int64_t>(list.builds()));
  w.array(list.offsets());
  w.value(static_cast<std::uint64_t>(list.pairs()));
  w.array(list.partners());
  w.array(list.reference_positions());
  w.array(simulation.history().shear());
  w.bytes(kEnd, sizeof kEnd);
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

void write_checkpoint(const std::string& path, const Simulation& simulation) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("checkpoint: cannot open " + temporary);
    write_checkpoint(out, simulation);
    out.close();
    if (!out) throw std::runtime_error("checkpoint: write failed: " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("checkpoint: cannot rename " + temporary + " to " + path);
  }
}

Simulation CheckpointReader::read(std::istream& in, const SimulationSettings& settings) {
  Reader r(in);
  char magic[sizeof kMagic];
  r.read(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) Reader::fail("not a segrheo DEM checkpoint");
  const auto version = r.value<std::uint32_t>();
  if (version != 1 && version != kVersion) Reader::fail("unsupported version");
  if (r.value<std::uint32_t>() != kByteOrder) Reader::fail("written with another byte order");
  const auto step = r.value<std::int64_t>();
  require_same(r.value<double>(), settings.dt, "dt");
  require_same(r.value<double>(), settings.skin, "skin");
  require_same(r.value<double>(), settings.incline, "incline");
  Vec3 lengths;
  for (int a = 0; a < 3; ++a) lengths[a] = r.value<double>();
  std::array<bool, 3> periodic{};
  for (auto& flag : periodic) flag = r.value<std::uint8_t>() != 0;
  const Box box(lengths, periodic);

  const auto n = static_cast<std::size_t>(r.value<std::uint64_t>());
  if (n > (std::size_t{1} << 31)) Reader::fail("implausible number of particles");
  const auto position = r.array<Vec3>(n);
  const auto velocity = r.array<Vec3>(n);
  const auto omega = r.array<Vec3>(n);
  const auto force = r.array<Vec3>(n);
  const auto torque = r.array<Vec3>(n);
  const auto radius = r.array<double>(n);
  const auto mass = r.array<double>(n);
  const auto inertia = r.array<double>(n);
  const auto type = r.array<int>(n);
  const auto frozen = r.array<std::uint8_t>(n);
  const auto saved_ids = version >= 2 ? r.array<std::uint64_t>(n) : std::vector<std::uint64_t>{};

  // Rebuilt through the public interface; the radius round-trips exactly (d = 2r, r = d/2), and
  // set_mass recomputes the inertia as the original did, which is checked bit for bit.
  ParticleStore particles;
  for (std::size_t i = 0; i < n; ++i) {
    particles.add_sphere(position[i], 2.0 * radius[i], type[i], frozen[i] != 0);
    particles.set_mass(i, mass[i]);
    if (!same_bits(particles.inertia()[i], inertia[i])) {
      Reader::fail("inconsistent moment of inertia of particle " + std::to_string(i));
    }
    particles.velocity()[i] = velocity[i];
    particles.angular_velocity()[i] = omega[i];
    particles.force()[i] = force[i];
    particles.torque()[i] = torque[i];
  }
  if (version >= 2) {
    try {
      particles.set_ids(std::vector<std::size_t>(saved_ids.begin(), saved_ids.end()));
    } catch (const std::invalid_argument& e) {
      Reader::fail(e.what());
    }
  }

  const auto builds = r.value<std::int64_t>();
  auto offsets = r.array<int>(n + 1);
  const auto pairs = static_cast<std::size_t>(r.value<std::uint64_t>());
  if (pairs > (std::size_t{1} << 34)) Reader::fail("implausible number of pairs");
  auto partners = r.array<int>(pairs);
  auto reference = r.array<Vec3>(n);
  auto shear = r.array<Vec3>(pairs);
  char end[sizeof kEnd];
  r.read(end, sizeof end);
  if (std::memcmp(end, kEnd, sizeof kEnd) != 0) Reader::fail("missing end marker");

  Simulation simulation(std::move(particles), box, settings, Simulation::Restored{});
  try {
    simulation.list_.restore(std::move(offsets), std::move(partners), std::move(reference), builds);
    simulation.history_.restore(simulation.list_, std::move(shear));
  } catch (const std::invalid_argument& e) {
    Reader::fail(e.what());
  }
  simulation.step_ = step;
  return simulation;
}

Simulation read_checkpoint(std::istream& in, const SimulationSettings& settings) {
  return CheckpointReader::read(in, settings);
}

Simulation read_checkpoint(const std::string& path, const SimulationSettings& settings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint: cannot open " + path);
  return CheckpointReader::read(in, settings);
}

}  // namespace segrheo::dem

#include "segrheo/dem/io/lammps_dump.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "whole_file.hpp"

namespace segrheo::dem {
namespace {

constexpr char kAxes[3] = {'x', 'y', 'z'};

// The lines of a dump file with their numbers, for error messages "file:line: what".
class Lines {
 public:
  Lines(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  // The next line (a trailing '\r' of a DOS file removed); false at the end of the file.
  bool next() {
    if (!std::getline(in_, line_)) return false;
    ++number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    return true;
  }
  // The next line, which must exist: a file may not end inside a frame.
  const std::string& require(const char* what) {
    if (!next()) fail(std::string("the file ends where ") + what + " was expected");
    return line_;
  }
  [[nodiscard]] const std::string& line() const { return line_; }
  [[nodiscard]] std::size_t number() const { return number_; }
  [[noreturn]] void fail(const std::string& what) const { fail_at(number_, what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw std::runtime_error(name_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  std::istream& in_;
  const std::string& name_;
  std::string line_;
  std::size_t number_ = 0;
};

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

bool blank(std::string_view s) { return tokens(s).empty(); }

template <class T>
T parse_number(std::string_view token, const Lines& lines, const char* what) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars takes no '+'
  T value{};
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc{} || end != token.data() + token.size()) {
    lines.fail(std::string("cannot read ") + what + " from \"" + std::string(token) + "\"");
  }
  return value;
}

// One value line of a single number (the timestep, the number of atoms).
template <class T>
T single_number(Lines& lines, const char* what) {
  const auto t = tokens(lines.require(what));
  if (t.size() != 1) lines.fail(std::string("expected ") + what + " alone on the line");
  return parse_number<T>(t[0], lines, what);
}

// "ITEM: NAME ...": the words after "ITEM:", or an error naming what was expected.
std::vector<std::string_view> item(Lines& lines, std::string_view expected) {
  auto t = tokens(lines.line());
  if (t.empty() || t[0] != "ITEM:") {
    lines.fail("expected \"ITEM: " + std::string(expected) + "\", found \"" + lines.line() + "\"");
  }
  t.erase(t.begin());
  return t;
}

bool starts_with(const std::vector<std::string_view>& words, std::initializer_list<const char*> w) {
  if (words.size() < w.size()) return false;
  std::size_t k = 0;
  for (const char* word : w) {
    if (words[k++] != word) return false;
  }
  return true;
}

LammpsDumpFrame read_frame(Lines& lines) {
  LammpsDumpFrame frame;
  // LAMMPS writes ITEM: UNITS and ITEM: TIME ahead of the timestep with `dump_modify units yes`
  // and `time yes`: their values are not needed here.
  for (;;) {
    const auto words = item(lines, "TIMESTEP");
    if (starts_with(words, {"UNITS"}) || starts_with(words, {"TIME"})) {
      lines.require("the value of the ITEM");
      lines.require("ITEM: TIMESTEP");
      continue;
    }
    if (words.size() != 1 || words[0] != "TIMESTEP") {
      lines.fail("expected \"ITEM: TIMESTEP\", found \"" + lines.line() + "\"");
    }
    break;
  }
  frame.timestep = single_number<std::int64_t>(lines, "the timestep");

  lines.require("ITEM: NUMBER OF ATOMS");
  if (const auto words = item(lines, "NUMBER OF ATOMS");
      words.size() != 3 || !starts_with(words, {"NUMBER", "OF", "ATOMS"})) {
    lines.fail("expected \"ITEM: NUMBER OF ATOMS\", found \"" + lines.line() + "\"");
  }
  const auto n = single_number<std::int64_t>(lines, "the number of atoms");
  if (n < 0) lines.fail("a negative number of atoms");

  lines.require("ITEM: BOX BOUNDS");
  const auto box = item(lines, "BOX BOUNDS");
  if (!starts_with(box, {"BOX", "BOUNDS"})) {
    lines.fail("expected \"ITEM: BOX BOUNDS\", found \"" + lines.line() + "\"");
  }
  if (box.size() > 2 && box[2] == "xy") lines.fail("triclinic boxes are not supported");
  if (box.size() == 5) {
    for (int a = 0; a < 3; ++a) frame.boundary[static_cast<std::size_t>(a)] = box[2 + a];
  } else if (box.size() != 2) {
    lines.fail("expected three boundary flags after BOX BOUNDS");
  }
  for (int a = 0; a < 3; ++a) {
    const auto t = tokens(lines.require("the box bounds"));
    if (t.size() != 2)
      lines.fail("expected \"lo hi\" of the box along " + std::string(1, kAxes[a]));
    frame.lo[static_cast<std::size_t>(a)] = parse_number<double>(t[0], lines, "a box bound");
    frame.hi[static_cast<std::size_t>(a)] = parse_number<double>(t[1], lines, "a box bound");
  }

  lines.require("ITEM: ATOMS");
  const auto header = item(lines, "ATOMS");
  if (header.size() < 2 || header[0] != "ATOMS") {
    lines.fail("expected \"ITEM: ATOMS\" and the column names, found \"" + lines.line() + "\"");
  }
  for (std::size_t c = 1; c < header.size(); ++c) {
    const std::string name(header[c]);
    if (std::find(frame.columns.begin(), frame.columns.end(), name) != frame.columns.end()) {
      lines.fail("column \"" + name + "\" appears twice");
    }
    frame.columns.push_back(name);
  }
  const int id_column = frame.column("id");
  if (id_column < 0) lines.fail("the atoms have no \"id\" column");
  const std::size_t columns = frame.columns.size();

  const auto atoms = static_cast<std::size_t>(n);
  std::vector<std::int64_t> ids(atoms);
  std::vector<double> values(atoms * columns);
  std::vector<std::size_t> line_of(atoms);
  for (std::size_t a = 0; a < atoms; ++a) {
    const auto t = tokens(lines.require("an atom line"));
    if (t.size() != columns) {
      lines.fail("expected " + std::to_string(columns) + " values on the atom line, found " +
                 std::to_string(t.size()));
    }
    line_of[a] = lines.number();
    for (std::size_t c = 0; c < columns; ++c) {
      if (static_cast<int>(c) == id_column) {
        ids[a] = parse_number<std::int64_t>(t[c], lines, "an atom id");
        values[a * columns + c] = static_cast<double>(ids[a]);
      } else {
        values[a * columns + c] = parse_number<double>(t[c], lines, "a value");
      }
    }
  }

  std::vector<std::size_t> order(atoms);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  frame.ids.reserve(atoms);
  frame.values.reserve(atoms * columns);
  for (std::size_t k = 0; k < atoms; ++k) {
    const std::size_t a = order[k];
    if (k > 0 && ids[a] == frame.ids.back()) {
      lines.fail_at(std::max(line_of[a], line_of[order[k - 1]]),
                    "atom id " + std::to_string(ids[a]) + " appears twice in the frame");
    }
    frame.ids.push_back(ids[a]);
    frame.values.insert(frame.values.end(),
                        values.begin() + static_cast<std::ptrdiff_t>(a * columns),
                        values.begin() + static_cast<std::ptrdiff_t>((a + 1) * columns));
  }
  return frame;
}

}  // namespace

int LammpsDumpFrame::column(std::string_view name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

std::size_t LammpsDumpFrame::atom(std::int64_t id) const {
  const auto it = std::lower_bound(ids.begin(), ids.end(), id);
  if (it == ids.end() || *it != id) {
    throw std::out_of_range("LammpsDumpFrame: no atom " + std::to_string(id) + " at timestep " +
                            std::to_string(timestep));
  }
  return static_cast<std::size_t>(it - ids.begin());
}

double LammpsDumpFrame::coordinate(std::size_t a, int axis) const {
  const auto u = static_cast<std::size_t>(axis);
  const std::string letter(1, kAxes[u]);
  if (const int c = column(letter); c >= 0) return value(a, static_cast<std::size_t>(c));
  if (const int c = column(letter + "u"); c >= 0) return value(a, static_cast<std::size_t>(c));
  for (const char* scaled : {"s", "su"}) {
    if (const int c = column(letter + scaled); c >= 0) {
      return lo[u] + value(a, static_cast<std::size_t>(c)) * (hi[u] - lo[u]);
    }
  }
  throw std::out_of_range("LammpsDumpFrame: no " + letter + ", " + letter + "u, " + letter +
                          "s or " + letter + "su column");
}

void write_lammps_dump_frame(std::ostream& out, const Simulation& simulation) {
  const ParticleStore& p = simulation.particles();
  const Box& box = simulation.box();
  const auto x = p.position();
  const auto r = p.radius();
  std::array<double, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const auto u = static_cast<std::size_t>(a);
    if (box.periodic(a)) {
      hi[u] = box.length(a);
      continue;
    }
    // An open axis has no box: the extent of the grains, surfaces included.
    if (p.empty()) continue;
    lo[u] = std::numeric_limits<double>::infinity();
    hi[u] = -lo[u];
    for (std::size_t i = 0; i < p.size(); ++i) {
      lo[u] = std::min(lo[u], x[i][a] - r[i]);
      hi[u] = std::max(hi[u], x[i][a] + r[i]);
    }
  }
  const auto flag = [&](int a) { return box.periodic(a) ? "pp" : "ff"; };
  const std::streamsize precision = out.precision();
  out << std::setprecision(17);
  out << "ITEM: TIMESTEP\n"
      << simulation.step_count() << "\nITEM: NUMBER OF ATOMS\n"
      << p.size() << "\nITEM: BOX BOUNDS " << flag(0) << ' ' << flag(1) << ' ' << flag(2) << '\n';
  for (std::size_t a = 0; a < 3; ++a) out << lo[a] << ' ' << hi[a] << '\n';
  out << "ITEM: ATOMS id type radius x y z vx vy vz\n";
  const auto v = p.velocity();
  const auto type = p.type();
  // In id order, with LAMMPS id = our id + 1, so that a viewer follows each grain from frame to
  // frame although the simulation reorders them in memory.
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = p.index_of(id);
    const Vec3 w = box.wrap(x[i]);
    out << id + 1 << ' ' << type[i] + 1 << ' ' << r[i] << ' ' << w.x << ' ' << w.y << ' ' << w.z
        << ' ' << v[i].x << ' ' << v[i].y << ' ' << v[i].z << '\n';
  }
  out.precision(precision);
}

void write_lammps_dump(const std::string& path, const Simulation& simulation) {
  detail::write_whole_file(path, "LAMMPS dump",
                           [&](std::ostream& out) { write_lammps_dump_frame(out, simulation); });
}

std::vector<LammpsDumpFrame> read_lammps_dump(std::istream& in, const std::string& name) {
  Lines lines(in, name);
  std::vector<LammpsDumpFrame> frames;
  while (lines.next()) {
    if (blank(lines.line())) continue;
    frames.push_back(read_frame(lines));
  }
  return frames;
}

std::vector<LammpsDumpFrame> read_lammps_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the LAMMPS dump file");
  return read_lammps_dump(in, path);
}

TrajectoryRecorder trajectories_from_lammps_dump(std::span<const LammpsDumpFrame> frames,
                                                 std::span<const std::int64_t> lammps_ids,
                                                 double dt, double base_top) {
  if (lammps_ids.empty()) throw std::invalid_argument("trajectories_from_lammps_dump: no atoms");
  if (!(dt > 0.0)) throw std::invalid_argument("trajectories_from_lammps_dump: dt must be > 0");
  std::vector<std::size_t> ours;
  for (const std::int64_t id : lammps_ids) {
    if (id < 1) throw std::invalid_argument("trajectories_from_lammps_dump: LAMMPS ids are >= 1");
    ours.push_back(static_cast<std::size_t>(id - 1));
  }
  TrajectoryRecorder recorder(std::move(ours));
  std::vector<double> y(lammps_ids.size());
  for (const LammpsDumpFrame& frame : frames) {
    try {
      for (std::size_t k = 0; k < lammps_ids.size(); ++k) {
        y[k] = frame.coordinate(frame.atom(lammps_ids[k]), 1) - base_top;
      }
    } catch (const std::out_of_range& e) {
      throw std::runtime_error(std::string("trajectories_from_lammps_dump: ") + e.what() +
                               " (timestep " + std::to_string(frame.timestep) + ")");
    }
    recorder.record(static_cast<double>(frame.timestep) * dt, y);
  }
  return recorder;
}

}  // namespace segrheo::dem

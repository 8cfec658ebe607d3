// LAMMPS dump files, the text format of `dump custom` (LAMMPS manual, "dump" command), both ways:
// snapshots of a Simulation that OVITO, ParaView or LAMMPS's own tools open, and a reader that
// brings the dumps of a LAMMPS run back into the analysis of trajectory_recorder.hpp.
//
// A frame is
//   ITEM: TIMESTEP            the step number
//   ITEM: NUMBER OF ATOMS     N
//   ITEM: BOX BOUNDS f f f    one "lo hi" line per axis; flags pp (periodic), ff/mm/ss/fs/... (not)
//   ITEM: ATOMS c1 c2 ...     the column names, then N lines of values
// The writer uses the columns id type radius x y z vx vy vz, with LAMMPS's 1-based numbering:
// LAMMPS id = our id + 1, LAMMPS type = our type + 1 (so the chute's small grains are type 1 and
// the base type 2, as in bench/dem_lammps/in.chute). Periodic axes get the bounds [0, L) and
// wrapped positions; an open axis (y of the chute) has no box, so it gets the extent of the grains,
// min(y - r) to max(y + r), under the flags "ff". Values are printed with %.17g, which reads back
// to the same double.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/measure/trajectory_recorder.hpp"

namespace segrheo::dem {

// One frame of a dump file. Atoms are sorted by LAMMPS id (LAMMPS writes them in processor order
// unless `dump_modify sort id`).
struct LammpsDumpFrame {
  std::int64_t timestep = 0;
  std::array<std::string, 3> boundary{"pp", "pp", "pp"};  // the BOX BOUNDS flags per axis
  std::array<double, 3> lo{}, hi{};
  std::vector<std::string> columns;  // as named in the ITEM: ATOMS line, in its order
  std::vector<std::int64_t> ids;     // LAMMPS ids, ascending
  std::vector<double> values;        // atom a, column c at a * columns.size() + c

  [[nodiscard]] std::size_t atoms() const { return ids.size(); }
  // The index of a column, or -1 when the frame has none of that name.
  [[nodiscard]] int column(std::string_view name) const;
  // The index (into ids) of the atom with LAMMPS id `id`; std::out_of_range when it is absent.
  [[nodiscard]] std::size_t atom(std::int64_t id) const;
  [[nodiscard]] double value(std::size_t atom, std::size_t column) const {
    return values[atom * columns.size() + column];
  }
  // The unscaled coordinate of atom `atom` along axis 0, 1 or 2 from the first column there is of
  // x (wrapped), xu (unwrapped), xs or xsu (scaled: lo + s (hi - lo)), and likewise y, z.
  // std::out_of_range when the frame has none of them.
  [[nodiscard]] double coordinate(std::size_t atom, int axis) const;
};

// Writes one frame of `simulation` (timestep = its step count) to `out`.
void write_lammps_dump_frame(std::ostream& out, const Simulation& simulation);
// Writes a dump file of one frame: PATH.tmp first, renamed to PATH when complete, so that a reader
// never sees half a file. std::runtime_error when the file cannot be written.
void write_lammps_dump(const std::string& path, const Simulation& simulation);

// Reads every frame of a dump text file. Columns are located by their header names, in any order;
// an "id" column is required. std::runtime_error naming the file and line on malformed input (a
// missing or unknown ITEM, a number that does not parse, a short or long atom line, a duplicate
// id, a triclinic box, a file that ends inside a frame).
std::vector<LammpsDumpFrame> read_lammps_dump(const std::string& path);
// The same from a stream; `name` is used in the error messages.
std::vector<LammpsDumpFrame> read_lammps_dump(std::istream& in, const std::string& name);

// y(t) of the atoms with the given LAMMPS ids over the frames, as a TrajectoryRecorder whose ids
// are ours (LAMMPS id - 1), with t = timestep dt and y measured from base_top (the protocol's
// convention, intruder_protocol.hpp), so that a LAMMPS run feeds the same analysis as ours
// (mean_velocity, diffusivity.hpp). std::invalid_argument for no ids or dt <= 0;
// std::runtime_error when a frame lacks one of the atoms or a y coordinate.
TrajectoryRecorder trajectories_from_lammps_dump(std::span<const LammpsDumpFrame> frames,
                                                 std::span<const std::int64_t> lammps_ids,
                                                 double dt, double base_top);

}  // namespace segrheo::dem

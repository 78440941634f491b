// ParaView output: VTK XML UnstructuredGrid (.vtu, ASCII) files for particles,
// contacts and walls, and a .pvd collection per kind that lists them with their
// simulated times (so ParaView's time axis is physical time, not the file index).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/io/contact_lines.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::dem::io {

/// Points with radius, velocity, cluster id and particle id; one vertex cell each
/// (ParaView: "Point Gaussian" with scale array "radius_m").
void write_particles_vtu(const std::string& path, const ParticleView& particles);
/// One line cell per contact with the normal force as cell data.
void write_contacts_vtu(const std::string& path, const ContactLines& contacts);
/// One polygon per wall: the wall plane clipped to `domain`; walls missing the box are skipped.
void write_walls_vtu(const std::string& path, std::span<const WallState> walls, const Box& domain);

/// The sheets' triangles: per node displacement, velocity, contact force; per element
/// strain, tension and broken flag of each fibre family slot ("family<k>_...").
void write_sheets_vtu(const std::string& path, const SheetOutput& sheets);

/// Corners of plane ∩ box, ordered around the polygon (empty when they do not meet).
std::vector<Vec3d> clip_plane_to_box(const Vec3d& point, const Vec3d& normal, const Box& box);

/// A .pvd collection rewritten (write-then-rename) after every added frame.
class PvdSeries {
 public:
  explicit PvdSeries(std::string path) : path_(std::move(path)) {}
  /// `file` is relative to the .pvd's directory.
  void add(double time_s, const std::string& file);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time_s;
    std::string file;
  };
  std::string path_;
  std::vector<Entry> entries_;
};

/// The three series of a run in one directory: particles_NNNNNNNN.vtu (+ contacts,
/// walls) and particles.pvd, contacts.pvd, walls.pvd.
class VtuSeriesWriter {
 public:
  VtuSeriesWriter(std::string directory, bool with_contacts);
  void write(std::int64_t step, double time_s, const ParticleView& particles,
             const ContactLines& contacts, std::span<const WallState> walls, const Box& domain,
             const SheetOutput* sheets = nullptr);
  std::size_t frames() const { return particles_.size(); }

 private:
  std::string dir_;
  bool with_contacts_;
  PvdSeries particles_, contacts_, walls_, sheets_;
};

}  // namespace voidspan::dem::io

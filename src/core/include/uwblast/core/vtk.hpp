#pragma once
// ParaView output: XML VTK files (base64 binary inline) and .pvd time-series indexes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "uwblast/core/vec3.hpp"

namespace uwb::checkpoint {
class Writer;
class Reader;
}  // namespace uwb::checkpoint

namespace uwb::vtk {

/// A named data array: float32 or int32 values, `components` per point/cell.
struct Field {
  std::string name;
  int components = 1;
  std::vector<float> f32;
  std::vector<std::int32_t> i32;  // used instead of f32 when non-empty
  static Field scalar(std::string n, std::vector<float> v) {
    return {std::move(n), 1, std::move(v), {}};
  }
  static Field vector(std::string n, const std::vector<Vec3>& v);
  static Field ints(std::string n, std::vector<std::int32_t> v) {
    return {std::move(n), 1, {}, std::move(v)};
  }
};

/// Points with per-point data as an unstructured grid of vertices (.vtu).
void write_points(const std::filesystem::path& path, const std::vector<Vec3>& points,
                  const std::vector<Field>& point_data);

/// Boxes as hexahedra (.vtu, VTK_HEXAHEDRON): centre, orientation (body -> world) and half-edges
/// of each, with per-box (cell) data: ParaView draws the blocks as the cubes they are.
void write_boxes(const std::filesystem::path& path, const std::vector<Vec3>& centres,
                 const std::vector<Quat>& orientations, const std::vector<Vec3>& half_edges,
                 const std::vector<Field>& cell_data);

/// A rectilinear grid (.vtr) with per-cell data; x, y, z are node coordinates.
void write_rectilinear(const std::filesystem::path& path, const std::vector<double>& x,
                       const std::vector<double>& y, const std::vector<double>& z,
                       const std::vector<Field>& cell_data);

/// One rank's piece of a rectilinear grid (.vtr): x, y, z are the piece's node coordinates, `lo`
/// the index of its first node in the whole grid of `whole` cells per axis.
void write_rectilinear_piece(const std::filesystem::path& path, const std::vector<double>& x,
                             const std::vector<double>& y, const std::vector<double>& z,
                             const std::array<int, 3>& lo, const std::array<int, 3>& whole,
                             const std::vector<Field>& cell_data);

/// A piece of a parallel rectilinear grid, for its .pvtr index: file name (relative to the
/// index), first node and cell counts per axis.
struct RectilinearPiece {
  std::string file;
  std::array<int, 3> lo{}, n{};
};

/// The .pvtr index that ParaView opens as one grid of `whole` cells per axis: the pieces and the
/// cell arrays they hold (names, types and components of `fields`; their values are not used).
void write_parallel_rectilinear(const std::filesystem::path& path, const std::array<int, 3>& whole,
                                const std::vector<RectilinearPiece>& pieces,
                                const std::vector<Field>& fields);

/// A .pvd index of a time series; rewritten atomically after every add().
class PvdSeries {
 public:
  PvdSeries() = default;
  /// An empty path keeps the index in memory only (as CsvSeries).
  explicit PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}
  void add(double time, const std::string& file_relative_to_pvd);
  std::size_t size() const { return entries_.size(); }
  /// The frames so far into a checkpoint under `name`, and back.
  void save(checkpoint::Writer& w, const std::string& name) const;
  void load(const checkpoint::Reader& r, const std::string& name);

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
};

std::string base64(const void* data, std::size_t bytes);

}  // namespace uwb::vtk

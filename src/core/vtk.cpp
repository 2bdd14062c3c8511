#include "uwblast/core/vtk.hpp"

#include <fmt/format.h>

#include <cstring>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/output.hpp"

namespace uwb::vtk {

std::string base64(const void* data, std::size_t n) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out += tbl[(v >> 18) & 63], out += tbl[(v >> 12) & 63], out += tbl[(v >> 6) & 63],
        out += tbl[v & 63];
  }
  if (i < n) {
    unsigned v = p[i] << 16;
    if (i + 1 < n) v |= p[i + 1] << 8;
    out += tbl[(v >> 18) & 63], out += tbl[(v >> 12) & 63];
    out += (i + 1 < n) ? tbl[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {
// VTK "binary" inline format: a UInt32 byte count, then the data, base64 encoded together.
template <class T>
std::string encode(const std::vector<T>& v) {
  std::vector<unsigned char> buf(4 + v.size() * sizeof(T));
  const std::uint32_t n = static_cast<std::uint32_t>(v.size() * sizeof(T));
  std::memcpy(buf.data(), &n, 4);
  if (!v.empty()) std::memcpy(buf.data() + 4, v.data(), n);
  return base64(buf.data(), buf.size());
}

std::string data_array(const Field& f, std::size_t expected) {
  const std::size_t n = f.i32.empty() ? f.f32.size() : f.i32.size();
  if (n != expected * static_cast<std::size_t>(f.components))
    throw Error(fmt::format("internal: VTK field '{}' has {} values, expected {}", f.name, n,
                            expected * f.components));
  return fmt::format(
      "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
      "format=\"binary\">{}</DataArray>\n",
      f.i32.empty() ? "Float32" : "Int32", f.name, f.components,
      f.i32.empty() ? encode(f.f32) : encode(f.i32));
}

const char* kHeader =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"LittleEndian\" "
    "header_type=\"UInt32\">\n";
}  // namespace

Field Field::vector(std::string n, const std::vector<Vec3>& v) {
  Field f{std::move(n), 3, {}, {}};
  f.f32.reserve(3 * v.size());
  for (auto& p : v) f.f32.insert(f.f32.end(), {float(p.x), float(p.y), float(p.z)});
  return f;
}

namespace {

/// An unstructured grid: points, cells (connectivity, offsets, types), point and cell data.
void write_unstructured(const std::filesystem::path& path, const std::vector<Vec3>& pts,
                        const std::vector<std::int32_t>& conn,
                        const std::vector<std::int32_t>& offs,
                        const std::vector<std::uint8_t>& types,
                        const std::vector<Field>& point_fields,
                        const std::vector<Field>& cell_fields) {
  const std::size_t n = pts.size(), nc = types.size();
  std::string s = fmt::format(fmt::runtime(kHeader), "UnstructuredGrid");
  s += fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n,
                   nc);
  s += "<PointData>\n";
  for (auto& f : point_fields) s += data_array(f, n);
  s += "</PointData>\n";
  if (!cell_fields.empty()) {
    s += "<CellData>\n";
    for (auto& f : cell_fields) s += data_array(f, nc);
    s += "</CellData>\n";
  }
  s += "<Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (auto& p : pts) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  s += "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" + encode(xyz) +
       "</DataArray>\n</Points>\n<Cells>\n";
  s += "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">" + encode(conn) +
       "</DataArray>\n";
  s += "<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">" + encode(offs) +
       "</DataArray>\n";
  s += "<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">" + encode(types) +
       "</DataArray>\n";
  s += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  output::atomic_write(path, s);
}

}  // namespace

void write_points(const std::filesystem::path& path, const std::vector<Vec3>& pts,
                  const std::vector<Field>& fields) {
  const std::size_t n = pts.size();
  std::vector<std::int32_t> conn(n), offs(n);
  std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  for (std::size_t i = 0; i < n; ++i) conn[i] = std::int32_t(i), offs[i] = std::int32_t(i + 1);
  write_unstructured(path, pts, conn, offs, types, fields, {});
}

void write_boxes(const std::filesystem::path& path, const std::vector<Vec3>& centres,
                 const std::vector<Quat>& orientations, const std::vector<Vec3>& half_edges,
                 const std::vector<Field>& cell_fields) {
  const std::size_t nc = centres.size();
  if (orientations.size() != nc || half_edges.size() != nc)
    throw Error("internal: VTK boxes need one orientation and one size per box");
  std::vector<Vec3> pts;
  pts.reserve(8 * nc);
  std::vector<std::int32_t> conn(8 * nc), offs(nc);
  std::vector<std::uint8_t> types(nc, 12);  // VTK_HEXAHEDRON
  // VTK's corner order: the bottom face (z-) counter-clockwise from (-,-), then the top face.
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (std::size_t c = 0; c < nc; ++c) {
    const Vec3 h = half_edges[c];
    for (int k = 0; k < 8; ++k) {
      const Vec3 body{sx[k % 4] * h.x, sy[k % 4] * h.y, (k < 4 ? -1.0 : 1.0) * h.z};
      pts.push_back(centres[c] + rotate(orientations[c], body));
      conn[8 * c + k] = std::int32_t(8 * c + k);
    }
    offs[c] = std::int32_t(8 * (c + 1));
  }
  write_unstructured(path, pts, conn, offs, types, {}, cell_fields);
}

void write_rectilinear(const std::filesystem::path& path, const std::vector<double>& x,
                       const std::vector<double>& y, const std::vector<double>& z,
                       const std::vector<Field>& fields) {
  const std::array<int, 3> whole{int(x.size()) - 1, int(y.size()) - 1, int(z.size()) - 1};
  write_rectilinear_piece(path, x, y, z, {0, 0, 0}, whole, fields);
}

namespace {
std::string extent(const std::array<int, 3>& lo, const std::array<int, 3>& n) {
  return fmt::format("{} {} {} {} {} {}", lo[0], lo[0] + n[0], lo[1], lo[1] + n[1], lo[2],
                     lo[2] + n[2]);
}
}  // namespace

void write_rectilinear_piece(const std::filesystem::path& path, const std::vector<double>& x,
                             const std::vector<double>& y, const std::vector<double>& z,
                             const std::array<int, 3>& lo, const std::array<int, 3>& whole,
                             const std::vector<Field>& fields) {
  const std::array<int, 3> n{int(x.size()) - 1, int(y.size()) - 1, int(z.size()) - 1};
  const std::size_t nc = std::size_t(n[0]) * n[1] * n[2];
  std::string s = fmt::format(fmt::runtime(kHeader), "RectilinearGrid");
  s += fmt::format("<RectilinearGrid WholeExtent=\"{}\">\n<Piece Extent=\"{}\">\n<CellData>\n",
                   extent({0, 0, 0}, whole), extent(lo, n));
  for (auto& f : fields) s += data_array(f, nc);
  s += "</CellData>\n<Coordinates>\n";
  for (auto* c : {&x, &y, &z})
    s += "<DataArray type=\"Float64\" format=\"binary\">" + encode(*c) + "</DataArray>\n";
  s += "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
  output::atomic_write(path, s);
}

void write_parallel_rectilinear(const std::filesystem::path& path, const std::array<int, 3>& whole,
                                const std::vector<RectilinearPiece>& pieces,
                                const std::vector<Field>& fields) {
  std::string s = fmt::format(fmt::runtime(kHeader), "PRectilinearGrid");
  s += fmt::format("<PRectilinearGrid WholeExtent=\"{}\" GhostLevel=\"0\">\n<PCellData>\n",
                   extent({0, 0, 0}, whole));
  for (auto& f : fields)
    s += fmt::format("<PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n",
                     f.i32.empty() ? "Float32" : "Int32", f.name, f.components);
  s += "</PCellData>\n<PCoordinates>\n";
  for (int d = 0; d < 3; ++d) s += "<PDataArray type=\"Float64\"/>\n";
  s += "</PCoordinates>\n";
  for (auto& p : pieces)
    s += fmt::format("<Piece Extent=\"{}\" Source=\"{}\"/>\n", extent(p.lo, p.n), p.file);
  s += "</PRectilinearGrid>\n</VTKFile>\n";
  output::atomic_write(path, s);
}

void PvdSeries::add(double time, const std::string& file) {
  entries_.emplace_back(time, file);
  if (path_.empty()) return;
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (auto& [t, f] : entries_)
    s += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
  s += "</Collection>\n</VTKFile>\n";
  output::atomic_write(path_, s);
}

void PvdSeries::save(checkpoint::Writer& w, const std::string& name) const {
  std::vector<double> t;
  std::string files;  // one name per line
  for (const auto& [time, file] : entries_) t.push_back(time), files += file + "\n";
  w.put(name + "/time", t);
  w.put(name + "/files", files);
}

void PvdSeries::load(const checkpoint::Reader& r, const std::string& name) {
  std::vector<double> t;
  r.get(name + "/time", t);
  const std::string files = r.str(name + "/files");
  entries_.clear();
  std::size_t from = 0;
  for (double time : t) {
    const std::size_t to = files.find('\n', from);
    if (to == std::string::npos) throw Error("checkpoint: " + name + ": fewer files than times");
    entries_.emplace_back(time, files.substr(from, to - from));
    from = to + 1;
  }
}

}  // namespace uwb::vtk

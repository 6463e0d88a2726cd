#include <bit>
#include <cerrno>
#include <charconv>
#include <chord/app/output_file.hpp>
#include <chord/app/vtk_output.hpp>
#include <chord/app/xml_text.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace chord {
namespace {

constexpr int kVertex = 1;    // VTK_VERTEX
constexpr int kPolyLine = 4;  // VTK_POLY_LINE

/// Numbers as history.csv writes them (12 significant digits), so arrays read back compare
/// equal to its columns.
std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (!std::isfinite(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];  // = printf %.12g = ostream setprecision(12), by the standard
  return std::string(
      buffer, std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, 12).ptr);
}

/// Text written like an ostream, without one: an ostringstream per file and its locale-aware
/// insertions cost more than the file's own numbers.
struct Text {
  std::string s;
  Text& operator<<(const char* t) {
    s += t;
    return *this;
  }
  Text& operator<<(const std::string& t) {
    s += t;
    return *this;
  }
  Text& operator<<(char c) {
    s += c;
    return *this;
  }
  template <class I>
  requires std::is_integral_v<I> Text& operator<<(I v) {
    char b[24];
    const char* end = std::to_chars(b, b + sizeof b, v).ptr;
    s.append(b, static_cast<std::size_t>(end - b));
    return *this;
  }
};

/// One drawn point: initial position and the committed values of its fields.
struct DrawnPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  long node_id = -1;
};

/// Translations (or rotations, `rotations` = true) of node n in a freedom vector, as
/// 3 components (2D: ux uy 0, rotation 0 0 rz).
Eigen::Vector3d node_vector(const Model& model, const Vector& v, int n, bool rotations) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  const int base = model.freedom(n, 0);
  if (base + model.freedoms_per_node() > v.size()) return out;
  if (model.dimension() == 2) {
    if (rotations)
      out.z() = v[base + 2];
    else
      out << v[base], v[base + 1], 0.0;
  } else {
    const int o = rotations ? 3 : 0;
    out << v[base + o], v[base + o + 1], v[base + o + 2];
  }
  return out;
}

/// The binary arrays of a .vtu file, one block after the other as VTK's appended raw data
/// (header_type UInt64: each block is its byte count, then the values, little-endian as
/// this machine). `add` returns the block's offset for the array's `offset` attribute.
class AppendedData {
 public:
  explicit AppendedData(std::string& bytes) : bytes_(bytes) { bytes_.clear(); }
  template <class T>
  std::size_t add(const std::vector<T>& values) {
    const std::size_t offset = bytes_.size();
    const std::uint64_t size = values.size() * sizeof(T);
    bytes_.append(reinterpret_cast<const char*>(&size), sizeof size);
    bytes_.append(reinterpret_cast<const char*>(values.data()), size);
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string& bytes_;
};

/// A DataArray element pointing into the appended data.
void write_array(Text& os, const char* type, const std::string& name, int components,
                 std::size_t offset) {
  os << "        <DataArray type=\"" << type << "\"";
  if (!name.empty()) os << " Name=\"" << xml_escaped(name) << "\"";
  if (components > 1) os << " NumberOfComponents=\"" << components << "\"";
  os << " format=\"appended\" offset=\"" << offset << "\"/>\n";
}

void write_vectors(Text& os, AppendedData& data, const char* name,
                   const std::vector<DrawnPoint>& points, Eigen::Vector3d DrawnPoint::*field) {
  std::vector<double> values;
  values.reserve(3 * points.size());
  for (const DrawnPoint& p : points) {
    const Eigen::Vector3d& x = p.*field;
    values.insert(values.end(), {x.x(), x.y(), x.z()});
  }
  write_array(os, "Float64", name, 3, data.add(values));
}

/// A VTK XML String array: each string as its character codes followed by 0.
void write_strings(Text& os, const std::string& indent, const char* name,
                   const std::vector<std::string>& values) {
  os << indent << "<DataArray type=\"String\" Name=\"" << name << "\" NumberOfTuples=\""
     << values.size() << "\" format=\"ascii\">\n"
     << indent << "  ";
  std::string codes;  // formatted here: an ostream insertion per character costs more
  codes.reserve(values.size() * 40);
  for (const std::string& s : values) {
    for (unsigned char c : s) {
      char text[4];
      codes.append(text, std::to_chars(text, text + sizeof text, static_cast<int>(c)).ptr);
      codes += ' ';
    }
    codes += "0 ";
  }
  os << codes << '\n' << indent << "</DataArray>\n";
}

}  // namespace

VtkSeries::VtkSeries(std::filesystem::path folder, std::string name,
                     std::filesystem::path collection, int segments, bool remove_old)
    : folder_(std::move(folder)),
      name_(std::move(name)),
      collection_(std::move(collection)),
      segments_(std::max(1, segments)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw OutputError("cannot create VTK folder '" + folder_.string() + "': " + ec.message());
  // Files of an earlier run with the same name would look like part of this series.
  if (remove_old)
    for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind(name_ + "_", 0) == 0 && entry.path().extension() == ".vtu")
        std::filesystem::remove(entry.path(), ec);
    }
  const std::filesystem::path base = collection_.parent_path();
  relative_folder_ =
      std::filesystem::relative(folder_, base.empty() ? std::filesystem::current_path() : base, ec)
          .generic_string();
  if (ec || relative_folder_.empty()) relative_folder_ = folder_.generic_string();
  if (remove_old) std::filesystem::remove(collection_, ec);  // made by the first write()
}

void VtkSeries::restore(const std::string& text, int files) {
  files_ = files;
  if (text.empty()) return;
  const std::string closing = "  </Collection>\n</VTKFile>\n";
  if (text.size() < closing.size() ||
      text.compare(text.size() - closing.size(), closing.size(), closing) != 0)
    throw std::runtime_error("checkpoint: the saved ParaView collection is not complete");
  collection_file_.open(collection_, std::ios::out | std::ios::trunc);
  if (!collection_file_) throw OutputError(write_failure(collection_, errno));
  collection_file_ << text;
  collection_file_.flush();
  if (!collection_file_) throw OutputError(write_failure(collection_, errno));
  closing_at_ = static_cast<std::streamoff>(text.size() - closing.size());
}

std::string VtkSeries::collection_text() const {
  if (!collection_file_.is_open()) return {};
  std::ifstream in(collection_, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void VtkSeries::open_collection() {
  collection_file_.open(collection_, std::ios::out | std::ios::trunc);
  if (!collection_file_) throw OutputError(write_failure(collection_, errno));
  collection_file_ << "<?xml version=\"1.0\"?>\n"
                   << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                   << "  <Collection>\n";
  closing_at_ = collection_file_.tellp();
}

void VtkSeries::write_closing() {
  collection_file_ << "  </Collection>\n</VTKFile>\n";
  collection_file_.flush();
  if (!collection_file_) throw OutputError(write_failure(collection_, errno));
}

std::filesystem::path VtkSeries::write(const Model& model, long index, double time_value,
                                       const std::vector<std::pair<std::string, double>>& globals,
                                       const DrawnState& state) {
  static const Vector empty;
  const Vector& U = state.displacements ? *state.displacements : empty;
  std::vector<DrawnPoint> points(static_cast<std::size_t>(model.num_nodes()));
  for (int n = 0; n < model.num_nodes(); ++n) {
    DrawnPoint& p = points[static_cast<std::size_t>(n)];
    p.position = model.node(n).position;
    p.node_id = model.node(n).id;
    p.displacement = node_vector(model, U, n, false);
    p.rotation = node_vector(model, U, n, true);
    if (state.velocities) p.velocity = node_vector(model, *state.velocities, n, false);
    if (state.accelerations) p.acceleration = node_vector(model, *state.accelerations, n, false);
  }

  // Cells: the deflected shape's interior points between the end nodes, or the nodes.
  std::vector<std::vector<long>> cells;
  std::vector<int> cell_types;
  for (const ModelElement& e : model.elements()) {
    const std::vector<int>& nodes = e.element->nodes();
    std::vector<long> cell(nodes.begin(), nodes.end());
    if (nodes.size() == 2 && state.deflected_shapes) {
      const DrawnPoint a = points[static_cast<std::size_t>(nodes[0])];
      const DrawnPoint b = points[static_cast<std::size_t>(nodes[1])];
      const std::vector<Eigen::Vector3d> shape =
          e.element->deflected_shape(a.position + a.displacement, segments_);
      if (shape.size() > 2) {
        cell.assign(1, nodes[0]);
        const double last = static_cast<double>(shape.size() - 1);
        for (std::size_t i = 1; i + 1 < shape.size(); ++i) {
          const double xi = static_cast<double>(i) / last;
          DrawnPoint p;
          p.position = (1.0 - xi) * a.position + xi * b.position;
          p.displacement = shape[i] - p.position;
          p.rotation = (1.0 - xi) * a.rotation + xi * b.rotation;
          p.velocity = (1.0 - xi) * a.velocity + xi * b.velocity;
          p.acceleration = (1.0 - xi) * a.acceleration + xi * b.acceleration;
          cell.push_back(static_cast<long>(points.size()));
          points.push_back(p);
        }
        cell.push_back(nodes[1]);
      }
    }
    cell_types.push_back(cell.size() == 1 ? kVertex : kPolyLine);
    cells.push_back(std::move(cell));
  }

  // Cell data: element id and type, and every quantity any element reports (NaN where an
  // element does not report it).
  std::vector<std::string> report_names;
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> table;  // table[c][e]: quantity c of element e
  const std::size_t n_elements = model.elements().size();
  for (std::size_t e = 0; e < n_elements; ++e)
    for (const auto& [name, value] : model.elements()[e].element->report()) {
      const auto [it, added] = column.emplace(name, report_names.size());
      if (added) {
        report_names.push_back(name);
        table.emplace_back(n_elements, std::nan(""));
      }
      table[it->second][e] = value;
    }

  const std::string file = name_ + "_" + [&] {
    std::ostringstream os;
    os << std::setw(6) << std::setfill('0') << index;
    return os.str();
  }() + ".vtu";
  const std::filesystem::path path = folder_ / file;
  {
    // Binary (appended raw) arrays: no number formatting, a third of the ASCII size.
    // The field data (a few globals) and the element type strings stay ASCII.
    Text os;
    os.s.reserve(4096);
    AppendedData data(appended_);
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
       << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
       << "\" header_type=\"UInt64\">\n"
       << "  <UnstructuredGrid>\n    <FieldData>\n";
    for (const auto& [name, value] : globals)
      os << "      <DataArray type=\"Float64\" Name=\"" << xml_escaped(name)
         << "\" NumberOfTuples=\"1\" format=\"ascii\">" << number(value) << "</DataArray>\n";
    os << "    </FieldData>\n"
       << "    <Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\"" << cells.size()
       << "\">\n"
       << "      <PointData Vectors=\"displacement\">\n";
    write_vectors(os, data, "displacement", points, &DrawnPoint::displacement);
    write_vectors(os, data, "rotation", points, &DrawnPoint::rotation);
    if (state.velocities) write_vectors(os, data, "velocity", points, &DrawnPoint::velocity);
    if (state.accelerations)
      write_vectors(os, data, "acceleration", points, &DrawnPoint::acceleration);
    {
      std::vector<std::int64_t> ids;
      ids.reserve(points.size());
      for (const DrawnPoint& p : points) ids.push_back(p.node_id);
      write_array(os, "Int64", "node_id", 1, data.add(ids));
    }
    os << "      </PointData>\n      <CellData>\n";
    {
      std::vector<std::int64_t> ids;
      ids.reserve(model.elements().size());
      for (const ModelElement& e : model.elements()) ids.push_back(e.id);
      write_array(os, "Int64", "element_id", 1, data.add(ids));
    }
    std::vector<std::string> types;
    for (const ModelElement& e : model.elements()) types.push_back(e.type);
    write_strings(os, "        ", "element_type", types);
    for (std::size_t c = 0; c < report_names.size(); ++c)
      write_array(os, "Float64", report_names[c], 1, data.add(table[c]));
    os << "      </CellData>\n      <Points>\n";
    write_vectors(os, data, "", points, &DrawnPoint::position);
    os << "      </Points>\n      <Cells>\n";
    {
      std::vector<std::int64_t> connectivity, offsets;
      std::vector<std::uint8_t> types_code;
      std::int64_t offset = 0;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        for (long p : cells[c]) connectivity.push_back(p);
        offsets.push_back(offset += static_cast<std::int64_t>(cells[c].size()));
        types_code.push_back(static_cast<std::uint8_t>(cell_types[c]));
      }
      write_array(os, "Int64", "connectivity", 1, data.add(connectivity));
      write_array(os, "Int64", "offsets", 1, data.add(offsets));
      write_array(os, "UInt8", "types", 1, data.add(types_code));
    }
    os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
       << "  <AppendedData encoding=\"raw\">\n   _";
    OutputFile out(path, OutputFile::Mode::truncate);
    out.write({os.s, data.bytes(), "\n  </AppendedData>\n</VTKFile>\n"});
  }
  // The new entry goes over the closing tags, which follow it again: the collection is a
  // complete file after every state.
  if (!collection_file_.is_open()) open_collection();
  collection_file_.seekp(closing_at_);
  collection_file_ << "    <DataSet timestep=\"" << number(time_value) << "\" part=\"0\" file=\""
                   << xml_escaped(relative_folder_ + "/" + file) << "\"/>\n";
  closing_at_ = collection_file_.tellp();
  write_closing();
  ++files_;
  return path;
}

}  // namespace chord

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <chord/app/file_text.hpp>
#include <chord/app/output_file.hpp>
#include <chord/app/vtk_output.hpp>
#include <chord/app/xml_text.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <map>
#include <stdexcept>
#include <type_traits>

namespace chord {
namespace {

constexpr int kVertex = 1;    // VTK_VERTEX
constexpr int kPolyLine = 4;  // VTK_POLY_LINE

/// Numbers as history.csv writes them (12 significant digits), so arrays read back compare
/// equal to its columns; appended to `out`.
void append_number(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  char buffer[32];
  // Whole numbers (step, phase): %.12g writes their digits, no exponent, below 1e12.
  if (x == std::trunc(x) && std::abs(x) < 1e12 && !(x == 0.0 && std::signbit(x))) {
    out.append(buffer,
               std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(x)).ptr);
    return;
  }
  if (!std::isfinite(x)) {
    out += x > 0 ? "inf" : "-inf";
    return;
  }
  // = printf %.12g = ostream setprecision(12), by the standard
  out.append(buffer,
             std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, 12).ptr);
}

/// The closing tags of a collection: each entry is written over them, and they after it.
constexpr std::string_view kCollectionClosing = "  </Collection>\n</VTKFile>\n";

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
  const bool made = std::filesystem::create_directories(folder_, ec);
  if (ec) throw OutputError("cannot create VTK folder '" + folder_.string() + "': " + ec.message());
  // Files of an earlier run with the same name would look like part of this series (a
  // folder just made has none).
  if (remove_old && !made)
    for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind(name_ + "_", 0) == 0 && entry.path().extension() == ".vtu")
        std::filesystem::remove(entry.path(), ec);
    }
  const std::filesystem::path base = collection_.parent_path();
  const std::filesystem::path leaf = folder_.filename();
  if (folder_.parent_path() == base && !leaf.empty() && leaf != "." && leaf != "..") {
    relative_folder_ = leaf.generic_string();  // a folder beside the collection (the usual)
  } else {
    relative_folder_ = std::filesystem::relative(
                           folder_, base.empty() ? std::filesystem::current_path() : base, ec)
                           .generic_string();
    if (ec || relative_folder_.empty()) relative_folder_ = folder_.generic_string();
  }
  file_prefix_ = xml_escaped(relative_folder_ + "/" + name_ + "_");
  folder_text_ = (folder_ / "").string();
  if (remove_old) std::filesystem::remove(collection_, ec);  // made by the first write()
}

void VtkSeries::restore(const std::string& text, int files) {
  files_ = files;
  if (text.empty()) return;
  if (text.size() < kCollectionClosing.size() ||
      text.compare(text.size() - kCollectionClosing.size(), kCollectionClosing.size(),
                   kCollectionClosing) != 0)
    throw std::runtime_error("checkpoint: the saved ParaView collection is not complete");
  collection_file_ = OutputFile(collection_, OutputFile::Mode::truncate);
  collection_file_.write(text);
  closing_at_ = text.size() - kCollectionClosing.size();
}

std::string VtkSeries::collection_text() const {
  if (!collection_file_.is_open()) return {};
  return file_text(collection_).value_or("");
}

void VtkSeries::build_mesh(const Model& model) {
  Arrays& a = arrays_;
  const int n_nodes = model.num_nodes();
  a.position.clear();
  a.node_id.clear();
  a.connectivity.clear();
  a.offsets.clear();
  a.cell_type.clear();
  a.element_id.clear();
  const auto push = [](std::vector<double>& v, const Eigen::Vector3d& x) {
    v.insert(v.end(), {x.x(), x.y(), x.z()});
  };
  for (int n = 0; n < n_nodes; ++n) {
    push(a.position, model.node(n).position);
    a.node_id.push_back(model.node(n).id);
  }
  const auto node_position = [&](int n) { return Eigen::Vector3d(model.node(n).position); };
  const auto& elements = model.elements();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const std::vector<int>& nodes = elements[e].element->nodes();
    const std::vector<Eigen::Vector3d>& shape = a.shapes[e];
    if (!shape.empty()) {
      // The interior points on the chord between the initial ends; displacement moves them.
      const int i = nodes[0], j = nodes[1];
      const Eigen::Vector3d xa = node_position(i), xb = node_position(j);
      const double last = static_cast<double>(shape.size() - 1);
      a.connectivity.push_back(i);
      for (std::size_t k = 1; k + 1 < shape.size(); ++k) {
        const double xi = static_cast<double>(k) / last;
        a.connectivity.push_back(static_cast<std::int64_t>(a.node_id.size()));
        push(a.position, (1.0 - xi) * xa + xi * xb);
        a.node_id.push_back(-1);
      }
      a.connectivity.push_back(j);
    } else {
      for (int n : nodes) a.connectivity.push_back(n);
    }
    const std::int64_t cell_size = static_cast<std::int64_t>(a.connectivity.size()) -
                                   (a.offsets.empty() ? 0 : a.offsets.back());
    a.offsets.push_back(static_cast<std::int64_t>(a.connectivity.size()));
    a.cell_type.push_back(static_cast<std::uint8_t>(cell_size == 1 ? kVertex : kPolyLine));
    a.element_id.push_back(elements[e].id);
  }
  a.built_mesh = a.mesh;
}

void VtkSeries::write_state_arrays(const Model& model, const Vector& U, const DrawnState& state,
                                   std::size_t points) {
  Arrays& a = arrays_;
  const bool v = state.velocities != nullptr, acc = state.accelerations != nullptr;
  a.displacement.resize(3 * points);
  a.rotation.resize(3 * points);
  a.velocity.resize(v ? 3 * points : 0);
  a.acceleration.resize(acc ? 3 * points : 0);
  const auto put = [](std::vector<double>& to, std::size_t p, const Eigen::Vector3d& x) {
    to[3 * p] = x.x();
    to[3 * p + 1] = x.y();
    to[3 * p + 2] = x.z();
  };
  const auto at = [](const std::vector<double>& from, int n) {
    const std::size_t i = 3 * static_cast<std::size_t>(n);
    return Eigen::Vector3d(from[i], from[i + 1], from[i + 2]);
  };
  const int n_nodes = model.num_nodes();
  for (int n = 0; n < n_nodes; ++n) {
    const auto p = static_cast<std::size_t>(n);
    put(a.displacement, p, node_vector(model, U, n, false));
    put(a.rotation, p, node_vector(model, U, n, true));
    if (v) put(a.velocity, p, node_vector(model, *state.velocities, n, false));
    if (acc) put(a.acceleration, p, node_vector(model, *state.accelerations, n, false));
  }
  // Interior points: the shape less the chord between the initial ends; rotations,
  // velocities and accelerations interpolated linearly between the ends.
  std::size_t p = static_cast<std::size_t>(n_nodes);
  const auto& elements = model.elements();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const std::vector<Eigen::Vector3d>& shape = a.shapes[e];
    if (shape.empty()) continue;
    const std::vector<int>& nodes = elements[e].element->nodes();
    const int i = nodes[0], j = nodes[1];
    const Eigen::Vector3d ra = at(a.rotation, i), rb = at(a.rotation, j);
    const double last = static_cast<double>(shape.size() - 1);
    for (std::size_t k = 1; k + 1 < shape.size(); ++k, ++p) {
      const double xi = static_cast<double>(k) / last;
      put(a.displacement, p, shape[k] - at(a.position, static_cast<int>(p)));
      put(a.rotation, p, (1.0 - xi) * ra + xi * rb);
      if (v) put(a.velocity, p, (1.0 - xi) * at(a.velocity, i) + xi * at(a.velocity, j));
      if (acc)
        put(a.acceleration, p, (1.0 - xi) * at(a.acceleration, i) + xi * at(a.acceleration, j));
    }
  }
}

void VtkSeries::write(const Model& model, long index, double time_value,
                      const std::vector<std::pair<std::string, double>>& globals,
                      const DrawnState& state) {
  static const Vector empty;
  const Vector& U = state.displacements ? *state.displacements : empty;
  Arrays& a = arrays_;
  const int n_nodes = model.num_nodes();
  const auto& elements = model.elements();
  const std::size_t n_elements = elements.size();

  // The deflected shapes, and the mesh they make: nodes, elements and their drawn points.
  // Points are the model's nodes, then the interior points of the shapes, element by element.
  std::vector<std::int64_t>& mesh = a.mesh;
  mesh.clear();
  mesh.push_back(n_nodes);
  a.shapes.resize(n_elements);
  std::size_t points = static_cast<std::size_t>(n_nodes);
  for (std::size_t e = 0; e < n_elements; ++e) {
    const std::vector<int>& nodes = elements[e].element->nodes();
    std::vector<Eigen::Vector3d>& shape = a.shapes[e];
    shape.clear();
    if (nodes.size() == 2 && state.deflected_shapes) {
      const int i = nodes[0];
      shape = elements[e].element->deflected_shape(
          model.node(i).position + node_vector(model, U, i, false), segments_);
      if (shape.size() <= 2) shape.clear();
    }
    mesh.push_back(elements[e].id);
    mesh.push_back(static_cast<std::int64_t>(shape.size()));
    mesh.push_back(static_cast<std::int64_t>(nodes.size()));
    mesh.insert(mesh.end(), nodes.begin(), nodes.end());
    if (!shape.empty()) points += shape.size() - 2;
  }
  // (The mesh has at least the node count: an empty built_mesh is none built yet.)
  const bool same_mesh = mesh == a.built_mesh;
  if (!same_mesh) build_mesh(model);
  write_state_arrays(model, U, state, points);

  // Cell data: every quantity any element reports (NaN where an element does not report
  // it). Elements of a kind report the same names in the same order: a name is looked for
  // where the previous element had it first.
  std::vector<std::string>& report_names = a.report_names;
  report_names.clear();
  std::vector<std::vector<double>>& table = a.table;  // table[c][e]: quantity c of element e
  for (std::size_t e = 0; e < n_elements; ++e) {
    std::size_t guess = 0;
    for (const auto& [name, value] : model.elements()[e].element->report()) {
      std::size_t c =
          guess < report_names.size() && report_names[guess] == name
              ? guess
              : static_cast<std::size_t>(std::find(report_names.begin(), report_names.end(), name) -
                                         report_names.begin());
      if (c == report_names.size()) {
        report_names.push_back(name);
        if (table.size() < report_names.size()) table.emplace_back();
        table[c].assign(n_elements, std::nan(""));
      }
      table[c][e] = value;
      guess = c + 1;
    }
  }

  // The file's number, six digits at least: step_000012.vtu.
  char digits[24];
  const char* const digits_end = std::to_chars(digits, digits + sizeof digits, index).ptr;
  const auto n_digits = static_cast<std::size_t>(digits_end - digits);
  std::string number_text(n_digits < 6 ? 6 - n_digits : 0, '0');
  number_text.append(digits, n_digits);
  std::string path = folder_text_ + name_;
  path += '_';
  path += number_text;
  path += ".vtu";
  // The time value as text, once: the field data's "time" is it in a step's file.
  std::string& time_text = time_text_;
  time_text.clear();
  append_number(time_text, time_value);
  const auto same_bits = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  {
    // Binary (appended raw) arrays: no number formatting, a third of the ASCII size.
    // The field data (a few globals) and the element type strings stay ASCII.
    std::string& head = head_;
    head.clear();
    head +=
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    head += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    head += "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <FieldData>\n";
    for (const auto& [name, value] : globals) {
      head += "      <DataArray type=\"Float64\" Name=\"";
      head += xml_escaped(name);
      head += "\" NumberOfTuples=\"1\" format=\"ascii\">";
      if (same_bits(value, time_value))
        head += time_text;
      else
        append_number(head, value);
      head += "</DataArray>\n";
    }
    head += "    </FieldData>\n";

    AppendedData data(appended_);
    // The rest of the header depends only on the arrays' names and sizes and the element
    // types: the same from file to file until the mesh changes (subdivision; the mesh
    // arrays' sizes are the last file's when the mesh is).
    const bool same_layout =
        !layout_.text.empty() && same_mesh && layout_.velocities == (state.velocities != nullptr) &&
        layout_.accelerations == (state.accelerations != nullptr) &&
        layout_.report_names == report_names && layout_.types.size() == n_elements && [&] {
          for (std::size_t e = 0; e < n_elements; ++e)
            if (layout_.types[e] != model.elements()[e].type) return false;
          return true;
        }();
    // The arrays in the file's order; their elements (offsets) only for a new layout.
    Text os;
    if (!same_layout) os.s.reserve(4096);
    const auto array = [&](const char* type, const std::string& name, int components,
                           std::size_t offset) {
      if (!same_layout) write_array(os, type, name, components, offset);
    };
    const auto text = [&](const char* t) {
      if (!same_layout) os << t;
    };
    if (!same_layout)
      os << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << n_elements
         << "\">\n";
    text("      <PointData Vectors=\"displacement\">\n");
    array("Float64", "displacement", 3, data.add(a.displacement));
    array("Float64", "rotation", 3, data.add(a.rotation));
    if (state.velocities) array("Float64", "velocity", 3, data.add(a.velocity));
    if (state.accelerations) array("Float64", "acceleration", 3, data.add(a.acceleration));
    array("Int64", "node_id", 1, data.add(a.node_id));
    text("      </PointData>\n      <CellData>\n");
    array("Int64", "element_id", 1, data.add(a.element_id));
    if (!same_layout) {
      std::vector<std::string> types;
      for (const ModelElement& e : model.elements()) types.push_back(e.type);
      write_strings(os, "        ", "element_type", types);
      layout_.types = std::move(types);
    }
    for (std::size_t c = 0; c < report_names.size(); ++c)
      array("Float64", report_names[c], 1, data.add(table[c]));
    text("      </CellData>\n      <Points>\n");
    array("Float64", "", 3, data.add(a.position));
    text("      </Points>\n      <Cells>\n");
    array("Int64", "connectivity", 1, data.add(a.connectivity));
    array("Int64", "offsets", 1, data.add(a.offsets));
    array("UInt8", "types", 1, data.add(a.cell_type));
    text(
        "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n  "
        " _");
    if (!same_layout) {
      layout_.text = std::move(os.s);
      layout_.velocities = state.velocities != nullptr;
      layout_.accelerations = state.accelerations != nullptr;
      layout_.report_names = report_names;
    }
    OutputFile out(std::move(path), OutputFile::Mode::truncate);
    out.write({head, layout_.text, data.bytes(), "\n  </AppendedData>\n</VTKFile>\n"});
  }
  // The new entry goes over the closing tags, which follow it again: the collection is a
  // complete file after every state, in one write.
  if (!collection_file_.is_open()) {
    collection_file_ = OutputFile(collection_, OutputFile::Mode::truncate);
    const std::string_view opening =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    collection_file_.write_at(0, opening);
    closing_at_ = opening.size();
  }
  std::string& entry = entry_;
  entry.clear();
  entry += "    <DataSet timestep=\"";
  entry += time_text;
  entry += "\" part=\"0\" file=\"";
  entry += file_prefix_;
  entry += number_text;
  entry += ".vtu\"/>\n";
  const std::size_t entry_size = entry.size();
  entry += kCollectionClosing;
  collection_file_.write_at(closing_at_, entry);
  closing_at_ += entry_size;
  ++files_;
}

}  // namespace chord

#pragma once
/// \file vtk_output.hpp
/// ParaView output in the VTK XML formats, written directly: one UnstructuredGrid file
/// (.vtu) per written state and a collection file (.pvd) listing them with their time
/// values. The .pvd is complete (closing tags written and flushed) after every state, so a
/// crashed run leaves a readable series of what was computed.
///
/// Each .vtu holds the model's nodes first (point i = model node i, array node_id), then
/// the interior points of elements drawn along their deflected shape
/// (Element::deflected_shape). Points are the initial coordinates and `displacement` moves
/// them to the committed state (ParaView: Warp By Vector, scale 1 = true shape).

#include <chord/app/output_file.hpp>
#include <chord/core/model.hpp>
#include <chord/core/run_record.hpp>
#include <chord/element.hpp>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace chord {

class VtkSeries {
 public:
  /// Files `folder`/<name>_NNNNNN.vtu and `collection` (.pvd, referring to them by relative
  /// path), made by the first write(). Old <name>_*.vtu files in `folder` and an old
  /// `collection` are removed. `segments`: polyline segments
  /// per element drawn along its deflected shape. Throws std::runtime_error when the
  /// folder cannot be made.
  VtkSeries(std::filesystem::path folder, std::string name, std::filesystem::path collection,
            int segments, bool remove_old = true);

  /// Resume a series (checkpoints): the collection as it was (`text`, closing tags
  /// included) after `files` writes; later writes continue it.
  void restore(const std::string& text, int files);
  /// The collection file's text now (for a checkpoint); empty before the first write.
  std::string collection_text() const;

  /// Write one state, `folder`/<name>_NNNNNN.vtu (NNNNNN = `index`): `time_value` orders the
  /// .pvd, `globals` go to the file's field data (step, load factor, time, ...).
  void write(const Model& model, long index, double time_value,
             const std::vector<std::pair<std::string, double>>& globals, const DrawnState& state);

  int files() const { return files_; }

 private:
  void open_collection();
  void write_closing();
  /// The mesh arrays from arrays_.shapes (the points each element draws).
  void build_mesh(const Model& model);
  /// A state's point arrays (`points` of them) from arrays_.shapes and the state (`U` its
  /// displacements).
  void write_state_arrays(const Model& model, const Vector& U, const DrawnState& state,
                          std::size_t points);

  std::filesystem::path folder_;
  std::string name_;
  std::filesystem::path collection_;
  int segments_;
  std::string folder_text_;      ///< folder_ as text, with a '/' to put a file name after
  std::string relative_folder_;  ///< folder_ relative to the collection's folder
  std::string file_prefix_;      ///< "relative_folder_/name_" escaped for the collection's entries
  std::string appended_;         ///< a file's binary arrays (kept: no reallocation a file)
  std::string head_;             ///< a file's XML up to its field data (kept likewise)
  std::string entry_;            ///< a collection entry and the closing tags (kept likewise)
  std::string time_text_;        ///< a file's time value as text (kept likewise)
  /// A state's arrays (kept between files: no allocation once grown).
  struct Arrays {
    /// The mesh's: initial positions, node ids, cells (rebuilt when the mesh changes).
    std::vector<double> position;
    std::vector<std::int64_t> node_id, element_id, connectivity, offsets;
    std::vector<std::uint8_t> cell_type;
    /// What they were built from (empty: not yet), and this state's: node count, then per
    /// element its id, shape points, node count and nodes.
    std::vector<std::int64_t> mesh, built_mesh;
    /// The state's.
    std::vector<double> displacement, rotation, velocity, acceleration;
    std::vector<std::vector<Eigen::Vector3d>> shapes;  ///< per element; empty: not drawn
    std::vector<std::string> report_names;
    std::vector<std::vector<double>> table;  ///< table[c][e]: quantity c of element e
  } arrays_;
  /// The header after the field data, as the last file wrote it, and what it depends on.
  struct Layout {
    std::string text;
    bool velocities = false, accelerations = false;
    std::vector<std::string> report_names, types;
  } layout_;
  OutputFile collection_file_;    ///< kept open; each entry overwrites the closing tags
  std::uint64_t closing_at_ = 0;  ///< where the closing tags start
  int files_ = 0;
};

}  // namespace chord

// VTK XML PolyData (.vtp) and its time collection (.pvd), the formats ParaView opens as a time series.
// Plain data in, text out: nothing here knows the simulation or JSON (app/run/vtk_output.h fills them).
//
// ASCII with every double as the shortest text that reads back as it (std::to_chars), so that a value read
// back is bit for bit the one written; integers as Int64. Each file opens with an XML comment naming what produced it and carries its simulated time as the
// field array TimeValue (which ParaView shows as the time of a lone file).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace debrisbox {

// One named array over the points or the cells: `components` values per item, item after item.
struct VtkArray {
  std::string name;
  int components = 1;
  bool integer = false;  // Int64 (ids, counts, flags); otherwise Float64
  std::vector<double> values;
};

// Points (z = 0) with optional line cells between them, and data on either.
struct VtkPolyData {
  double time = 0.0;                               // s
  std::vector<double> x, y;                        // m, one per point
  std::vector<std::array<std::int64_t, 2>> lines;  // point indices of each line cell
  std::vector<VtkArray> point_data, cell_data;
};

// The .vtp text; `comment` (one line, the provenance) becomes an XML comment after the declaration.
std::string vtk_polydata_xml(const VtkPolyData& data, const std::string& comment);

// One dataset of a collection: at `time` (s), part `part` (ParaView builds one block per part), the file
// relative to the .pvd.
struct PvdEntry {
  double time = 0.0;
  int part = 0;
  std::string file;
};

// The .pvd text listing `entries` in the order given.
std::string pvd_collection_xml(const std::vector<PvdEntry>& entries, const std::string& comment);

}  // namespace debrisbox

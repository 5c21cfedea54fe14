#include "io/vtk_polydata.h"

#include <charconv>
#include <stdexcept>

namespace debrisbox {

namespace {

// A comment may not hold "--" (XML 1.0, 2.5): a file name with one must not break the file.
std::string xml_comment(const std::string& text) {
  std::string safe;
  for (char c : text) {
    if (c == '-' && !safe.empty() && safe.back() == '-') safe += ' ';
    safe += c == '\n' ? ' ' : c;
  }
  if (!safe.empty() && safe.back() == '-') safe += ' ';
  return "<!-- " + safe + " -->\n";
}

std::string xml_attribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// The shortest text that reads back as exactly this double (std::to_chars): as exact as %.17g, a third
// shorter and several times faster to make, which is most of what a file costs.
void append_double(std::string& out, double v) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// Values separated by spaces, a line break every `per_line`.
template <class T, class Append>
void append_values(std::string& out, const std::vector<T>& values, std::size_t per_line, Append append) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    out += k % per_line == 0 ? (k == 0 ? "          " : "\n          ") : " ";
    append(out, values[k]);
  }
  out += "\n";
}

void append_array(std::string& out, const VtkArray& a, std::size_t items) {
  if (a.values.size() != items * static_cast<std::size_t>(a.components)) {
    throw std::invalid_argument("VTK array " + a.name + ": " + std::to_string(a.values.size()) + " values for " +
                                std::to_string(items) + " items of " + std::to_string(a.components));
  }
  out += "        <DataArray type=\"" + std::string(a.integer ? "Int64" : "Float64") + "\" Name=\"" +
         xml_attribute(a.name) + "\" NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"ascii\">\n";
  const std::size_t per_line = static_cast<std::size_t>(a.components) * (a.components == 1 ? 8 : 2);
  if (a.integer) {
    append_values(out, a.values, per_line, [](std::string& o, double v) { append_int(o, static_cast<std::int64_t>(v)); });
  } else {
    append_values(out, a.values, per_line, append_double);
  }
  out += "        </DataArray>\n";
}

void append_data(std::string& out, const char* tag, const std::vector<VtkArray>& arrays, std::size_t items) {
  out += std::string("      <") + tag + ">\n";
  for (const VtkArray& a : arrays) append_array(out, a, items);
  out += std::string("      </") + tag + ">\n";
}

void append_points(std::string& out, const VtkPolyData& d) {
  std::vector<double> xyz;
  xyz.reserve(3 * d.x.size());
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    xyz.insert(xyz.end(), {d.x[i], d.y[i], 0.0});
  }
  out += "      <Points>\n";
  append_array(out, VtkArray{"Points", 3, false, std::move(xyz)}, d.x.size());
  out += "      </Points>\n";
}

void append_lines(std::string& out, const VtkPolyData& d) {
  std::vector<double> connectivity, offsets;
  for (std::size_t k = 0; k < d.lines.size(); ++k) {
    connectivity.push_back(static_cast<double>(d.lines[k][0]));
    connectivity.push_back(static_cast<double>(d.lines[k][1]));
    offsets.push_back(static_cast<double>(2 * (k + 1)));
  }
  out += "      <Lines>\n";
  append_array(out, VtkArray{"connectivity", 1, true, std::move(connectivity)}, 2 * d.lines.size());
  append_array(out, VtkArray{"offsets", 1, true, std::move(offsets)}, d.lines.size());
  out += "      </Lines>\n";
}

}  // namespace

std::string vtk_polydata_xml(const VtkPolyData& d, const std::string& comment) {
  if (d.y.size() != d.x.size()) throw std::invalid_argument("VTK points: x and y differ in length");
  std::string out = "<?xml version=\"1.0\"?>\n" + xml_comment(comment);
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n    <FieldData>\n";
  out += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
  append_double(out, d.time);
  out += "</DataArray>\n    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(d.x.size()) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
         std::to_string(d.lines.size()) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  append_data(out, "PointData", d.point_data, d.x.size());
  append_data(out, "CellData", d.cell_data, d.lines.size());
  append_points(out, d);
  append_lines(out, d);
  out += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection_xml(const std::vector<PvdEntry>& entries, const std::string& comment) {
  std::string out = "<?xml version=\"1.0\"?>\n" + xml_comment(comment);
  out += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out += "    <DataSet timestep=\"";
    append_double(out, e.time);
    out += "\" part=\"" + std::to_string(e.part) + "\" file=\"" + xml_attribute(e.file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace debrisbox

#include "results/XdmfWriter.h"

#include "core/Errors.h"
#include "core/Harmonic.h"
#include "results/ResultsReader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pdamp {

namespace {

namespace fs = std::filesystem;

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string index4(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04zu", i);
  return buf;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One heavy-data reference: "<file>:<dataset path>" with its shape.
class HdfItems {
public:
  explicit HdfItems(std::string file) : file_(escapeXml(file)) {}

  std::string floats(const std::string& dataset, std::size_t rows, int cols) const {
    return item(dataset, rows, cols, "Float", 8);
  }
  std::string ints(const std::string& dataset, std::size_t rows, int cols) const {
    return item(dataset, rows, cols, "Int", 4);
  }

private:
  std::string item(const std::string& dataset, std::size_t rows, int cols, const char* type,
                   int precision) const {
    std::ostringstream o;
    o << "<DataItem Dimensions=\"" << rows;
    if (cols > 1) o << " " << cols;
    o << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file_ << ":"
      << dataset << "</DataItem>";
    return o.str();
  }
  std::string file_;
};

void attribute(std::ostream& o, const char* name, const char* kind, const std::string& item) {
  o << "          <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">\n"
    << "            " << item << "\n"
    << "          </Attribute>\n";
}

// The newer ParaView XDMF readers make no cells of a Polyvertex topology without its connectivity; the
// identity list is short enough to write inline.
void polyvertex(std::ostream& o, std::size_t n) {
  o << "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
    << "\" NodesPerElement=\"1\">\n"
    << "            <DataItem Dimensions=\"" << n << "\" NumberType=\"Int\" Precision=\"4\" Format=\"XML\">";
  for (std::size_t i = 0; i < n; ++i) o << (i % 20 == 0 ? "\n              " : " ") << i;
  o << "\n            </DataItem>\n"
    << "          </Topology>\n";
}

void particles(std::ostream& o, const HdfItems& h, const std::string& group, const SnapshotInfo& info) {
  const std::size_t n = info.particles;
  o << "        <Grid Name=\"particles\" GridType=\"Uniform\">\n";
  polyvertex(o, n);
  o << "          <Geometry GeometryType=\"XYZ\">\n"
    << "            " << h.floats(group + "/position_m", n, 3) << "\n"
    << "          </Geometry>\n";
  attribute(o, "radius", "Scalar", h.floats(group + "/radius_m", n, 1));
  if (info.velocity) attribute(o, "velocity", "Vector", h.floats(group + "/velocity_m_s", n, 3));
  if (info.relativeVelocity)
    attribute(o, "relative_velocity", "Vector", h.floats(group + "/relative_velocity_m_s", n, 3));
  if (info.speedRatio) attribute(o, "speed_ratio", "Scalar", h.floats(group + "/speed_ratio", n, 1));
  if (info.relativeSpeedRatio)
    attribute(o, "relative_speed_ratio", "Scalar", h.floats(group + "/relative_speed_ratio", n, 1));
  o << "        </Grid>\n";
}

// The surface is stored once, in the container frame; XDMF cannot translate a mesh, and the readers'
// functions that could are not portable, so the placed vertices are written inline (a box has 8).
void container(std::ostream& o, const HdfItems& h, const ContainerSurface& s, const Vec3& offset) {
  o << "        <Grid Name=\"container\" GridType=\"Uniform\">\n"
    << "          <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << s.triangles.size() << "\">\n"
    << "            " << h.ints("/container_surface/triangles", s.triangles.size(), 3) << "\n"
    << "          </Topology>\n"
    << "          <Geometry GeometryType=\"XYZ\">\n"
    << "            <DataItem Dimensions=\"" << s.vertices.size()
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">\n";
  for (const Vec3& v : s.vertices) {
    const Vec3 p = v + offset;
    o << "              " << number(p.x()) << " " << number(p.y()) << " " << number(p.z()) << "\n";
  }
  o << "            </DataItem>\n"
    << "          </Geometry>\n"
    << "        </Grid>\n";
}

} // namespace

std::string xdmfPathFor(const std::string& resultsPath) {
  return fs::path(resultsPath).replace_extension(".xdmf").string();
}

std::size_t writeXdmf(const std::string& resultsPath, const std::string& xdmfPath) {
  const ResultsReader r(resultsPath);
  const std::vector<PointRecord>& points = r.points();
  const bool withContainer = r.hasContainerSurface();
  const ContainerSurface surface = withContainer ? r.containerSurface() : ContainerSurface{};

  // ParaView resolves the heavy-data file relative to the XDMF file's folder.
  fs::path xdmfDir = fs::path(xdmfPath).parent_path();
  std::error_code ec;
  fs::path h5 =
      fs::relative(fs::absolute(resultsPath, ec), fs::absolute(xdmfDir.empty() ? "." : xdmfDir, ec), ec);
  if (ec || h5.empty()) h5 = fs::absolute(resultsPath);
  const HdfItems h(h5.generic_string());

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!-- pdamp particle snapshots of " << escapeXml(fs::path(resultsPath).filename().string())
    << "; the arrays are in that HDF5 file (docs/paraview.md) -->\n"
    << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n";
  std::size_t described = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t count = r.snapshotCount(i);
    if (count == 0) continue;
    const PointRecord& p = points[i];
    const double omega = angularFrequency(p.frequencyHz);
    o << "    <Grid Name=\"point_" << index4(i)
      << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < count; ++k) {
      const SnapshotInfo info = r.snapshotInfo(i, k);
      o << "      <Grid Name=\"point_" << index4(i) << "_snapshot_" << index4(k)
        << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "        <Time Value=\"" << number(info.time) << "\"/>\n";
      if (info.particles > 0) particles(o, h, "/snapshots/" + index4(i) + "/" + index4(k), info);
      // The container moves by x = X sin(Omega t) along the excitation (docs/engine.md).
      if (withContainer) container(o, h, surface, p.amplitude * std::sin(omega * info.time) * p.direction);
      o << "      </Grid>\n";
      ++described;
    }
    o << "    </Grid>\n";
  }
  o << "  </Domain>\n"
    << "</Xdmf>\n";
  if (described == 0)
    throw InputError(resultsPath, 0, "",
                     "the file has no particle snapshots to describe (record them with output.snapshots or "
                     "pdamp run --snapshots)");

  std::ofstream out(xdmfPath, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(xdmfPath, 0, "", "cannot create the XDMF file");
  out << o.str();
  out.close();
  if (!out) throw InputError(xdmfPath, 0, "", "cannot write the XDMF file");
  return described;
}

} // namespace pdamp

// The XDMF description of a results file's snapshots (docs/paraview.md): parsed back with a small XML walk,
// every heavy-data reference must name a dataset of the HDF5 file, resolved from the XDMF file's folder, with
// the declared shape and number type; times, grids and attributes must match the snapshots, and the container
// must sit where the container was at each snapshot's time.
#include "core/Errors.h"
#include "geometry/ProceduralMeshes.h"
#include "results/ResultsWriter.h"
#include "results/XdmfWriter.h"
#include "tests/results/ScratchDir.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

// --- a tiny XML reader: elements, attributes and text; enough for the writer's output ---------------------

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;

  std::vector<const Element*> all(const std::string& n) const {
    std::vector<const Element*> out;
    for (const auto& c : children)
      if (c->name == n) out.push_back(c.get());
    return out;
  }
  const Element* first(const std::string& n) const {
    auto v = all(n);
    return v.empty() ? nullptr : v.front();
  }
  std::string attr(const std::string& n) const {
    auto it = attrs.find(n);
    return it == attrs.end() ? "" : it->second;
  }
};

class XmlReader {
public:
  explicit XmlReader(std::string s) : s_(std::move(s)) {}

  std::unique_ptr<Element> document() {
    skipMisc();
    auto root = element();
    skipMisc();
    if (i_ != s_.size()) throw std::runtime_error("text after the root element");
    return root;
  }

private:
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  // Declarations and comments between elements.
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (s_.compare(i_, 2, "<?") == 0) {
        i_ = s_.find("?>", i_) + 2;
      } else if (s_.compare(i_, 4, "<!--") == 0) {
        i_ = s_.find("-->", i_) + 3;
      } else {
        return;
      }
    }
  }
  static std::string unescape(const std::string& v) {
    std::string out;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] != '&') {
        out += v[k];
        continue;
      }
      const std::size_t end = v.find(';', k);
      const std::string e = v.substr(k + 1, end - k - 1);
      out += e == "amp" ? '&' : e == "lt" ? '<' : e == "gt" ? '>' : e == "quot" ? '"' : '?';
      k = end;
    }
    return out;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == ':' || s_[i_] == '_'))
      ++i_;
    return s_.substr(start, i_ - start);
  }
  std::unique_ptr<Element> element() {
    if (s_[i_] != '<') throw std::runtime_error("expected '<' at " + std::to_string(i_));
    ++i_;
    auto e = std::make_unique<Element>();
    e->name = name();
    for (;;) {
      skipSpace();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      skipSpace();
      if (s_[i_] != '=') throw std::runtime_error("expected '=' after attribute " + key);
      ++i_;
      skipSpace();
      const char quote = s_[i_++];
      const std::size_t end = s_.find(quote, i_);
      e->attrs[key] = unescape(s_.substr(i_, end - i_));
      i_ = end + 1;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', i_);
      e->text += unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 4, "<!--") == 0) {
        i_ = s_.find("-->", i_) + 3;
      } else if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e->name) throw std::runtime_error("mismatched end tag for " + e->name);
        i_ = s_.find('>', i_) + 1;
        return e;
      } else {
        e->children.push_back(element());
      }
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \n\t");
  const auto b = s.find_last_not_of(" \n\t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<double> numbers(const std::string& s) {
  std::istringstream in(s);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

std::vector<hsize_t> dimensions(const Element& item) {
  std::vector<hsize_t> d;
  for (double x : numbers(item.attr("Dimensions"))) d.push_back(static_cast<hsize_t>(x));
  return d;
}

// Checks one Format="HDF" DataItem against the file it names; returns the dataset path.
std::string checkHdfItem(const Element& item, const fs::path& xdmfDir) {
  const std::string ref = trim(item.text);
  const std::size_t colon = ref.find(':');
  EXPECT_NE(colon, std::string::npos) << ref;
  const fs::path file = xdmfDir / ref.substr(0, colon);
  const std::string dataset = ref.substr(colon + 1);
  EXPECT_TRUE(fs::is_regular_file(file)) << "XDMF names " << file;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return dataset;
  const htri_t exists = H5Oexists_by_name(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GT(exists, 0) << "no dataset " << dataset << " in " << file;
  if (exists > 0) {
    const hid_t ds = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    EXPECT_EQ(dims, dimensions(item)) << dataset;
    const hid_t type = H5Dget_type(ds);
    const bool isFloat = item.attr("NumberType") == "Float";
    EXPECT_EQ(H5Tget_class(type), isFloat ? H5T_FLOAT : H5T_INTEGER) << dataset;
    EXPECT_EQ(std::to_string(H5Tget_size(type)), item.attr("Precision")) << dataset;
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return dataset;
}

// Every DataItem below `e`, depth first.
void collectItems(const Element& e, std::vector<const Element*>& out) {
  for (const auto& c : e.children) {
    if (c->name == "DataItem") out.push_back(c.get());
    collectItems(*c, out);
  }
}

ParticleSnapshot testSnapshot(double t, int n, bool velocities) {
  ParticleSnapshot s;
  s.time = t;
  for (int i = 0; i < n; ++i) {
    s.position.emplace_back(0.001 * i, -0.002 * i, 0.003 * t);
    s.radius.push_back(0.001 + 1e-4 * i);
    if (!velocities) continue;
    s.velocity.emplace_back(0.1 * i, 0.0, -0.1);
    s.relativeVelocity.emplace_back(0.1 * i - 0.05, 0.0, -0.1);
    s.speedRatio.push_back(0.5 * i);
    s.relativeSpeedRatio.push_back(0.25 * i);
  }
  return s;
}

PointRecord testPoint(double f, double x, const Vec3& direction) {
  PointRecord p;
  p.frequencyHz = f;
  p.amplitude = x;
  p.direction = direction;
  return p;
}

struct Written {
  fs::path results;
  TriangleMesh box;
  std::vector<std::vector<ParticleSnapshot>> snapshots; // per point
  std::vector<PointRecord> points;
};

// Three points: 0 with three full snapshots, 1 with none, 2 with one without velocities.
Written writeResults(const fs::path& dir) {
  Written w;
  w.results = dir / "results.h5";
  w.box = makeBox(Vec3(0.04, 0.03, 0.02));
  w.points = {testPoint(100, 2.5e-4, Vec3(1, 0, 0)), testPoint(50, 1e-3, Vec3(1, 0, 0)),
              testPoint(40, 2e-3, Vec3(0, 0.6, 0.8))};
  w.snapshots = {
      {testSnapshot(0.0025, 5, true), testSnapshot(0.0050, 5, true), testSnapshot(0.0101, 5, true)},
      {},
      {testSnapshot(0.00625, 3, false)}};
  ResultsWriter writer(w.results.string(), ResultsHeader{});
  ContainerSurface surface;
  surface.vertices.assign(w.box.vertices().begin(), w.box.vertices().end());
  surface.triangles.assign(w.box.triangles().begin(), w.box.triangles().end());
  writer.writeContainerSurface(surface);
  for (std::size_t i = 0; i < w.points.size(); ++i) {
    writer.appendPoint(w.points[i]);
    for (const auto& s : w.snapshots[i]) writer.writeSnapshot(i, s);
  }
  writer.finish();
  return w;
}

std::unique_ptr<Element> readXdmf(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return XmlReader(text.str()).document();
}

TEST(XdmfWriter, EveryReferenceNamesADatasetOfTheDeclaredShape) {
  TempDir dir("pdamp-xdmf-");
  const Written w = writeResults(dir.path());
  const fs::path xdmf = xdmfPathFor(w.results.string());
  EXPECT_EQ(xdmf, dir.path() / "results.xdmf");
  EXPECT_EQ(writeXdmf(w.results.string(), xdmf.string()), 4u);

  const auto root = readXdmf(xdmf);
  ASSERT_EQ(root->name, "Xdmf");
  EXPECT_EQ(root->attr("Version"), "3.0");
  const Element* domain = root->first("Domain");
  ASSERT_NE(domain, nullptr);
  const auto temporal = domain->all("Grid");
  ASSERT_EQ(temporal.size(), 2u); // points 0 and 2; point 1 has no snapshots
  const std::vector<std::size_t> pointOf{0, 2};

  std::vector<const Element*> items;
  collectItems(*root, items);
  std::size_t hdfItems = 0;
  for (const Element* item : items) {
    if (item->attr("Format") != "HDF") continue;
    ++hdfItems;
    EXPECT_FALSE(fs::path(trim(item->text).substr(0, trim(item->text).find(':'))).is_absolute());
    checkHdfItem(*item, dir.path());
  }
  // Point 0: 3 x (position, radius, 2 velocities, 2 ratios, triangles); point 2: position, radius, triangles.
  EXPECT_EQ(hdfItems, 3u * 7u + 3u);

  for (std::size_t g = 0; g < temporal.size(); ++g) {
    const std::size_t i = pointOf[g];
    const PointRecord& p = w.points[i];
    SCOPED_TRACE("point " + std::to_string(i));
    EXPECT_EQ(temporal[g]->attr("CollectionType"), "Temporal");
    const auto steps = temporal[g]->all("Grid");
    ASSERT_EQ(steps.size(), w.snapshots[i].size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const ParticleSnapshot& snap = w.snapshots[i][k];
      const Element* time = steps[k]->first("Time");
      ASSERT_NE(time, nullptr);
      EXPECT_EQ(std::stod(time->attr("Value")), snap.time);

      const auto grids = steps[k]->all("Grid");
      ASSERT_EQ(grids.size(), 2u);
      const Element& particles = *grids[0];
      EXPECT_EQ(particles.attr("Name"), "particles");
      const Element* topology = particles.first("Topology");
      ASSERT_NE(topology, nullptr);
      EXPECT_EQ(topology->attr("TopologyType"), "Polyvertex");
      const std::size_t n = snap.position.size();
      EXPECT_EQ(topology->attr("NumberOfElements"), std::to_string(n));
      const std::vector<double> ids = numbers(topology->first("DataItem")->text);
      ASSERT_EQ(ids.size(), n);
      for (std::size_t j = 0; j < n; ++j) EXPECT_EQ(ids[j], static_cast<double>(j));
      const std::string group =
          "/snapshots/" + std::string(i == 0 ? "0000" : "0002") + "/000" + std::to_string(k);
      EXPECT_EQ(checkHdfItem(*particles.first("Geometry")->first("DataItem"), dir.path()),
                group + "/position_m");
      std::map<std::string, std::string> attributes;
      for (const Element* a : particles.all("Attribute"))
        attributes[a->attr("Name")] = checkHdfItem(*a->first("DataItem"), dir.path());
      std::map<std::string, std::string> expected{{"radius", group + "/radius_m"}};
      if (!snap.velocity.empty()) {
        expected["velocity"] = group + "/velocity_m_s";
        expected["relative_velocity"] = group + "/relative_velocity_m_s";
        expected["speed_ratio"] = group + "/speed_ratio";
        expected["relative_speed_ratio"] = group + "/relative_speed_ratio";
      }
      EXPECT_EQ(attributes, expected);

      // The container: the stored triangles, the box's vertices moved to X sin(Omega t) along the direction.
      const Element& container = *grids[1];
      EXPECT_EQ(container.attr("Name"), "container");
      EXPECT_EQ(container.first("Topology")->attr("TopologyType"), "Triangle");
      EXPECT_EQ(checkHdfItem(*container.first("Topology")->first("DataItem"), dir.path()),
                "/container_surface/triangles");
      const Element* placed = container.first("Geometry")->first("DataItem");
      EXPECT_EQ(placed->attr("Format"), "XML");
      EXPECT_EQ(dimensions(*placed), (std::vector<hsize_t>{8, 3}));
      const std::vector<double> v = numbers(placed->text);
      ASSERT_EQ(v.size(), 24u);
      const Vec3 offset =
          p.amplitude * std::sin(2 * std::numbers::pi * p.frequencyHz * snap.time) * p.direction;
      for (int j = 0; j < 8; ++j)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(v[3 * j + c], w.box.vertex(j)[c] + offset[c], 1e-15) << "vertex " << j;
    }
  }
}

TEST(XdmfWriter, AnXdmfFileInAnotherFolderNamesTheResultsFileRelativeToIt) {
  TempDir dir("pdamp-xdmf-");
  const Written w = writeResults(dir.path());
  fs::create_directories(dir.path() / "views");
  const fs::path xdmf = dir.path() / "views" / "snapshots.xdmf";
  writeXdmf(w.results.string(), xdmf.string());
  const auto root = readXdmf(xdmf);
  std::vector<const Element*> items;
  collectItems(*root, items);
  for (const Element* item : items) {
    if (item->attr("Format") != "HDF") continue;
    EXPECT_EQ(trim(item->text).rfind("../results.h5:", 0), 0u) << item->text;
    checkHdfItem(*item, xdmf.parent_path());
  }
}

TEST(XdmfWriter, AFileWithoutSnapshotsOrMissingIsAnInputErrorNamingIt) {
  TempDir dir("pdamp-xdmf-");
  const std::string bare = (dir.path() / "bare.h5").string();
  {
    ResultsWriter writer(bare, ResultsHeader{});
    writer.appendPoint(testPoint(100, 2.5e-4, Vec3(1, 0, 0)));
    writer.finish();
  }
  const std::string xdmf = (dir.path() / "bare.xdmf").string();
  for (const std::string& file : {bare, (dir.path() / "missing.h5").string()}) {
    try {
      writeXdmf(file, xdmf);
      ADD_FAILURE() << "no error for " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(xdmf));
}

} // namespace
} // namespace pdamp

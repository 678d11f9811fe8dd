// `pdamp plot`: on small synthetic results files (a 3 x 4 frequency x Gamma grid, one case or two, with
// realisations, unfinished, or a list of points) it writes the eta*, mode and split maps as PNG and PDF
// (signatures and sizes checked) where asked, says what it found (grid, cases, realisations, the eta* maximum
// of each case, the X_opt line) and warns about an unfinished file; bad input (a missing file, not a results
// file, no points, an unknown --what or option) stops with exit code 2 and a message naming the problem.
//
// The study datasets (item_id, case_index, point_index, realisation, case_label) and the container numbers
// (n_max, kappa, clearance_m, length_m) are written into the files with h5py after the ResultsWriter has
// closed them, so the test runs against files with and without them whatever the writer records itself.
#include "results/ResultsWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";
const std::vector<double> kFrequencies{40, 100, 250};
const std::vector<double> kGammas{1, 3, 10, 30};

class TempDir {
public:
  TempDir()
      : path_(fs::temp_directory_path() / ("pdamp-plot-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  fs::path path_;
};

struct Outcome {
  int exitCode = -1;
  std::string output; // stdout and stderr
};

// Runs `pdamp plot ARGS` (no file name here needs shell quoting).
Outcome plot(const std::string& args) {
  Outcome o;
  FILE* p = ::popen((kPdamp + " plot " + args + " 2>&1").c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.output += buf.data();
  const int status = ::pclose(p);
  o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

bool plottingAvailable() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, h5py, numpy' >/dev/null 2>&1") == 0;
}

// Where each row of a file sits in its study (what the extended /points datasets record).
struct Place {
  long item = 0, caseIndex = 0, point = 0, realisation = 0;
  std::string label;
};

// eta* of point (i, j) (frequency i, Gamma j) of a case: case 0 peaks at 40 Hz, Gamma = 30 (0.8), case 1 at
// 250 Hz, Gamma = 1 (0.6); realisations add +-0.02.
double etaStar(std::size_t c, std::size_t i, std::size_t j, long realisation) {
  const double di = static_cast<double>(i), dj = static_cast<double>(j);
  const double base = c == 0 ? 0.2 + 0.2 * dj - 0.05 * di : 0.2 + 0.2 * di - 0.05 * dj;
  return base + (realisation == 0 ? 0.0 : (realisation % 2 ? 0.02 : -0.02));
}

const char* mode(std::size_t i, std::size_t j) {
  if (j == 0) return i == 0 ? "solid-like" : "local-fluidization";
  if (j == 1) return "global-fluidization";
  if (j == 2) return i == 0 ? "transition" : "global-fluidization";
  return i == 0 ? "bouncing-bed" : "decoupled";
}

struct Study {
  std::size_t cases = 1;
  long realisations = 1;
  bool shuffle = false;      // append the rows out of item order (as threads finish)
  bool studyDatasets = true; // write item_id, case_index, ... (otherwise: as an older file)
  bool containerNumbers = true;
  bool finish = true;        // false: the writer is destroyed unfinished
  std::size_t dropFirst = 0; // leave out the first items (a list of points, not a grid)
};

// Writes a results file of the study and returns its path.
std::string writeStudy(const TempDir& dir, const std::string& name, const Study& s) {
  const std::string path = dir.file(name + ".h5");
  std::vector<PointRecord> records;
  std::vector<Place> places;
  long item = 0;
  for (std::size_t c = 0; c < s.cases; ++c)
    for (long r = 0; r < s.realisations; ++r)
      for (std::size_t i = 0; i < kFrequencies.size(); ++i)
        for (std::size_t j = 0; j < kGammas.size(); ++j, ++item) {
          if (static_cast<std::size_t>(item) < s.dropFirst) continue;
          PointRecord p;
          p.frequencyHz = kFrequencies[i];
          p.gamma = kGammas[j];
          const double omega = 2 * 3.141592653589793 * p.frequencyHz;
          p.amplitude = p.gamma * 9.81 / (omega * omega);
          p.etaStar = etaStar(c, i, j, r);
          p.motionMode = mode(i, j);
          p.normalPerCycle =
              1e-3 * (0.4 + 0.4 * static_cast<double>(j)); // 0.4 to 1.6 times the friction share
          p.frictionPerCycle = 1e-3;
          p.dt = 1e-6;
          records.push_back(p);
          const long point = static_cast<long>(i * kGammas.size() + j);
          places.push_back({item, static_cast<long>(c), point, r, c == 0 ? "mu = 0.1" : "mu = 0.3"});
        }
  std::vector<std::size_t> order(records.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (s.shuffle) { // a fixed permutation: even items first, then odd ones, each backwards
    std::stable_partition(order.begin(), order.end(), [](std::size_t k) { return k % 2 == 1; });
    std::reverse(order.begin(), order.end());
  }
  {
    ResultsWriter w(path, ResultsHeader{"test", "synthetic", "", "", Vec3(0, 0, -9.81)});
    for (std::size_t k : order) w.appendPoint(records[k]);
    if (s.finish) w.finish();
  }
  // The study datasets and container numbers, in the layout docs/results-file.md gives them.
  const std::string table = dir.file(name + ".places");
  {
    std::ofstream out(table);
    for (std::size_t k : order)
      out << places[k].item << '\t' << places[k].caseIndex << '\t' << places[k].point << '\t'
          << places[k].realisation << '\t' << places[k].label << '\n';
  }
  const std::string script = dir.file("patch.py");
  {
    std::ofstream py(script);
    py << "import sys, h5py, numpy as np\n"
          "path, table, study, container, items = sys.argv[1], sys.argv[2], sys.argv[3] == '1', "
          "sys.argv[4] == '1', int(sys.argv[5])\n"
          "rows = [line.rstrip('\\n').split('\\t') for line in open(table)]\n"
          "with h5py.File(path, 'r+') as f:\n"
          "    p = f['points']\n"
          "    for name in ('item_id', 'case_index', 'point_index', 'realisation', 'case_label'):\n"
          "        if name in p: del p[name]\n"
          "    for name in ('item_count', 'n_max', 'kappa', 'clearance_m', 'length_m'):\n"
          "        if name in f.attrs: del f.attrs[name]\n"
          "    if study:\n"
          "        for k, name in enumerate(('item_id', 'case_index', 'point_index', 'realisation')):\n"
          "            p.create_dataset(name, data=np.array([int(r[k]) for r in rows], dtype=np.int64))\n"
          "        p.create_dataset('case_label', data=[r[4] for r in rows], dtype=h5py.string_dtype())\n"
          "        f.attrs['item_count'] = np.uint64(items)\n"
          "    if container:\n"
          "        f.attrs['n_max'] = np.int64(65)\n"
          "        f.attrs['kappa'] = 1 - 58 / 65\n"
          "        f.attrs['length_m'] = 0.04\n"
          "        f.attrs['clearance_m'] = 0.04 * (1 - 58 / 65)\n";
  }
  const std::string command = "/usr/bin/python3 " + script + " " + path + " " + table + " " +
                              (s.studyDatasets ? "1" : "0") + " " + (s.containerNumbers ? "1" : "0") + " " +
                              std::to_string(item);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return path;
}

bool startsWith(const std::string& path, const std::string& signature) {
  std::ifstream in(path, std::ios::binary);
  std::string head(signature.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  return in.gcount() == static_cast<std::streamsize>(head.size()) && head == signature;
}

bool isPng(const std::string& path) {
  return startsWith(path, "\x89PNG\r\n\x1a\n");
}

bool isPdf(const std::string& path) {
  if (!startsWith(path, "%PDF-")) return false;
  std::ifstream in(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return all.find("%%EOF", all.size() > 64 ? all.size() - 64 : 0) != std::string::npos;
}

bool has(const Outcome& o, const std::string& fragment) {
  return o.output.find(fragment) != std::string::npos;
}

TEST(PlotCommand, WritesTheThreeMapsAsPngAndPdfBesideTheResultsFile) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  const std::string results = writeStudy(dir, "grid", Study{});
  const Outcome o = plot(results + " --format both");
  ASSERT_EQ(o.exitCode, 0) << o.output;
  for (const char* what : {"etastar", "modes", "split"}) {
    const std::string png = dir.file(std::string("grid_") + what + ".png");
    const std::string pdf = dir.file(std::string("grid_") + what + ".pdf");
    SCOPED_TRACE(what);
    EXPECT_TRUE(isPng(png)) << o.output;
    EXPECT_TRUE(isPdf(pdf)) << o.output;
    EXPECT_GT(fs::file_size(png), 20000u);
    EXPECT_GT(fs::file_size(pdf), 5000u);
    EXPECT_TRUE(has(o, "wrote " + png)) << o.output;
    EXPECT_TRUE(has(o, "wrote " + pdf)) << o.output;
  }
  EXPECT_TRUE(has(o, "12 point(s), 3 x 4 grid (f x Gamma), 1 realisation")) << o.output;
  EXPECT_TRUE(has(o, "max eta* = 0.8 (star) at f = 40 Hz, Gamma = 30")) << o.output;
  // kappa = 1 - 58/65, h = kappa 40 mm = 4.308 mm, X_opt = h/pi = 1.371 mm (docs/design-rule.md).
  EXPECT_TRUE(has(o, "X_opt = h/pi = 1.37 mm")) << o.output;
  EXPECT_FALSE(has(o, "INCOMPLETE")) << o.output;
}

TEST(PlotCommand, TwoCasesInAnyRowOrderGetOnePanelEachAndTheirOwnMaxima) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  Study s;
  s.cases = 2;
  s.shuffle = true;
  const std::string results = writeStudy(dir, "cases", s);
  const std::string out = dir.file("maps");
  const Outcome o = plot(results + " --what etastar --out-dir " + out);
  ASSERT_EQ(o.exitCode, 0) << o.output;
  EXPECT_TRUE(isPng(out + "/cases_etastar.png")) << o.output;
  EXPECT_GT(fs::file_size(out + "/cases_etastar.png"), 20000u);
  EXPECT_FALSE(fs::exists(out + "/cases_modes.png"));
  EXPECT_FALSE(fs::exists(out + "/cases_etastar.pdf"));
  EXPECT_FALSE(fs::exists(dir.file("cases_etastar.png")));
  EXPECT_TRUE(has(o, "case 0 (mu = 0.1): 12 point(s), 3 x 4 grid")) << o.output;
  EXPECT_TRUE(has(o, "case 1 (mu = 0.3): 12 point(s), 3 x 4 grid")) << o.output;
  EXPECT_TRUE(has(o, "max eta* = 0.8 (star) at f = 40 Hz, Gamma = 30")) << o.output;
  EXPECT_TRUE(has(o, "max eta* = 0.6 (star) at f = 250 Hz, Gamma = 1")) << o.output;
}

TEST(PlotCommand, RealisationsAreAveragedAndTheirSpreadDrawn) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  Study s;
  s.realisations = 3; // +0, +0.02, -0.02: the mean is the base value
  s.shuffle = true;
  const std::string results = writeStudy(dir, "real", s);
  const Outcome o = plot(results + " --what etastar --format pdf");
  ASSERT_EQ(o.exitCode, 0) << o.output;
  EXPECT_TRUE(isPdf(dir.file("real_etastar.pdf"))) << o.output;
  EXPECT_TRUE(has(o, "12 point(s), 3 x 4 grid (f x Gamma), 3 realisations")) << o.output;
  EXPECT_TRUE(has(o, "max eta* = 0.8 (star) at f = 40 Hz, Gamma = 30")) << o.output;
}

TEST(PlotCommand, OlderFilesAndPointListsAreDrawnAndAnUnfinishedRunIsFlagged) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  Study old;
  old.studyDatasets = false;
  old.containerNumbers = false;
  const std::string oldFile = writeStudy(dir, "old", old);
  const Outcome a = plot(oldFile + " --what modes");
  ASSERT_EQ(a.exitCode, 0) << a.output;
  EXPECT_TRUE(isPng(dir.file("old_modes.png"))) << a.output;
  EXPECT_TRUE(has(a, "synthetic: 12 point(s), 3 x 4 grid")) << a.output;
  EXPECT_TRUE(has(a, "no X_opt line: the file records no container numbers")) << a.output;

  Study unfinished;
  unfinished.finish = false;
  unfinished.dropFirst = 3; // 9 of the 12 cells: markers instead of contours
  const std::string part = writeStudy(dir, "part", unfinished);
  const Outcome b = plot(part + " --what all");
  ASSERT_EQ(b.exitCode, 0) << b.output;
  EXPECT_TRUE(has(b, "warning: " + part + " is INCOMPLETE")) << b.output;
  EXPECT_TRUE(has(b, "9 point(s), list of points")) << b.output;
  for (const char* what : {"etastar", "modes", "split"})
    EXPECT_TRUE(isPng(dir.file(std::string("part_") + what + ".png"))) << what << "\n" << b.output;
}

TEST(PlotCommand, BadInputIsExitCode2WithAClearMessage) {
  TempDir dir;
  const std::string missing = dir.file("missing.h5");
  const std::string text = dir.file("notes.h5");
  std::ofstream(text) << "not a results file\n";
  const std::string empty = dir.file("empty.h5");
  {
    ResultsWriter w(empty, ResultsHeader{"test", "empty", "", "", Vec3(0, 0, -9.81)});
    w.finish();
  }
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases{
      {missing, missing + ": no such results file"},
      {text, text + ": not an HDF5 file, so not a pdamp results file"},
      {empty, empty + ": the file has no finished points to draw"},
      {empty + " --what eta", "--what needs one of etastar, modes, split, all, got 'eta'"},
      {empty + " --format svg", "--format needs one of png, pdf, both, got 'svg'"},
      {empty + " --colour red", "unknown option '--colour'"},
      {empty + " --out-dir", "--out-dir needs a value"},
      {"", "no results file given"},
  };
  for (const Case& c : cases) {
    const Outcome o = plot(c.args);
    SCOPED_TRACE(c.args);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_TRUE(has(o, c.fragment)) << o.output;
  }
}

} // namespace
} // namespace pdamp

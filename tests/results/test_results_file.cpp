// The HDF5 results file (docs/results-file.md): every field survives a round trip bit for bit, time series
// and snapshots too, a run killed half-way leaves its finished points readable and the file marked
// incomplete, and files that are missing, not HDF5 or not pdamp's give InputError naming the file.
#include "core/Errors.h"
#include "results/ResultsReader.h"
#include "results/ResultsWriter.h"
#include "tests/results/ResultsTestData.h"
#include "tests/results/ScratchDir.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <bit>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sys/wait.h>
#include <unistd.h>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

TEST(ResultsFile, EveryFieldRoundTripsExactly) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("sub/dir/run.h5"); // parent directories are created
  const ResultsHeader h = testHeader();
  constexpr int kPoints = 5;
  {
    ResultsWriter w(path, h);
    for (int k = 0; k < kPoints; ++k) EXPECT_EQ(w.appendPoint(testPoint(k)), static_cast<std::size_t>(k));
    EXPECT_EQ(w.pointCount(), static_cast<std::size_t>(kPoints));
    w.finish();
    EXPECT_THROW(w.appendPoint(testPoint(0)), std::logic_error); // closed
  }
  const ResultsReader r(path);
  const ResultsInfo& info = r.info();
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(info.status, "complete");
  EXPECT_EQ(info.format, "pdamp-results");
  EXPECT_EQ(info.formatVersion, kResultsFormatVersion);
  EXPECT_EQ(info.programVersion, h.programVersion);
  EXPECT_EQ(info.scenarioName, h.scenarioName);
  EXPECT_EQ(info.scenarioFile, h.scenarioFile);
  EXPECT_EQ(info.scenarioText, h.scenarioText);
  ASSERT_EQ(info.createdUtc.size(), 20u) << info.createdUtc; // 2025-01-31T12:00:00Z
  EXPECT_EQ(info.createdUtc[10], 'T');
  EXPECT_EQ(info.createdUtc.back(), 'Z');
  EXPECT_EQ(info.finishedUtc.size(), 20u) << info.finishedUtc;
  ASSERT_EQ(r.points().size(), static_cast<std::size_t>(kPoints));
  for (int k = 0; k < kPoints; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    expectSamePoint(r.points()[k], testPoint(k));
  }
  EXPECT_FALSE(r.hasSeries(0));
  EXPECT_EQ(r.snapshotCount(0), 0u);
}

TEST(ResultsFile, AFinishedRunWithNoPointsIsComplete) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("empty.h5");
  ResultsWriter(path, testHeader()).finish();
  const ResultsReader r(path);
  EXPECT_TRUE(r.complete());
  EXPECT_TRUE(r.points().empty());
}

TEST(ResultsFile, SeriesAndSnapshotsRoundTripExactly) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("series.h5");
  // Point 0: every column, longer than one chunk; point 2: only t and the force; point 1: none.
  PointSeries full;
  const std::size_t n = 20011;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 1e-6 * static_cast<double>(i);
    full.t.push_back(t);
    full.containerForce.push_back(std::sin(628.3 * t) + 1e-3 * static_cast<double>(i % 7));
    full.containerVelocity.push_back(std::cos(628.3 * t));
    full.containerAcceleration.push_back(-628.3 * std::sin(628.3 * t));
    full.containerWork.push_back(1e-4 * t + 1.0 / 3.0);
    full.normalDissipation.push_back(0.9e-4 * t);
    full.frictionDissipation.push_back(0.1e-4 * t + 1e-17 * static_cast<double>(i));
    full.kineticEnergy.push_back(1e-3 * (1.0 + std::sin(1.7 * static_cast<double>(i))));
  }
  PointSeries partial;
  partial.t = {0.0, 0.5, 1.0};
  partial.containerForce = {1.0 / 3.0, -2.0, std::numeric_limits<double>::quiet_NaN()};

  ParticleSnapshot s0, s1;
  s0.time = 0.0123;
  for (int i = 0; i < 50; ++i) {
    const double x = i / 17.0;
    s0.position.emplace_back(x, -x / 3.0, 1e-3 * i);
    s0.radius.push_back(1e-3 + 1e-6 * i);
    s0.velocity.emplace_back(0.1 * x, 0.2, -x);
    s0.relativeVelocity.emplace_back(-0.1 * x, 0.3, x / 7.0);
  }
  s1.time = 0.0456;
  s1.position = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
  s1.radius = {0.001, 0.002}; // no velocities: omitted

  {
    ResultsWriter w(path, testHeader());
    w.writeSeries(0, full); // the point about to be appended
    w.appendPoint(testPoint(0));
    w.appendPoint(testPoint(1));
    w.writeSnapshot(1, s0);
    w.writeSnapshot(1, s1);
    w.appendPoint(testPoint(2));
    w.writeSeries(2, partial);                                      // an appended point
    EXPECT_THROW(w.writeSeries(2, partial), std::invalid_argument); // once per point
    EXPECT_THROW(w.writeSeries(7, partial), std::invalid_argument); // no such point
    PointSeries bad = partial;
    bad.kineticEnergy = {1.0};
    EXPECT_THROW(w.writeSeries(3, bad), std::invalid_argument); // column length differs from t
    ParticleSnapshot badSnap = s1;
    badSnap.radius.pop_back();
    EXPECT_THROW(w.writeSnapshot(2, badSnap), std::invalid_argument);
    w.finish();
  }
  const ResultsReader r(path);
  ASSERT_EQ(r.points().size(), 3u);
  ASSERT_TRUE(r.hasSeries(0));
  EXPECT_FALSE(r.hasSeries(1));
  ASSERT_TRUE(r.hasSeries(2));
  EXPECT_FALSE(r.hasSeries(3));
  const PointSeries a = r.series(0);
  expectSameValues(a.t, full.t, "t");
  expectSameValues(a.containerForce, full.containerForce, "force");
  expectSameValues(a.containerVelocity, full.containerVelocity, "velocity");
  expectSameValues(a.containerAcceleration, full.containerAcceleration, "acceleration");
  expectSameValues(a.containerWork, full.containerWork, "work");
  expectSameValues(a.normalDissipation, full.normalDissipation, "normal");
  expectSameValues(a.frictionDissipation, full.frictionDissipation, "friction");
  expectSameValues(a.kineticEnergy, full.kineticEnergy, "kinetic");
  const PointSeries b = r.series(2);
  expectSameValues(b.t, partial.t, "t");
  expectSameValues(b.containerForce, partial.containerForce, "force");
  EXPECT_TRUE(b.containerVelocity.empty());
  EXPECT_TRUE(b.kineticEnergy.empty());
  expectInputError([&] { (void)r.series(1); }, path, "no time series");

  EXPECT_EQ(r.snapshotCount(0), 0u);
  ASSERT_EQ(r.snapshotCount(1), 2u);
  const ParticleSnapshot c0 = r.snapshot(1, 0), c1 = r.snapshot(1, 1);
  EXPECT_SAME(c0.time, s0.time);
  expectSameVectors(c0.position, s0.position, "position");
  expectSameValues(c0.radius, s0.radius, "radius");
  expectSameVectors(c0.velocity, s0.velocity, "velocity");
  expectSameVectors(c0.relativeVelocity, s0.relativeVelocity, "relative velocity");
  EXPECT_SAME(c1.time, s1.time);
  expectSameVectors(c1.position, s1.position, "position");
  expectSameValues(c1.radius, s1.radius, "radius");
  EXPECT_TRUE(c1.velocity.empty());
  EXPECT_TRUE(c1.relativeVelocity.empty());
  expectInputError([&] { (void)r.snapshot(1, 2); }, path, "no snapshot 2");
}

// --- the documented layout, read with HDF5's C API directly (not through ResultsReader), so a field stored
// under the wrong name, type or units fails here even though the round trip above would pass ---------------

struct RawId {
  RawId(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  hid_t id;
  herr_t (*close)(hid_t);
  ~RawId() {
    if (id >= 0) close(id);
  }
  RawId(const RawId&) = delete;
  RawId& operator=(const RawId&) = delete;
};

std::string rawStringAttr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "<missing>";
  const RawId a{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  const RawId ft{H5Aget_type(a.id), H5Tclose};
  if (H5Tget_class(ft.id) != H5T_STRING || H5Tis_variable_str(ft.id) <= 0) return "<not a variable string>";
  if (H5Tget_cset(ft.id) != H5T_CSET_UTF8) return "<not UTF-8>";
  char* c = nullptr;
  if (H5Aread(a.id, ft.id, &c) < 0) return "<unreadable>";
  std::string v = c;
  H5free_memory(c);
  return v;
}

long long rawIntAttr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return -999;
  const RawId a{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  const RawId ft{H5Aget_type(a.id), H5Tclose};
  if (H5Tget_class(ft.id) != H5T_INTEGER) return -998;
  long long v = 0;
  H5Aread(a.id, H5T_NATIVE_LLONG, &v);
  return v;
}

std::vector<hsize_t> rawDims(hid_t ds) {
  const RawId space{H5Dget_space(ds), H5Sclose};
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  return dims;
}

std::vector<double> rawDoubles(hid_t ds) {
  std::size_t n = 1;
  for (hsize_t d : rawDims(ds)) n *= d;
  std::vector<double> v(n);
  H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  return v;
}

TEST(ResultsFile, TheFileHasTheDocumentedLayout) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("layout.h5");
  const ResultsHeader h = testHeader();
  constexpr int kPoints = 3;
  PointSeries series;
  series.t = {0.0, 1e-3, 2e-3};
  series.containerForce = {1, 2, 3};
  series.containerVelocity = {4, 5, 6};
  series.containerAcceleration = {7, 8, 9};
  series.containerWork = {10, 11, 12};
  series.normalDissipation = {13, 14, 15};
  series.frictionDissipation = {16, 17, 18};
  series.kineticEnergy = {19, 20, 21};
  ParticleSnapshot snap;
  snap.time = 0.25;
  snap.position = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
  snap.radius = {0.5, 0.75};
  snap.velocity = {Vec3(7, 8, 9), Vec3(10, 11, 12)};
  snap.relativeVelocity = {Vec3(13, 14, 15), Vec3(16, 17, 18)};
  {
    ResultsWriter w(path, h);
    for (int k = 0; k < kPoints; ++k) w.appendPoint(testPoint(k));
    w.writeSeries(0, series);
    w.writeSnapshot(1, snap);
    w.finish();
  }
  const RawId file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(file.id, 0);
  EXPECT_EQ(rawStringAttr(file.id, "format"), "pdamp-results");
  EXPECT_EQ(rawIntAttr(file.id, "format_version"), 1);
  EXPECT_EQ(rawStringAttr(file.id, "program_version"), h.programVersion);
  EXPECT_EQ(rawStringAttr(file.id, "scenario_name"), h.scenarioName);
  EXPECT_EQ(rawStringAttr(file.id, "scenario_file"), h.scenarioFile);
  EXPECT_EQ(rawStringAttr(file.id, "scenario_text"), h.scenarioText);
  EXPECT_EQ(rawStringAttr(file.id, "created_utc").size(), 20u);
  EXPECT_EQ(rawStringAttr(file.id, "finished_utc").size(), 20u);
  EXPECT_EQ(rawStringAttr(file.id, "status"), "complete");
  EXPECT_EQ(rawIntAttr(file.id, "complete"), 1);

  const RawId points{H5Gopen2(file.id, "points", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(points.id, 0);
  EXPECT_EQ(rawIntAttr(points.id, "count"), kPoints);
  struct Column {
    const char* name;
    std::function<double(const PointRecord&)> value;
    const char* units;
  };
  const std::vector<Column> columns{
      {"frequency_hz", [](const PointRecord& p) { return p.frequencyHz; }, "Hz"},
      {"gamma", [](const PointRecord& p) { return p.gamma; }, "1"},
      {"amplitude_m", [](const PointRecord& p) { return p.amplitude; }, "m"},
      {"eta_star", [](const PointRecord& p) { return p.etaStar; }, "1"},
      {"loss_factor", [](const PointRecord& p) { return p.lossFactor; }, "1"},
      {"m_eff_ratio", [](const PointRecord& p) { return p.mEffRatio; }, "1"},
      {"e_diss_cycle_J", [](const PointRecord& p) { return p.eDissPerCycle; }, "J"},
      {"e_diss_ledger_J", [](const PointRecord& p) { return p.eDissLedgerPerCycle; }, "J"},
      {"dissipation_normal_J", [](const PointRecord& p) { return p.normalPerCycle; }, "J"},
      {"dissipation_friction_J", [](const PointRecord& p) { return p.frictionPerCycle; }, "J"},
      {"container_work_J", [](const PointRecord& p) { return p.containerWorkPerCycle; }, "J"},
      {"ledger_residual_ratio", [](const PointRecord& p) { return p.ledgerResidualRatio; }, "1"},
      {"dt_s", [](const PointRecord& p) { return p.dt; }, "s"},
      {"wall_s", [](const PointRecord& p) { return p.wallSeconds; }, "s"},
  };
  for (const Column& c : columns) {
    SCOPED_TRACE(c.name);
    const RawId ds{H5Dopen2(points.id, c.name, H5P_DEFAULT), H5Dclose};
    ASSERT_GE(ds.id, 0);
    EXPECT_EQ(rawDims(ds.id), (std::vector<hsize_t>{kPoints}));
    EXPECT_EQ(rawStringAttr(ds.id, "units"), c.units);
    const std::vector<double> v = rawDoubles(ds.id);
    for (int k = 0; k < kPoints; ++k) EXPECT_SAME(v[k], c.value(testPoint(k)));
  }
  {
    const RawId ds{H5Dopen2(points.id, "direction", H5P_DEFAULT), H5Dclose};
    EXPECT_EQ(rawDims(ds.id), (std::vector<hsize_t>{kPoints, 3}));
    const std::vector<double> v = rawDoubles(ds.id);
    for (int k = 0; k < kPoints; ++k)
      for (int i = 0; i < 3; ++i) EXPECT_SAME(v[3 * k + i], testPoint(k).direction[i]);
  }
  for (const char* name : {"seed", "steps"}) {
    SCOPED_TRACE(name);
    const RawId ds{H5Dopen2(points.id, name, H5P_DEFAULT), H5Dclose};
    const RawId t{H5Dget_type(ds.id), H5Tclose};
    EXPECT_EQ(H5Tget_class(t.id), H5T_INTEGER);
    EXPECT_EQ(H5Tget_size(t.id), 8u);
    EXPECT_EQ(H5Tget_sign(t.id), std::string(name) == "seed" ? H5T_SGN_NONE : H5T_SGN_2);
    std::vector<unsigned long long> v(kPoints);
    H5Dread(ds.id, H5T_NATIVE_ULLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (int k = 0; k < kPoints; ++k)
      EXPECT_EQ(v[k], std::string(name) == "seed" ? testPoint(k).seed
                                                  : static_cast<unsigned long long>(testPoint(k).steps));
  }
  for (const char* name : {"case_parameters", "motion_mode", "motion_mode_metrics"}) {
    SCOPED_TRACE(name);
    const RawId ds{H5Dopen2(points.id, name, H5P_DEFAULT), H5Dclose};
    const RawId t{H5Dget_type(ds.id), H5Tclose};
    ASSERT_EQ(H5Tget_class(t.id), H5T_STRING);
    ASSERT_GT(H5Tis_variable_str(t.id), 0);
    EXPECT_EQ(H5Tget_cset(t.id), H5T_CSET_UTF8);
    std::vector<char*> v(kPoints, nullptr);
    ASSERT_GE(H5Dread(ds.id, t.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    for (int k = 0; k < kPoints; ++k) {
      const PointRecord p = testPoint(k);
      const std::string want = std::string(name) == "case_parameters" ? p.caseParameters
                               : std::string(name) == "motion_mode"   ? p.motionMode
                                                                      : p.motionModeMetrics;
      EXPECT_EQ(std::string(v[k]), want);
      H5free_memory(v[k]);
    }
  }

  const RawId s{H5Gopen2(file.id, "series/0000", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(s.id, 0);
  EXPECT_EQ(rawIntAttr(s.id, "samples"), 3);
  const std::vector<std::pair<const char*, const char*>> seriesColumns{
      {"t_s", "s"},
      {"container_force_N", "N"},
      {"container_velocity_m_s", "m/s"},
      {"container_acceleration_m_s2", "m/s^2"},
      {"container_work_J", "J"},
      {"dissipation_normal_J", "J"},
      {"dissipation_friction_J", "J"},
      {"kinetic_energy_J", "J"}};
  const std::vector<const std::vector<double>*> seriesValues{&series.t,
                                                             &series.containerForce,
                                                             &series.containerVelocity,
                                                             &series.containerAcceleration,
                                                             &series.containerWork,
                                                             &series.normalDissipation,
                                                             &series.frictionDissipation,
                                                             &series.kineticEnergy};
  for (std::size_t i = 0; i < seriesColumns.size(); ++i) {
    SCOPED_TRACE(seriesColumns[i].first);
    const RawId ds{H5Dopen2(s.id, seriesColumns[i].first, H5P_DEFAULT), H5Dclose};
    ASSERT_GE(ds.id, 0);
    EXPECT_EQ(rawStringAttr(ds.id, "units"), seriesColumns[i].second);
    EXPECT_EQ(rawDoubles(ds.id), *seriesValues[i]);
  }

  const RawId g{H5Gopen2(file.id, "snapshots/0001/0000", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(g.id, 0);
  EXPECT_EQ(rawIntAttr(g.id, "particles"), 2);
  {
    const RawId a{H5Aopen(g.id, "time_s", H5P_DEFAULT), H5Aclose};
    double t = 0;
    H5Aread(a.id, H5T_NATIVE_DOUBLE, &t);
    EXPECT_EQ(t, 0.25);
  }
  const std::vector<std::pair<const char*, std::vector<double>>> snapColumns{
      {"position_m", {1, 2, 3, 4, 5, 6}},
      {"radius_m", {0.5, 0.75}},
      {"velocity_m_s", {7, 8, 9, 10, 11, 12}},
      {"relative_velocity_m_s", {13, 14, 15, 16, 17, 18}}};
  for (const auto& [name, want] : snapColumns) {
    SCOPED_TRACE(name);
    const RawId ds{H5Dopen2(g.id, name, H5P_DEFAULT), H5Dclose};
    ASSERT_GE(ds.id, 0);
    const std::vector<hsize_t> dims = want.size() == 2 ? std::vector<hsize_t>{2} : std::vector<hsize_t>{2, 3};
    EXPECT_EQ(rawDims(ds.id), dims);
    EXPECT_EQ(rawDoubles(ds.id), want);
  }
}

// A child process writes two points and is killed (SIGKILL: no destructor, no HDF5 close, no exit handlers)
// while it still holds the file open. The file is readable while the child lives and after its death, as
// incomplete with exactly the finished points.
TEST(ResultsFile, AKilledRunLeavesItsFinishedPointsMarkedIncomplete) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("killed.h5");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    int code = 0;
    try {
      ResultsWriter w(path, testHeader());
      w.appendPoint(testPoint(0));
      w.writeSeries(1, PointSeries{{0.0, 1.0}, {2.0, 3.0}, {}, {}, {}, {}, {}, {}});
      w.appendPoint(testPoint(1));
      const char byte = 1;
      if (::write(ready[1], &byte, 1) != 1) code = 2;
      ::pause(); // wait for the kill, file open
    } catch (...) {
      code = 1;
    }
    ::_exit(code);
  }
  ::close(ready[1]);
  char byte = 0;
  const bool childReady = ::read(ready[0], &byte, 1) == 1;
  ::close(ready[0]);
  auto check = [&](const char* when) {
    SCOPED_TRACE(when);
    const ResultsReader r(path);
    EXPECT_FALSE(r.complete());
    EXPECT_EQ(r.info().status, "running");
    ASSERT_EQ(r.points().size(), 2u);
    expectSamePoint(r.points()[0], testPoint(0));
    expectSamePoint(r.points()[1], testPoint(1));
    EXPECT_TRUE(r.hasSeries(1));
    EXPECT_EQ(r.series(1).containerForce, (std::vector<double>{2.0, 3.0}));
  };
  if (childReady) check("while the writer is alive");
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(childReady) << "the child failed before writing its points, exit status " << status;
  ASSERT_TRUE(WIFSIGNALED(status));
  check("after the writer was killed");
}

TEST(ResultsFile, AFailedRunRecordsItsMessageAndIsIncomplete) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("failed.h5");
  {
    ResultsWriter w(path, testHeader());
    w.appendPoint(testPoint(0));
    w.fail("numerical failure: overlap exceeded 10 % of a radius");
  }
  const ResultsReader r(path);
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.info().status, "failed: numerical failure: overlap exceeded 10 % of a radius");
  EXPECT_EQ(r.points().size(), 1u);
  EXPECT_EQ(r.info().finishedUtc.size(), 20u);
}

TEST(ResultsFile, AWriterDestroyedBeforeFinishMarksTheFileFailed) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("unwound.h5");
  try {
    ResultsWriter w(path, testHeader());
    w.appendPoint(testPoint(0));
    w.appendPoint(testPoint(1));
    throw std::runtime_error("simulated exception mid-study");
  } catch (const std::runtime_error&) {
  }
  const ResultsReader r(path);
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.info().status, "failed: closed before the run finished");
  EXPECT_EQ(r.points().size(), 2u);
}

TEST(ResultsFile, AMissingFileIsAnInputErrorNamingIt) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("no-such-file.h5");
  expectInputError([&] { ResultsReader r(path); }, path, "no such results file");
}

TEST(ResultsFile, ANonHdf5FileIsAnInputErrorNamingIt) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("results.jsonl");
  std::ofstream(path) << "{\"frequency_hz\":100}\n";
  expectInputError([&] { ResultsReader r(path); }, path, "not an HDF5 file");
  const std::string empty = dir.file("empty.h5");
  std::ofstream{empty};
  expectInputError([&] { ResultsReader r(empty); }, empty, "not an HDF5 file");
}

// An HDF5 file whose root attribute format is not "pdamp-results": made by changing that string's bytes in a
// pdamp file (variable-length strings sit in the global heap, which carries no checksum in this format).
TEST(ResultsFile, AnHdf5FileThatIsNotPdampsIsAnInputError) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("other.h5");
  ResultsWriter(path, testHeader()).finish();
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = bytes.find("pdamp-results");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 13, "other-format!");
  std::ofstream(path, std::ios::binary) << bytes;
  expectInputError([&] { ResultsReader r(path); }, path, "not a pdamp results file");
}

// The additions for the pictures and ParaView: gravity at the root, the container surface, and the speed
// ratios of a snapshot, all optional for readers of older files.
TEST(ResultsFile, GravityContainerSurfaceAndSpeedRatiosRoundTrip) {
  TempDir dir("pdamp-h5-");
  const std::string path = dir.file("surface.h5");
  ResultsHeader h = testHeader();
  h.gravity = Vec3(0.1, -0.2, -9.79);
  ContainerSurface surface;
  surface.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1.0 / 3.0)};
  surface.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  ParticleSnapshot snap;
  snap.time = 0.5;
  snap.position = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
  snap.radius = {0.5, 0.75};
  snap.speedRatio = {0.25, 1.0 / 3.0};
  snap.relativeSpeedRatio = {2.0, std::numeric_limits<double>::quiet_NaN()};
  {
    ResultsWriter w(path, h);
    ContainerSurface bad = surface;
    bad.triangles.push_back({0, 1, 4});
    EXPECT_THROW(w.writeContainerSurface(bad), std::invalid_argument); // index outside the vertices
    w.writeContainerSurface(surface);
    EXPECT_THROW(w.writeContainerSurface(surface), std::invalid_argument); // once per file
    w.writeSnapshot(0, snap);
    ParticleSnapshot badSnap = snap;
    badSnap.speedRatio.pop_back();
    EXPECT_THROW(w.writeSnapshot(0, badSnap), std::invalid_argument);
    w.appendPoint(testPoint(0));
    w.finish();
  }
  const ResultsReader r(path);
  ASSERT_TRUE(r.info().gravity.has_value());
  for (int i = 0; i < 3; ++i) EXPECT_SAME((*r.info().gravity)[i], h.gravity[i]);
  ASSERT_TRUE(r.hasContainerSurface());
  const ContainerSurface s = r.containerSurface();
  expectSameVectors(s.vertices, surface.vertices, "vertices");
  EXPECT_EQ(s.triangles, surface.triangles);
  ASSERT_EQ(r.snapshotCount(0), 1u);
  const ParticleSnapshot c = r.snapshot(0, 0);
  expectSameValues(c.speedRatio, snap.speedRatio, "speed ratio");
  expectSameValues(c.relativeSpeedRatio, snap.relativeSpeedRatio, "relative speed ratio");
  const SnapshotInfo info = r.snapshotInfo(0, 0);
  EXPECT_SAME(info.time, snap.time);
  EXPECT_EQ(info.particles, 2u);
  EXPECT_FALSE(info.velocity);
  EXPECT_FALSE(info.relativeVelocity);
  EXPECT_TRUE(info.speedRatio);
  EXPECT_TRUE(info.relativeSpeedRatio);
  expectInputError([&] { (void)r.snapshotInfo(0, 1); }, path, "no snapshot 1");

  // A file without a surface says so.
  const std::string bare = dir.file("bare.h5");
  ResultsWriter(bare, testHeader()).finish();
  const ResultsReader b(bare);
  EXPECT_FALSE(b.hasContainerSurface());
  expectInputError([&] { (void)b.containerSurface(); }, bare, "no container surface");
}

} // namespace
} // namespace pdamp

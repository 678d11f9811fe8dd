// `output:`: the time series and particle snapshots a run records.
#include "scenarios/loader/Sections.h"

#include <limits>

namespace pdamp::loader {

OutputSpec readOutput(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"series", "series_stride", "snapshots"});
  OutputSpec o;
  if (auto v = in.find(e, "series")) o.series = in.boolean(*v);
  if (auto v = in.find(e, "series_stride"))
    o.seriesStride =
        in.integer(*v, "an integer >= 1 (steps between samples)", [](long long x) { return x >= 1; });
  if (auto v = in.find(e, "snapshots")) {
    const std::string what = "must be none, crossings or an integer N >= 1 (snapshots per period), got ";
    if (!v->node.IsScalar()) in.failValue(*v, what + describe(v->node));
    const std::string& name = v->node.Scalar();
    if (name == "none") {
      o.snapshots = SnapshotTiming::None;
    } else if (name == "crossings") {
      o.snapshots = SnapshotTiming::Crossings;
    } else {
      const std::optional<long long> n = parseInteger<long long>(v->node);
      if (!n || *n < 1 || *n > std::numeric_limits<int>::max()) in.failValue(*v, what + describe(v->node));
      o.snapshots = SnapshotTiming::PerPeriod;
      o.snapshotsPerPeriod = static_cast<int>(*n);
    }
  }
  return o;
}

} // namespace pdamp::loader

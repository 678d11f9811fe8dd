// `excitation:` (one point, a grid or a list of points) and `sweep:` (the study axes).
#include "scenarios/loader/Sections.h"

#include "core/Harmonic.h"
#include "scenarios/loader/Plausible.h"

#include <cctype>
#include <cmath>
#include <set>

namespace pdamp::loader {
namespace {

// One point at `hz` given by exactly one of gamma and amplitude (the other 0): the other follows from
// Gamma = X Omega^2 / g0 with standard gravity, whatever the scenario's gravity vector (core/Gravity.h).
ExcitationSpec excitationPoint(const Vec3& direction, double hz, double gamma, double amplitude) {
  ExcitationSpec x;
  x.direction = direction;
  x.frequencyHz = hz;
  const double omega = angularFrequency(hz);
  x.gamma = gamma > 0 ? gamma : gammaFromStroke(amplitude, omega);
  x.amplitude = gamma > 0 ? strokeFromGamma(gamma, omega) : amplitude;
  return x;
}

// One point written out: {frequency_hz, gamma | amplitude_m}.
ExcitationSpec excitation(const YamlReader& in, const Entry& e, const Vec3& direction) {
  const double hz = in.magnitude(
      in.require(e, "frequency_hz"), "a number > 0 [Hz]", [](double v) { return v > 0; }, "a frequency",
      kFrequency);
  const std::optional<Entry> gamma = in.find(e, "gamma");
  const std::optional<Entry> amplitude = in.find(e, "amplitude_m");
  if (gamma && amplitude) in.fail(e.line, e.key, "gamma and amplitude_m are both given; give exactly one");
  if (!gamma && !amplitude)
    in.fail(e.line, e.key, "needs exactly one of gamma (> 0) or amplitude_m (> 0) [m]; neither is given");
  if (gamma)
    return excitationPoint(direction, hz,
                           in.magnitude(
                               *gamma, "a number > 0", [](double v) { return v > 0; }, "Gamma", kGamma),
                           0.0);
  return excitationPoint(
      direction, hz, 0.0,
      in.magnitude(
          *amplitude, "a number > 0 [m]", [](double v) { return v > 0; }, "an amplitude", kAmplitude));
}

// A grid axis: {from, to, count, spacing: log | linear} or an explicit list of values.
std::vector<double> gridAxis(const YamlReader& in, const Entry& e, const std::string& what,
                             std::string_view quantity, const Range& range) {
  auto positive = [](double v) { return v > 0; };
  std::vector<double> out;
  if (e.node.IsSequence()) {
    if (e.node.size() == 0) in.failValue(e, "is an empty list: a grid axis needs at least one value");
    for (std::size_t i = 0; i < e.node.size(); ++i) {
      const YAML::Node item = e.node[i];
      out.push_back(in.magnitude(Entry{item, join(e.key, std::to_string(i)), lineOf(item)}, what, positive,
                                 quantity, range));
    }
    return out;
  }
  if (!e.node.IsMap())
    in.failValue(e, "must be {from, to, count, spacing: log | linear} or a list of values, got " +
                        describe(e.node));
  in.requireMap(e, {"from", "to", "count", "spacing"});
  const double from = in.magnitude(in.require(e, "from"), what, positive, quantity, range);
  const Entry toEntry = in.require(e, "to");
  const double to = in.magnitude(toEntry, what, positive, quantity, range);
  if (to < from)
    in.failValue(toEntry, "must not be below from (" + describe(in.require(e, "from").node) + ")");
  const Entry countEntry = in.require(e, "count");
  const int count = in.integer(countEntry, "an integer >= 1 (an empty grid has no points)",
                               [](long long x) { return x >= 1; });
  // The paper's grid has 9 x 12 points; an axis of more than kMaxGridAxisPoints is a typo that would expand
  // into billions of study items before anything runs.
  if (count > kMaxGridAxisPoints)
    in.failValue(countEntry, "is outside the plausible range; allowed: at most " +
                                 std::to_string(kMaxGridAxisPoints) + " points per grid axis, got " +
                                 describe(countEntry.node));
  if (count == 1 && to != from) in.failValue(countEntry, "is 1, so from and to must be equal");
  bool log = true;
  if (auto sp = in.find(e, "spacing")) log = in.choice(*sp, {"log", "linear"}) == "log";
  for (int k = 0; k < count; ++k) {
    const double t = count == 1 ? 0.0 : static_cast<double>(k) / (count - 1);
    out.push_back(log ? from * std::pow(to / from, t) : from + (to - from) * t);
  }
  out.back() = to; // exact end point
  return out;
}

// Keys a sweep may not touch: the scenario's identity and the sweep itself.
void checkSweepKey(const YamlReader& in, const Entry& e, const std::string& key) {
  if (key.empty() || key == "name" || key == "sweep" || key.rfind("sweep.", 0) == 0)
    in.fail(e.line, e.key,
            "a sweep cannot set '" + key + "'; sweep scenario keys such as gravity or container.size");
}

// A JSON object of swept keys to their values (YAML flow text is JSON for numbers and lists; names are
// quoted, and so are maps, whose flow YAML is not JSON).
struct JsonText {
  std::string body;
  void add(const std::string& key, const std::string& yaml) {
    const bool plain = !yaml.empty() && (yaml[0] == '[' || yaml[0] == '-' ||
                                         std::isdigit(static_cast<unsigned char>(yaml[0])));
    std::string value = plain ? yaml : quote(yaml);
    body += (body.empty() ? "" : ", ") + quote(key) + ": " + value;
  }
  static std::string quote(const std::string& t) {
    std::string q = "\"";
    for (char c : t) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }
  std::string str() const { return "{" + body + "}"; }
};

} // namespace

// excitation: one point {frequency_hz, gamma | amplitude_m}, a grid {frequency_hz: AXIS, gamma |
// amplitude_m: AXIS} or a list of points; the direction is shared.
std::vector<ExcitationSpec> readExcitationPoints(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"direction", "frequency_hz", "gamma", "amplitude_m", "grid", "points"});
  Vec3 direction(1, 0, 0);
  if (auto d = in.find(e, "direction")) {
    const Vec3 dir = in.vec3(*d, "a number", [](double) { return true; });
    if (!(dir.norm() > 0)) in.failValue(*d, "must not be the zero vector");
    direction = dir.normalized();
  }
  const auto grid = in.find(e, "grid");
  const auto points = in.find(e, "points");
  const bool single = in.find(e, "frequency_hz") || in.find(e, "gamma") || in.find(e, "amplitude_m");
  if ((grid ? 1 : 0) + (points ? 1 : 0) + (single ? 1 : 0) != 1)
    in.fail(e.line, e.key,
            "give exactly one of: frequency_hz with gamma or amplitude_m (one point), grid: {frequency_hz, "
            "gamma "
            "| amplitude_m}, or points: [...]");
  std::vector<ExcitationSpec> out;
  if (single) {
    out.push_back(excitation(in, e, direction));
  } else if (grid) {
    in.requireMap(*grid, {"frequency_hz", "gamma", "amplitude_m"});
    const std::vector<double> f =
        gridAxis(in, in.require(*grid, "frequency_hz"), "a frequency > 0 [Hz]", "a frequency", kFrequency);
    const auto g = in.find(*grid, "gamma");
    const auto a = in.find(*grid, "amplitude_m");
    if ((g ? 1 : 0) + (a ? 1 : 0) != 1)
      in.fail(grid->line, grid->key, "needs exactly one of gamma or amplitude_m beside frequency_hz");
    const std::vector<double> second =
        g ? gridAxis(in, *g, "a Gamma > 0", "Gamma", kGamma)
          : gridAxis(in, *a, "an amplitude > 0 [m]", "an amplitude", kAmplitude);
    for (double v : second)
      for (double hz : f) out.push_back(excitationPoint(direction, hz, g ? v : 0.0, g ? 0.0 : v));
  } else {
    if (!points->node.IsSequence() || points->node.size() == 0)
      in.failValue(*points,
                   "must be a non-empty list of {frequency_hz, gamma | amplitude_m}, got " +
                       (points->node.IsSequence() ? std::string("an empty list") : describe(points->node)));
    for (std::size_t i = 0; i < points->node.size(); ++i) {
      const YAML::Node item = points->node[i];
      const Entry p{item, join(points->key, std::to_string(i)), lineOf(item)};
      in.requireMap(p, {"frequency_hz", "gamma", "amplitude_m"});
      out.push_back(excitation(in, p, direction));
    }
  }
  return out;
}

// sweep: {KEY: [values...], ..., variants: {NAME: {KEY: VALUE, ...}, ...}}
std::vector<SweepAxis> readSweep(const YamlReader& in, const Entry& e) {
  if (!e.node.IsMap() || e.node.size() == 0)
    in.failValue(
        e, "must be a map of scenario keys to lists of values (or variants: {NAME: {KEY: VALUE}}), got " +
               (e.node.IsMap() ? std::string("an empty map") : describe(e.node)));
  std::vector<SweepAxis> axes;
  std::set<std::string> seen;
  for (const auto& kv : e.node) {
    if (!kv.first.IsScalar()) in.fail(lineOf(kv.first), e.key, "keys must be dotted scenario keys");
    const std::string key = kv.first.Scalar();
    const Entry values{kv.second, join(e.key, key), lineOf(kv.first)};
    if (!seen.insert(key).second) in.fail(values.line, values.key, "duplicate sweep key '" + key + "'");
    SweepAxis axis;
    axis.key = key;
    axis.line = values.line;
    if (key == "variants") {
      if (!values.node.IsMap() || values.node.size() == 0)
        in.failValue(values, "must be a non-empty map of variant names to maps of KEY: VALUE");
      for (const auto& v : values.node) {
        const Entry variant{v.second, join(values.key, v.first.Scalar()), lineOf(v.first)};
        if (!variant.node.IsMap() || variant.node.size() == 0)
          in.failValue(variant, "a variant must be a non-empty map of scenario keys to values");
        SweepValue value;
        value.label = v.first.Scalar();
        JsonText json;
        for (const auto& setting : variant.node) {
          checkSweepKey(
              in, Entry{setting.second, join(variant.key, setting.first.Scalar()), lineOf(setting.first)},
              setting.first.Scalar());
          value.overrides.push_back(setting.first.Scalar() + "=" + flowText(setting.second));
          json.add(setting.first.Scalar(), flowText(setting.second));
        }
        value.json = json.str();
        axis.values.push_back(value);
      }
    } else {
      checkSweepKey(in, values, key);
      if (!values.node.IsSequence() || values.node.size() == 0)
        in.failValue(values,
                     "must be a non-empty list of the values '" + key + "' takes, got " +
                         (values.node.IsSequence() ? std::string("an empty list") : describe(values.node)));
      for (std::size_t i = 0; i < values.node.size(); ++i) {
        const std::string text = flowText(values.node[i]);
        JsonText json;
        json.add(key, text);
        axis.values.push_back({text, {key + "=" + text}, json.str()});
      }
    }
    axes.push_back(axis);
  }
  return axes;
}

} // namespace pdamp::loader

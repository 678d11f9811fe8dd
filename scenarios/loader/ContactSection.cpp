// `contact:`: the normal law, restitution (one for all pairs or per material pair) and friction.
#include "scenarios/loader/Sections.h"

namespace pdamp::loader {
namespace {

// One pair's restitution: a number in (0, 1), {table: FILE} or {model: thornton}.
RestitutionSpec restitutionSpec(const YamlReader& in, const Entry& e) {
  RestitutionSpec r;
  if (e.node.IsScalar()) {
    r.value = in.number(e, "a number in (0, 1), {table: FILE} or {model: thornton}",
                        [](double x) { return x > 0 && x < 1; });
    return r;
  }
  if (!e.node.IsMap())
    in.failValue(e,
                 "must be a number in (0, 1), {table: FILE} or {model: thornton}, got " + describe(e.node));
  in.requireMap(e, {"table", "model"});
  const auto table = in.find(e, "table");
  const auto model = in.find(e, "model");
  if (table && model) in.fail(e.line, e.key, "give either table or model, not both");
  if (table) {
    r.kind = RestitutionSpec::Kind::Table;
    r.table = in.dataFile(*table);
  } else if (model) {
    in.choice(*model, {"thornton"});
    r.kind = RestitutionSpec::Kind::Thornton;
  } else {
    in.fail(e.line, e.key, "needs table: FILE or model: thornton");
  }
  return r;
}

// contact.restitution: one spec for every pair, or a map of material pairs "A-B" (plus an optional
// "default") to specs.
void restitution(const YamlReader& in, const Entry& e, const MaterialMap& mats, ContactSpec& c) {
  const bool perPair = e.node.IsMap() && !in.find(e, "table") && !in.find(e, "model");
  if (!perPair) {
    c.restitution = restitutionSpec(in, e);
    return;
  }
  for (const auto& kv : e.node) {
    const std::string name = kv.first.Scalar();
    const Entry item{kv.second, join(e.key, name), lineOf(kv.first)};
    if (name == "default") {
      c.restitution = restitutionSpec(in, item);
      continue;
    }
    const auto dash = name.find('-');
    std::string a = dash == std::string::npos ? name : name.substr(0, dash);
    std::string b = dash == std::string::npos ? "" : name.substr(dash + 1);
    if (dash == std::string::npos || !mats.count(a) || !mats.count(b)) {
      std::string names;
      for (const auto& [n, m] : mats) names += (names.empty() ? "" : ", ") + n;
      in.fail(item.line, item.key,
              "a per-pair restitution key must be MATERIAL-MATERIAL (materials: " + names +
                  ") or 'default', got '" + name + "'");
    }
    if (b < a) std::swap(a, b);
    if (!c.pairRestitution.emplace(std::make_pair(a, b), restitutionSpec(in, item)).second)
      in.fail(item.line, item.key, "the pair " + a + "-" + b + " is given twice");
  }
}

} // namespace

ContactSpec readContact(const YamlReader& in, const Entry& e, const MaterialMap& mats) {
  in.requireMap(e, {"normal", "restitution", "friction", "reference_speed_m_s"});
  ContactSpec c;
  std::string law = normalLawName(c.normal);
  if (auto n = in.find(e, "normal")) {
    std::vector<std::string_view> names;
    for (NormalLaw l : kNormalLaws) names.emplace_back(normalLawName(l));
    law = in.choice(*n, names);
    for (NormalLaw l : kNormalLaws)
      if (law == normalLawName(l)) c.normal = l;
  }
  const bool liggghts = c.normal == NormalLaw::LiggghtsHertz;
  if (auto v = in.find(e, "reference_speed_m_s")) {
    if (!hasReferenceSpeed(c.normal))
      in.failValue(*v, "only the linear normal law has a reference speed (contact.normal is " + law + ")");
    c.referenceSpeed = in.number(*v, "a speed > 0 [m/s]", [](double x) { return x > 0; });
  }
  if (auto r = in.find(e, "restitution")) {
    restitution(in, *r, mats, c);
    // Only Gonthier's law reads e per contact; the others fix their dashpot from one e per pair.
    bool constant = c.restitution.kind == RestitutionSpec::Kind::Constant;
    for (const auto& [pair, spec] : c.pairRestitution)
      constant = constant && spec.kind == RestitutionSpec::Kind::Constant;
    if (!constant && c.normal != NormalLaw::Gonthier)
      in.failValue(*r,
                   "the " + law +
                       " normal law takes a constant restitution (a number 0 < e < 1, per pair if needed); "
                       "an e(v) table or model needs contact.normal: gonthier");
  }
  if (liggghts) c.friction.model = FrictionModel::History;
  if (auto f = in.find(e, "friction")) {
    in.requireMap(*f, {"model", "mu", "tau"});
    if (auto m = in.find(*f, "model")) {
      const std::string model = in.choice(*m, {"none", "sliding", "sticking", "history"});
      if (liggghts && model != "history")
        in.failValue(*m, "contact.normal liggghts-hertz comes with LIGGGHTS' tangential history model; give "
                         "model: history or leave it out (got " +
                             model + ")");
      if (!liggghts && model == "history")
        in.failValue(
            *m, "the history model is the tangential model of contact.normal liggghts-hertz (normal is " +
                    law + ")");
      c.friction.model = model == "none"      ? FrictionModel::None
                         : model == "sliding" ? FrictionModel::Sliding
                         : model == "history" ? FrictionModel::History
                                              : FrictionModel::Sticking;
    }
    if (auto mu = in.find(*f, "mu"))
      c.friction.mu = in.number(*mu, "a number >= 0", [](double x) { return x >= 0; });
    if (auto tau = in.find(*f, "tau")) {
      if (liggghts)
        in.failValue(*tau, "tau regularises the sliding law; the liggghts-hertz history model has none");
      c.friction.tau = in.number(*tau, "a number > 0 [s/m]", [](double x) { return x > 0; });
    }
  }
  return c;
}

} // namespace pdamp::loader

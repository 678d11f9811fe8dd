// `simulation:`: periods, integrator, container path, time step, exact laws, seed, realisations and threads.
#include "scenarios/loader/Sections.h"

#include "scenarios/loader/Plausible.h"

#include <limits>

namespace pdamp::loader {

SimulationSpec readSimulation(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"periods", "discard_periods", "integrator", "container_path", "dt", "seed",
                    "realisations", "threads", "exact_laws"});
  SimulationSpec s;
  if (auto r = in.find(e, "realisations"))
    s.realisations = in.integer(*r, "an integer >= 1 (independently filled beds per point)",
                                [](long long x) { return x >= 1; });
  if (auto p = in.find(e, "periods"))
    s.periods = in.integer(*p, "an integer >= 1", [](long long x) { return x >= 1; });
  if (auto d = in.find(e, "discard_periods")) {
    s.discardPeriods = in.integer(*d, "an integer >= 0", [](long long x) { return x >= 0; });
    if (s.discardPeriods >= s.periods)
      in.failValue(*d, "must be less than periods (" + std::to_string(s.periods) +
                           ") so that some periods are "
                           "evaluated, got " +
                           describe(d->node));
  } else if (s.discardPeriods >= s.periods) {
    in.fail(e.line, join(e.key, "discard_periods"),
            "the default discard_periods (" + std::to_string(s.discardPeriods) +
                ") is not less than periods (" + std::to_string(s.periods) +
                "); set discard_periods explicitly");
  }
  if (auto i = in.find(e, "integrator")) {
    s.integrator = in.choice(*i, {"gear5", "verlet"}) == "gear5" ? IntegratorChoice::Gear5
                                                                 : IntegratorChoice::VelocityVerlet;
  }
  if (auto c = in.find(e, "container_path"))
    s.liggghtsWiggle = in.choice(*c, {"exact", "liggghts-wiggle"}) == "liggghts-wiggle";
  if (auto dt = in.find(e, "dt")) {
    if (dt->node.IsScalar() && dt->node.Scalar() == "auto") {
      s.dt.reset();
    } else if (dt->node.IsMap()) {
      in.requireMap(*dt, {"steps_per_contact"});
      s.stepsPerContact =
          in.number(in.require(*dt, "steps_per_contact"), "a number >= 1 (steps per Hertz contact time t_c)",
                    [](double x) { return x >= 1; });
    } else {
      s.dt = in.magnitude(
          *dt, "'auto', {steps_per_contact: N} or a number > 0 [s]", [](double x) { return x > 0; },
          "a time step", kTimeStep);
    }
  }
  if (auto t = in.find(e, "threads")) {
    if (t->node.IsScalar() && t->node.Scalar() == "auto")
      s.threads = 0;
    else
      s.threads = in.integer(*t, "'auto' or an integer >= 1 (threads of one point's step loop)",
                             [](long long x) { return x >= 1 && x <= 1024; });
  }
  if (auto x = in.find(e, "exact_laws")) s.exactLaws = in.boolean(*x);
  if (auto seed = in.find(e, "seed")) {
    const std::optional<unsigned long> v = parseInteger<unsigned long>(seed->node);
    if (!v) in.failValue(*seed, "must be a non-negative integer, got " + describe(seed->node));
    s.seed = *v;
  }
  return s;
}

} // namespace pdamp::loader

#include "engine/contact/SpeedDependentRestitution.h"

#include "engine/contact/DbarTable.h"
#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pdamp {

TableRestitution::TableRestitution(std::vector<double> speeds, std::vector<double> restitutions,
                                   std::string source)
    : e_(std::move(restitutions)), source_(std::move(source)) {
  if (speeds.size() < 2 || speeds.size() != e_.size())
    throw InputError(source_, 0, "", "a restitution table needs at least two rows of speed and restitution");
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (!(speeds[k] > 0.0) || (k > 0 && !(speeds[k] > speeds[k - 1])))
      throw InputError(source_, static_cast<int>(k) + 2, "speed_m_s",
                       "speeds must be positive and increasing");
    if (!(e_[k] > 0.0 && e_[k] <= 1.0))
      throw InputError(source_, static_cast<int>(k) + 2, "restitution", "restitution must lie in (0, 1]");
    logSpeed_.push_back(std::log(speeds[k]));
  }
}

double TableRestitution::restitution(double v) const {
  const double x = std::log(std::max(v, 1e-300));
  double e;
  if (x <= logSpeed_.front()) {
    e = e_.front();
  } else if (x >= logSpeed_.back()) {
    e = e_.back();
  } else {
    const auto it = std::upper_bound(logSpeed_.begin(), logSpeed_.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - logSpeed_.begin()) - 1;
    const double t = (x - logSpeed_[k]) / (logSpeed_[k + 1] - logSpeed_[k]);
    e = (1.0 - t) * e_[k] + t * e_[k + 1];
  }
  return std::clamp(e, DbarTable::kMinE, DbarTable::kMaxE);
}

double TableRestitution::gonthierFactor(double v) const {
  return DbarTable::instance().factor(restitution(v));
}

std::string TableRestitution::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "table e(v) from %s (%zu speeds, %.3g-%.3g m/s)", source_.c_str(), e_.size(),
                std::exp(logSpeed_.front()), std::exp(logSpeed_.back()));
  return buf;
}

ThorntonRestitution::ThorntonRestitution(ThorntonModel model, std::string label)
    : model_(std::move(model)), label_(std::move(label)) {}

double ThorntonRestitution::restitution(double v) const {
  return std::clamp(model_.restitution(v), DbarTable::kMinE, DbarTable::kMaxE);
}

double ThorntonRestitution::gonthierFactor(double v) const {
  return DbarTable::instance().factor(restitution(v));
}

std::string ThorntonRestitution::describe() const {
  return "Thornton e(v), " + label_;
}

} // namespace pdamp

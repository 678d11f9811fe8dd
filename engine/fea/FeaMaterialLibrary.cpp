#include "engine/fea/FeaMaterialLibrary.h"

#include "core/Errors.h"

#include <algorithm>
#include <cctype>

namespace pdamp {

namespace {

constexpr double kMPa = 1e6;

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

} // namespace

J2PerzynaMaterial FeaMaterialLibrary::s235() {
  // True stress over equivalent plastic strain. Lueders plateau at the Table-1 yield stress up to 2 %
  // (about 18 yield strains, typical of hot-rolled S235), then hardening that reaches a true
  // stress of 450 MPa at the uniform strain 0.18 (engineering R_m about 380 MPa, the lower half of the EN
  // 10025 range 360-510 MPa), then a slope near the Considere value; flat beyond 0.5. docs/fea.md.
  HardeningCurve curve({{0.0, 230 * kMPa},
                        {0.02, 230 * kMPa},
                        {0.03, 285 * kMPa},
                        {0.05, 325 * kMPa},
                        {0.08, 365 * kMPa},
                        {0.12, 404 * kMPa},
                        {0.18, 450 * kMPa},
                        {0.30, 500 * kMPa},
                        {0.50, 550 * kMPa}});
  return J2PerzynaMaterial("S235", 208e9, 0.30, 7800.0, std::move(curve),
                           J2PerzynaMaterial::Perzyna{305.0, 0.403});
}

J2PerzynaMaterial FeaMaterialLibrary::al6060() {
  // Age-hardened 6060 (T6/T66 level, matching sigma_y = 205 MPa): no plateau, small saturating (Voce-like)
  // hardening to about 252 MPa true stress at the uniform strain 0.06 (R_m about 240 MPa); flat beyond 0.2.
  HardeningCurve curve({{0.0, 205 * kMPa},
                        {0.01, 222 * kMPa},
                        {0.02, 232 * kMPa},
                        {0.04, 245 * kMPa},
                        {0.06, 252 * kMPa},
                        {0.10, 260 * kMPa},
                        {0.20, 270 * kMPa}});
  return J2PerzynaMaterial("AL6060", 67.7e9, 0.33, 2702.0, std::move(curve),
                           J2PerzynaMaterial::Perzyna{5548.0, 1.0});
}

std::vector<std::string> FeaMaterialLibrary::names() {
  std::vector<std::string> out;
  for (const char* base : {"S235", "AL6060"}) {
    out.emplace_back(base);
    for (const char* suffix : {"-elastic", "-rate-independent", "-perfectly-plastic"})
      out.push_back(std::string(base) + suffix);
  }
  return out;
}

J2PerzynaMaterial FeaMaterialLibrary::get(std::string_view name) {
  const std::string key = upper(name);
  for (const auto& [base, make] : {std::pair{std::string("S235"), &FeaMaterialLibrary::s235},
                                   std::pair{std::string("AL6060"), &FeaMaterialLibrary::al6060}}) {
    if (key.rfind(base, 0) != 0) continue;
    const std::string suffix = key.substr(base.size());
    if (suffix.empty()) return make();
    if (suffix == "-ELASTIC") return make().elasticOnly();
    if (suffix == "-RATE-INDEPENDENT") return make().rateIndependent();
    if (suffix == "-PERFECTLY-PLASTIC") return make().perfectlyPlastic();
  }
  std::string allowed;
  for (const auto& n : names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError("unknown FEA material '" + std::string(name) + "'; allowed: " + allowed);
}

} // namespace pdamp

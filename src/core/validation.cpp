#include "uwblast/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace uwb::validation {

Check Check::abs(std::string name, double m, double r, double tol, std::string unit) {
  const bool ok = std::isfinite(m) && std::fabs(m - r) <= tol;
  return {std::move(name), m, r, tol, std::move(unit), ok};
}

Check Check::rel(std::string name, double m, double r, double rel_tol, std::string unit) {
  return abs(std::move(name), m, r, rel_tol * std::fabs(r), std::move(unit));
}

void Registry::add(Case c) { cases_.push_back(std::move(c)); }

std::vector<const Case*> Registry::select(const std::string& prefix, bool fast_only) const {
  std::vector<const Case*> r;
  for (auto& c : cases_) {
    const bool match = prefix.empty() || c.name == prefix ||
                       (c.name.rfind(prefix, 0) == 0 &&
                        (prefix.back() == '.' || c.name[prefix.size()] == '.'));
    if (match && (!fast_only || c.fast)) r.push_back(&c);
  }
  return r;
}

std::string format_table(const std::vector<Check>& checks) {
  std::size_t w = 4;
  for (auto& c : checks) w = std::max(w, c.name.size());
  std::string s = fmt::format("{:<{}}  {:>13}  {:>13}  {:>11}  {:<8}  {}\n", "name", w, "measured",
                              "reference", "tolerance", "unit", "pass");
  for (auto& c : checks)
    s += fmt::format("{:<{}}  {:>13.6g}  {:>13.6g}  {:>11.3g}  {:<8}  {}\n", c.name, w, c.measured,
                     c.reference, c.tolerance, c.unit, c.pass ? "PASS" : "FAIL");
  return s;
}

std::string to_json(const std::vector<Check>& checks) {
  nlohmann::json a = nlohmann::json::array();
  for (auto& c : checks) {
    nlohmann::json o;
    o["name"] = c.name;
    // JSON has no NaN/inf: a non-finite measurement is written as null (and fails).
    o["measured"] = std::isfinite(c.measured) ? nlohmann::json(c.measured) : nlohmann::json();
    o["reference"] = c.reference;
    o["tolerance"] = c.tolerance;
    o["unit"] = c.unit;
    o["pass"] = c.pass;
    a.push_back(o);
  }
  return a.dump(2) + "\n";
}

}  // namespace uwb::validation

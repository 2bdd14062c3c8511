#include "uwblast/analysis/report_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace uwb::analysis {

namespace {
bool starts(const std::string& s, const char* p) {
  return s.rfind(p, 0) == 0;
}
bool ends(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}
bool has(const std::string& s, const char* p) {
  return s.find(p) != std::string::npos;
}

// Unit suffixes, the compound ones before their last part.
const std::vector<std::pair<std::string, std::string>>& unit_suffixes() {
  static const std::vector<std::pair<std::string, std::string>> u = {
      {"_ms_per_fluid_step", "ms per fluid step"},
      {"_s_per_fluid_step", "s per fluid step"},
      {"_ms_per_step", "ms per step"},
      {"_s_per_step", "s per step"},
      {"_s_per_sim_ms", "s per simulated ms"},
      {"_steps_per_s", "steps/s"},
      {"_per_m", "1/m"},
      {"_mm", "mm"},
      {"_ms", "ms"},
      {"_mps", "m/s"},
      {"_m3", "m³"},
      {"_J", "J"},
      {"_Pa", "Pa"},
      {"_K", "K"},
      {"_N", "N"},
      {"_kg", "kg"},
      {"_g", "g"},
      {"_deg", "°"},
      {"_s", "s"},
      {"_m", "m"},
      {"_rel", "relative"}};
  return u;
}

// The known keys' labels, in the order the report shows them within a group.
const std::vector<std::pair<std::string, std::string>>& labels() {
  static const std::vector<std::pair<std::string, std::string>> l = {
      {"blocks_total", "blocks in the stack"},
      {"blocks_moved", "blocks moved more than 5 mm"},
      {"blocks_thrown_ahead", "blocks thrown ahead (centre more than one block ahead of the face)"},
      {"blocks_moving_at_end", "blocks still moving at the end"},
      {"max_throw_mm", "furthest block centre ahead of the front face"},
      {"throw_p50_mm", "throw of the moved blocks, median"},
      {"throw_p90_mm", "throw of the moved blocks, 90th percentile"},
      {"lateral_spread_p90_mm",
       "lateral spread of the moved blocks, 90th percentile of |y − axis|"},
      {"pile_extent_lateral_mm", "lateral extent of the blocks thrown ahead, y − axis"},
      {"layer_mean_throw_mm", "mean throw per initial layer"},
      {"t_all_rest_ms", "every block at rest from"},
      {"peak_vx_front_mps", "front blocks: peak horizontal velocity"},
      {"t_peak_vx_front_ms", "front blocks: time of that peak"},
      {"peak_vz_top_mps", "top blocks: peak vertical velocity"},
      {"t_peak_vz_top_ms", "top blocks: time of that peak"},
      {"max_rise_top_mm", "top blocks: largest mean rise"},
      {"t_max_rise_top_ms", "top blocks: time of the largest rise"},
      {"t_front_100mm_ms", "front blocks: first one 100 mm ahead of the face"},
      {"t_top_fallen_ms", "top blocks: all back below start + 1.5 blocks from"},
      {"front_group_blocks", "blocks in the front group"},
      {"top_group_blocks", "blocks in the top group"},
      {"bubble_first_period_ms", "first bubble period (first minimum of the charge gas volume)"},
      {"bubble_max_volume_m3", "largest charge gas volume"},
      {"cavitation_cells_max", "water cells held at the vapour pressure, most in one step"},
      {"charge_mass_g", "charge mass"},
      {"charge_energy_J", "energy into the gas"},
      {"charge_pressure_Pa", "initial gas pressure"},
      {"charge_temperature_K", "initial gas temperature"},
      {"charge_burn_time_s", "burn time"},
      {"charge_heat_released_J", "heat released into the gas"},
      {"charge_burnt_fraction", "share of the burn's heat released by the end"},
      {"charge_pore_volume_m3", "pore volume of the charge region"},
      {"plaster_front_break_ms", "front plaster: first joint broke at (0: released at detonation)"},
      {"plaster_top_break_ms", "top plaster: first joint broke at (0: released at detonation)"},
      {"plaster_front_bonds", "front plaster: bonded joints"},
      {"plaster_top_bonds", "top plaster: bonded joints"},
      {"plaster_front_broken_fraction", "front plaster: share of its joints broken"},
      {"plaster_top_broken_fraction", "top plaster: share of its joints broken"},
      {"plaster_sealed_faces", "plaster seal: block faces still sealed at the end"},
      {"eta", "η, fraction of the heat of explosion into the gas"},
      {"wall_s", "wall time"},
      {"end_time_s", "simulated time"},
      {"cells", "fluid cells"},
      {"dem_steps", "DEM steps"},
      {"fluid_steps", "fluid steps"},
      {"vtk_frames", "VTK frames"},
      {"coupling_s_per_fluid_step", "coupling"},
      {"fluid_s_per_step", "fluid solver"},
      {"dem_s_per_fluid_step", "DEM"},
      {"dem_sleeps", "block sleeps"},
      {"dem_wakes_by_contact", "wakes by a contact"},
      {"dem_wakes_by_load", "wakes by a load change"}};
  return l;
}

std::string strip_unit(const std::string& key) {
  for (auto& [suffix, unit] : unit_suffixes())
    if (ends(key, suffix) && key.size() > suffix.size())
      return key.substr(0, key.size() - suffix.size());
  return key;
}

std::string count(long long v) {
  std::string d = std::to_string(std::llabs(v));
  if (d.size() > 4)  // 12 345: thin spaces between groups of three
    for (int i = int(d.size()) - 3; i > 0; i -= 3) d.insert(std::size_t(i), "\u2009");
  return (v < 0 ? "-" : "") + d;
}
}  // namespace

const std::vector<ResultGroup>& result_groups() {
  static const std::vector<ResultGroup> g = {
      {"pile", "Muck pile"},          {"velocities", "Block velocities against the camera"},
      {"bubble", "Explosion bubble"}, {"charge", "Charge"},
      {"cost", "Cost of the run"},    {"other", "Other results"}};
  return g;
}

std::string group_of(const std::string& k) {
  for (const char* h : {"case", "kind", "title", "uwblast_version", "threads", "mpi_ranks",
                        "status", "status_reason", "warnings", "comparison"})
    if (k == h) return "";
  if (ends(k, "_reason")) return "";
  if (starts(k, "charge_") || starts(k, "plaster_") || starts(k, "hole") || k == "eta" ||
      k == "explosive" || k == "powder_factor_kg_m3")
    return "charge";
  if (starts(k, "bubble_") || starts(k, "rayleigh_willis") || starts(k, "t_rmax") ||
      starts(k, "p_inf") || starts(k, "gas_energy") || starts(k, "cavitation_"))
    return "bubble";
  for (const char* p : {"peak_", "t_peak_", "max_rise_", "t_max_rise_", "front_group", "top_group",
                        "t_front_", "t_top_"})
    if (starts(k, p)) return "velocities";
  if (starts(k, "blocks_") || has(k, "throw") || starts(k, "lateral") || starts(k, "pile_") ||
      starts(k, "t_all_rest"))
    return "pile";
  for (const char* p :
       {"wall_", "cpu_", "loop_", "dem_sleeps", "dem_wakes", "dem_dt", "mean_pressure_iterations"})
    if (starts(k, p)) return "cost";
  if (k == "cells" || k == "steps" || k == "vtk_frames" || k == "rebuilds" || k == "end_time_s" ||
      k == "simulated_time_s" || ends(k, "_steps") || has(k, "_per_"))
    return "cost";
  return "other";
}

std::string unit_of(const std::string& k) {
  for (auto& [suffix, unit] : unit_suffixes())
    if (ends(k, suffix) && k.size() > suffix.size()) return unit;
  if (starts(k, "blocks_") || ends(k, "_blocks")) return "blocks";
  if (k == "steps" || ends(k, "_steps")) return "steps";
  if (k == "vtk_frames") return "frames";
  if (starts(k, "dem_wakes")) return "wakes";
  if (k == "dem_sleeps") return "sleeps";
  for (const char* c : {"cells", "rebuilds", "spheres", "clumps"})
    if (k == c) return c;
  return "";
}

std::string label_of(const std::string& k) {
  for (auto& [key, label] : labels())
    if (key == k) return label;
  std::string s = strip_unit(k);
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

std::vector<std::string> in_report_order(std::vector<std::string> keys) {
  auto rank = [](const std::string& k) {
    std::size_t i = 0;
    while (i < labels().size() && labels()[i].first != k) ++i;
    return i;  // unknown keys after the known ones
  };
  std::stable_sort(keys.begin(), keys.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return keys;
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return "–";
  std::string s = fmt::format("{:.4g}", v);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  const int exp = std::atoi(s.c_str() + e + 1);
  return fmt::format("{} × 10<sup>{}{}</sup>", s.substr(0, e), exp < 0 ? "−" : "", std::abs(exp));
}

std::string html_escape(const std::string& s) {
  std::string r;
  for (char c : s)
    r += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return r;
}

namespace {
// An array of objects with the same keys (one record a hole, say): one row each, a column a key.
bool is_records(const nlohmann::json& v) {
  if (!v.is_array() || v.empty() || !v[0].is_object()) return false;
  for (auto& x : v) {
    if (!x.is_object() || x.size() != v[0].size()) return false;
    for (auto it = x.begin(); it != x.end(); ++it)
      if (!v[0].contains(it.key()) || !it->is_primitive()) return false;
  }
  return true;
}

std::string records_table(const nlohmann::json& v) {
  std::string h = "<table class=\"sub\"><tr><th></th>";
  for (auto it = v[0].begin(); it != v[0].end(); ++it) {
    const std::string u = unit_of(it.key());
    h += "<th>" + html_escape(it.key()) + (u.empty() ? "" : " (" + html_escape(u) + ")") + "</th>";
  }
  h += "</tr>";
  for (std::size_t i = 0; i < v.size(); ++i) {
    h += fmt::format("<tr><th>{}</th>", i);
    for (auto it = v[0].begin(); it != v[0].end(); ++it)
      h += "<td>" + format_value(v[i][it.key()]) + "</td>";
    h += "</tr>";
  }
  return h + "</table>";
}
}  // namespace

std::string format_value(const nlohmann::json& v) {
  if (v.is_null()) return "–";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer())
    return "<span class=\"count\">" + count(v.get<long long>()) + "</span>";
  if (v.is_number()) return "<span class=\"num\">" + format_number(v.get<double>()) + "</span>";
  if (v.is_string()) return html_escape(v.get<std::string>());
  bool flat = v.is_array();
  for (auto& x : v) flat = flat && x.is_primitive();
  std::string h;
  if (flat) {  // a list of numbers or words on one line
    for (auto& x : v) h += (h.empty() ? "" : ", ") + format_value(x);
    return h;
  }
  if (is_records(v)) return records_table(v);
  h = "<table class=\"sub\">";
  std::size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i)
    h += fmt::format("<tr><th>{}</th><td>{}</td></tr>",
                     html_escape(v.is_object() ? it.key() : std::to_string(i)), format_value(*it));
  return h + "</table>";
}

}  // namespace uwb::analysis

#include "uwblast/scenario/kind.hpp"

#include <fmt/format.h>

#include <chrono>

#include "uwblast/analysis/report.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/version.hpp"

namespace uwb::scenario {

const Kind* find_kind(const std::string& name) {
  for (auto& k : all_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

config::Section case_schema(const Kind& k) {
  config::Section root;
  std::vector<std::string> names;
  for (auto& x : all_kinds()) names.push_back(x.name);
  root.string("kind").one_of(names).doc("What the case simulates; selects the rest of the schema.");
  root.string("title").def(std::string("")).doc("Free text shown in reports.");
  k.add_schema(root);
  return root;
}

LoadedCase load_case(const std::string& path, const std::vector<std::string>& overrides) {
  auto doc = config::Document::from_file(path);
  doc.apply_overrides(overrides);
  const std::string kind = doc.peek_string("kind");
  const Kind* k = find_kind(kind);
  if (!k) {
    std::string list;
    for (auto& x : all_kinds()) list += (list.empty() ? "" : ", ") + x.name;
    throw config::ConfigError({{path, 0, 0, "kind",
                                kind.empty() ? "missing required key (string); one of: " + list
                                             : fmt::format("value \"{}\" not allowed; one of: {}",
                                                           kind, list)}});
  }
  LoadedCase c{k, doc.validate(case_schema(*k)), path};
  return c;
}

nlohmann::json run_case(const LoadedCase& c, const RunContext& ctx) {
  std::filesystem::create_directories(ctx.out_dir);
  std::string resolved = fmt::format("# {} as run by uwblast {} (defaults filled in)\n", c.path, kVersion);
  for (auto& [k, v] : c.table.flatten()) resolved += fmt::format("# {} = {}\n", k, v);
  output::atomic_write(ctx.out_dir / "resolved-case.txt", resolved);

  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json s = c.kind->run(c.table, ctx);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json out;
  out["case"] = c.path;
  out["kind"] = c.kind->name;
  out["title"] = c.table.str("title");
  out["uwblast_version"] = kVersion;
  out["threads"] = ctx.threads;
  for (auto& [k, v] : s.items()) out[k] = v;
  if (!out.contains("wall_s")) out["wall_s"] = wall;
  out["warnings"] = log::warning_count();
  output::atomic_write(ctx.out_dir / "summary.json", out.dump(2) + "\n");
  analysis::write_report(ctx.out_dir);  // report.html: figures and the summary, for a browser
  return out;
}

}  // namespace uwb::scenario

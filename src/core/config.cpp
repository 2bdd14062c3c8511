#include "uwblast/core/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <toml++/toml.h>

namespace uwb::config {

std::string Diagnostic::format() const {
  std::string pos = file;
  if (line > 0) pos += fmt::format(":{}", line);
  if (column > 0) pos += fmt::format(":{}", column);
  return key.empty() ? fmt::format("{}: {}", pos, message)
                     : fmt::format("{}: key '{}': {}", pos, key, message);
}

namespace {
std::string join_diags(const std::vector<Diagnostic>& d) {
  std::string r;
  for (auto& x : d) {
    if (!r.empty()) r += '\n';  // appended, not "\n" + s: GCC 12 warns falsely on that (-Wrestrict)
    r += x.format();
  }
  return r;
}

// Levenshtein distance, for "did you mean" hints on misspelled keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> d) : Error(join_diags(d)), diags_(std::move(d)) {}

// ---------------------------------------------------------------- Document

struct Document::Impl {
  toml::table root;
  std::set<std::string> overridden;  // dotted keys set with --set
};

Document::Document() : impl_(std::make_unique<Impl>()) {}
Document::Document(Document&&) noexcept = default;
Document& Document::operator=(Document&&) noexcept = default;
Document::~Document() = default;

namespace {
Diagnostic parse_diag(const toml::parse_error& e, const std::string& name) {
  Diagnostic d;
  d.file = name;
  d.line = static_cast<int>(e.source().begin.line);
  d.column = static_cast<int>(e.source().begin.column);
  d.message = std::string("TOML syntax error: ") + std::string(e.description());
  return d;
}
}  // namespace

Document Document::from_file(const std::string& path) {
  Document doc;
  doc.name_ = path;
  try {
    doc.impl_->root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::string desc(e.description());
    if (desc.find("File could not be opened") != std::string::npos)
      throw ConfigError({{path, 0, 0, "", "cannot open the case file"}});
    throw ConfigError({parse_diag(e, path)});
  }
  return doc;
}

Document Document::from_string(const std::string& text, const std::string& name) {
  Document doc;
  doc.name_ = name;
  try {
    doc.impl_->root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw ConfigError({parse_diag(e, name)});
  }
  return doc;
}

std::string Document::peek_string(const std::string& key) const {
  if (auto v = impl_->root[key].value<std::string>()) return *v;
  return "";
}

void Document::apply_overrides(const std::vector<std::string>& sets) {
  std::vector<Diagnostic> errs;
  for (auto& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      errs.push_back({"--set", 0, 0, "", fmt::format("'{}' is not of the form key=value", s)});
      continue;
    }
    std::string key = s.substr(0, eq), val = s.substr(eq + 1);
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + val);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", val}};  // not TOML: take it as a plain string
    }
    toml::table* t = &impl_->root;
    std::size_t start = 0, dot;
    bool ok = true;
    while ((dot = key.find('.', start)) != std::string::npos) {
      std::string part = key.substr(start, dot - start);
      toml::node* n = t->get(part);
      if (!n) {
        t->insert(part, toml::table{});
        n = t->get(part);
      }
      if (!n->is_table()) {
        errs.push_back({"--set", 0, 0, key,
                        fmt::format("'{}' is not a table (arrays of tables cannot be set)", part)});
        ok = false;
        break;
      }
      t = n->as_table();
      start = dot + 1;
    }
    if (!ok) continue;
    t->insert_or_assign(key.substr(start), *parsed.get("v"));
    impl_->overridden.insert(key);
  }
  if (!errs.empty()) throw ConfigError(errs);
}

// ---------------------------------------------------------------- validation

class Loader {
 public:
  Loader(const std::string& file, const std::set<std::string>& overridden)
      : file_(file), overridden_(overridden) {}

  void table(const toml::table& tt, const Section& s, const std::string& path, Table& out) {
    out.path_ = path;
    const std::string pre = path.empty() ? "" : path + ".";
    // The variant selector, if any, decides which extra keys are allowed.
    std::string variant_value;
    if (!s.variant_key.empty())
      if (auto v = tt[s.variant_key].value<std::string>()) variant_value = *v;

    for (auto&& [k, node] : tt) {
      const std::string name(k.str());
      const std::string full = pre + name;
      if (const Key* key = s.find_key(name, variant_value)) {
        if (node.is_table() || node.is_array_of_tables()) {
          error(node, full, fmt::format("expected a {} value, found a table", type_name(key->type)));
          continue;
        }
        auto v = convert(node, *key, full);
        if (!v) continue;
        if (auto msg = key->check_range(*v); !msg.empty()) {
          error(node, full, fmt::format("value {} {}", to_string(*v), msg));
          continue;
        }
        out.values_.emplace_back(name, Table::Entry{*v, where(node, full), true});
      } else if (const Section* sub = s.find_section(name)) {
        if (sub->is_array) {
          if (!node.is_array_of_tables()) {
            error(node, full, fmt::format("expected an array of tables [[{}]]", full));
            continue;
          }
          std::vector<Table> items;
          int i = 0;
          for (auto& elem : *node.as_array()) {
            Table t;
            table(*elem.as_table(), *sub, fmt::format("{}[{}]", full, i++), t);
            items.push_back(std::move(t));
          }
          out.arrays_.emplace_back(name, std::move(items));
        } else {
          if (!node.is_table()) {
            error(node, full, fmt::format("expected a table [{}]", full));
            continue;
          }
          Table t;
          table(*node.as_table(), *sub, full, t);
          out.subs_.emplace_back(name, std::move(t));
        }
      } else {
        error_at(k.source(), full, unknown_message(name, s, variant_value, path));
      }
    }
    // Defaults and required keys.
    auto fill = [&](const std::vector<Key>& keys) {
      for (auto& key : keys) {
        bool present = false;
        for (auto& [n, e] : out.values_) present |= (n == key.name);
        if (present || tt.contains(key.name)) continue;
        if (key.default_value) {
          out.values_.emplace_back(key.name, Table::Entry{*key.default_value, "default", false});
        } else {
          Diagnostic d{file_, static_cast<int>(tt.source().begin.line), 0, pre + key.name,
                       fmt::format("missing required key ({}{}{})", type_name(key.type),
                                   key.unit.empty() ? "" : ", ", key.unit)};
          if (path.empty()) d.line = 0;
          diags_.push_back(d);
        }
      }
    };
    fill(s.keys);
    if (auto it = s.variants.find(variant_value); it != s.variants.end()) fill(it->second);
    for (auto& sub : s.sections) {
      if (tt.contains(sub.name)) continue;
      if (sub.is_array) {
        out.arrays_.emplace_back(sub.name, std::vector<Table>{});
      } else {
        Table t;
        table(toml::table{}, sub, pre + sub.name, t);  // all defaults (or missing-key errors)
        out.subs_.emplace_back(sub.name, std::move(t));
      }
    }
  }

  std::vector<Diagnostic> diags_;

 private:
  std::string where(const toml::node& n, const std::string& full) const {
    if (overridden_.count(full)) return "--set " + full;
    return fmt::format("{}:{}", file_, n.source().begin.line);
  }

  void error(const toml::node& n, const std::string& full, std::string msg) {
    error_at(n.source(), full, std::move(msg));
  }

  void error_at(const toml::source_region& src, const std::string& full, std::string msg) {
    Diagnostic d{file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), full,
                 std::move(msg)};
    if (overridden_.count(full)) d = {"--set", 0, 0, full, d.message};
    diags_.push_back(std::move(d));
  }

  std::string unknown_message(const std::string& name, const Section& s,
                              const std::string& variant_value, const std::string& path) {
    std::vector<std::string> allowed;
    for (auto& k : s.keys) allowed.push_back(k.name);
    if (auto it = s.variants.find(variant_value); it != s.variants.end())
      for (auto& k : it->second) allowed.push_back(k.name);
    for (auto& sub : s.sections) allowed.push_back(sub.name);
    std::string best;
    std::size_t best_d = 3;
    for (auto& a : allowed) {
      auto d = edit_distance(name, a);
      if (d < best_d) best_d = d, best = a;
    }
    std::string list;
    for (auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    std::string where_s = path.empty() ? "at the top level" : "in [" + path + "]";
    std::string r = fmt::format("unknown key {}", where_s);
    if (!best.empty()) r += fmt::format(" (did you mean '{}'?)", best);
    return r + "; allowed: " + (list.empty() ? "(none)" : list);
  }

  std::optional<Value> convert(const toml::node& n, const Key& key, const std::string& full) {
    auto wrong = [&]() -> std::optional<Value> {
      std::string shown;
      if (auto s = n.value<std::string>()) shown = "\"" + *s + "\"";
      else if (auto d = n.value_exact<double>()) shown = fmt::format("{:g}", *d);
      else if (auto i = n.value_exact<int64_t>()) shown = std::to_string(*i);
      else if (auto b = n.value_exact<bool>()) shown = *b ? "true" : "false";
      else shown = n.is_array() ? "an array" : "a value";
      std::string u = (key.unit.empty() || key.unit == "-") ? "" : " in " + key.unit;
      error(n, full, fmt::format("value {} has the wrong type; expected {}{}", shown,
                                 type_name(key.type), u));
      return std::nullopt;
    };
    switch (key.type) {
      case Type::Bool:
        if (auto b = n.value_exact<bool>()) return Value{*b};
        return wrong();
      case Type::Int:
        if (auto i = n.value_exact<int64_t>()) return Value{static_cast<long long>(*i)};
        return wrong();
      case Type::Real:
        if (auto d = n.value_exact<double>()) return Value{*d};
        if (auto i = n.value_exact<int64_t>()) return Value{static_cast<double>(*i)};
        return wrong();
      case Type::String:
        if (auto s = n.value_exact<std::string>()) return Value{*s};
        return wrong();
      case Type::Vec3:
      case Type::RealList: {
        auto* a = n.as_array();
        if (!a) return wrong();
        std::vector<double> r;
        for (auto& e : *a) {
          if (auto d = e.value_exact<double>()) r.push_back(*d);
          else if (auto i = e.value_exact<int64_t>()) r.push_back(static_cast<double>(*i));
          else return wrong();
        }
        return Value{r};
      }
      case Type::StringList: {
        auto* a = n.as_array();
        if (!a) return wrong();
        std::vector<std::string> r;
        for (auto& e : *a) {
          if (auto s = e.value_exact<std::string>()) r.push_back(*s);
          else return wrong();
        }
        return Value{r};
      }
    }
    return wrong();
  }

  std::string file_;
  const std::set<std::string>& overridden_;
};

Table Document::validate(const Section& schema) const {
  Loader l(name_, impl_->overridden);
  Table t;
  l.table(impl_->root, schema, "", t);
  if (!l.diags_.empty()) {
    std::stable_sort(l.diags_.begin(), l.diags_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    throw ConfigError(l.diags_);
  }
  return t;
}

}  // namespace uwb::config

#include "uwblast/core/schema.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace uwb::config {

const char* type_name(Type t) {
  switch (t) {
    case Type::Bool: return "boolean";
    case Type::Int: return "integer";
    case Type::Real: return "real";
    case Type::String: return "string";
    case Type::Vec3: return "array of 3 reals";
    case Type::RealList: return "array of reals";
    case Type::StringList: return "array of strings";
  }
  return "?";
}

namespace {
std::string num(double v) { return fmt::format("{:g}", v); }
}  // namespace

std::string to_string(const Value& v) {
  struct V {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return num(d); }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& a) const {
      std::string r = "[";
      for (std::size_t i = 0; i < a.size(); ++i) r += (i ? ", " : "") + num(a[i]);
      return r + "]";
    }
    std::string operator()(const std::vector<std::string>& a) const {
      std::string r = "[";
      for (std::size_t i = 0; i < a.size(); ++i) r += (i ? ", \"" : "\"") + a[i] + "\"";
      return r + "]";
    }
  };
  return std::visit(V{}, v);
}

std::string Key::allowed() const {
  if (!choices.empty()) {
    std::string r = "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) r += (i ? ", " : "") + choices[i];
    return r;
  }
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string u = (unit.empty() || unit == "-") ? "" : " " + unit;
  std::string r;
  if (has_lo && has_hi)
    r = fmt::format("{} {} x {} {}", num(lo), lo_open ? "<" : "<=", hi_open ? "<" : "<=", num(hi));
  else if (has_lo)
    r = fmt::format("{} {}", lo_open ? ">" : ">=", num(lo));
  else if (has_hi)
    r = fmt::format("{} {}", hi_open ? "<" : "<=", num(hi));
  if (list_size) r += (r.empty() ? "" : ", ") + fmt::format("exactly {} values", list_size);
  return r.empty() ? r : r + u;
}

std::string Key::check_range(const Value& v) const {
  auto bad = [&](double x) {
    if (!std::isfinite(x)) return true;
    if (lo_open ? !(x > lo) : !(x >= lo)) return true;
    if (hi_open ? !(x < hi) : !(x <= hi)) return true;
    return false;
  };
  if (auto* d = std::get_if<double>(&v)) {
    if (bad(*d)) return "out of range; allowed: " + allowed();
  } else if (auto* i = std::get_if<long long>(&v)) {
    if (bad(static_cast<double>(*i))) return "out of range; allowed: " + allowed();
  } else if (auto* a = std::get_if<std::vector<double>>(&v)) {
    if (a->empty()) return "must not be empty";
    if (list_size && a->size() != list_size)
      return fmt::format("has {} values; allowed: exactly {}", a->size(), list_size);
    for (double x : *a)
      if (bad(x)) return fmt::format("element {} out of range; allowed: {}", num(x), allowed());
  } else if (auto* s = std::get_if<std::string>(&v)) {
    if (!choices.empty()) {
      for (auto& c : choices)
        if (c == *s) return "";
      return "not allowed; " + allowed();
    }
  }
  return "";
}

Key& Section::add(std::string n, Type t, std::string unit) {
  Key k;
  k.name = std::move(n);
  k.type = t;
  k.unit = std::move(unit);
  if (t == Type::Vec3) k.list_size = 3;
  keys.push_back(std::move(k));
  return keys.back();
}

Section& Section::sub(std::string n, std::string h) {
  Section s;
  s.name = std::move(n);
  s.help = std::move(h);
  sections.push_back(std::move(s));
  return sections.back();
}

Section& Section::array(std::string n, std::string h) {
  Section& s = sub(std::move(n), std::move(h));
  s.is_array = true;
  return s;
}

Key& Section::variant(const std::string& choice, std::string n, Type t, std::string unit) {
  Key k;
  k.name = std::move(n);
  k.type = t;
  k.unit = std::move(unit);
  if (t == Type::Vec3) k.list_size = 3;
  auto& v = variants[choice];
  v.push_back(std::move(k));
  return v.back();
}

const Key* Section::find_key(const std::string& n, const std::string& variant_value) const {
  for (auto& k : keys)
    if (k.name == n) return &k;
  if (auto it = variants.find(variant_value); it != variants.end())
    for (auto& k : it->second)
      if (k.name == n) return &k;
  return nullptr;
}

const Section* Section::find_section(const std::string& n) const {
  for (auto& s : sections)
    if (s.name == n) return &s;
  return nullptr;
}

Section* Section::find_section_mut(const std::string& n) {
  for (auto& s : sections)
    if (s.name == n) return &s;
  return nullptr;
}

namespace {
void key_rows(std::ostringstream& o, const std::vector<Key>& keys, const std::string& cond) {
  for (auto& k : keys) {
    std::string def = k.default_value ? fmt::format("`{}`", to_string(*k.default_value)) : "**required**";
    std::string help = k.help;
    if (!cond.empty()) help = fmt::format("({}) {}", cond, help);
    o << "| `" << k.name << "` | " << type_name(k.type) << " | "
      << (k.unit.empty() ? "" : k.unit) << " | " << def << " | " << k.allowed() << " | " << help
      << " |\n";
  }
}

void section_md(std::ostringstream& o, const Section& s, const std::string& path) {
  if (!path.empty()) {
    o << "\n### " << (s.is_array ? "`[[" + path + "]]`" : "`[" + path + "]`") << "\n\n";
    if (!s.help.empty()) o << s.help << "\n\n";
  }
  if (!s.keys.empty() || !s.variants.empty()) {
    o << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    key_rows(o, s.keys, "");
    for (auto& [choice, ks] : s.variants) key_rows(o, ks, s.variant_key + " = \"" + choice + "\"");
  }
  for (auto& sub : s.sections) section_md(o, sub, path.empty() ? sub.name : path + "." + sub.name);
}
}  // namespace

std::string to_markdown(const Section& root, const std::string& title) {
  std::ostringstream o;
  o << "## " << title << "\n\n";
  if (!root.help.empty()) o << root.help << "\n\n";
  section_md(o, root, "");
  return o.str();
}

}  // namespace uwb::config

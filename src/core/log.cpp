#include "uwblast/core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <set>

namespace uwb::log {
namespace {
std::atomic<Level> g_level{Level::Info};
std::atomic<int> g_warnings{0};
std::mutex g_mutex;
std::set<std::string> g_warned;  // a warning said once (a case checked, then run, repeats them)
}  // namespace

void set_level(Level l) {
  g_level = l;
}
Level level() {
  return g_level;
}
int warning_count() {
  return g_warnings;
}

void write(Level l, const std::string& msg) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (l == Level::Warn) {
    if (!g_warned.insert(msg).second) return;
    ++g_warnings;
  }
  if (l < g_level.load()) return;
  static const char* tag[] = {"debug: ", "", "warning: ", "error: "};
  std::fprintf(stderr, "%s%s\n", tag[static_cast<int>(l)], msg.c_str());
}
}  // namespace uwb::log

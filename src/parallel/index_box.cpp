#include "uwblast/parallel/index_box.hpp"

#include <fmt/format.h>

namespace uwb::par {

std::string IndexBox::str() const {
  return fmt::format("[{}, {}) x [{}, {}) x [{}, {})", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
}

}  // namespace uwb::par

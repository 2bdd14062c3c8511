// The list of case kinds. A new scenario adds one line here.
#include "uwblast/scenario/kind.hpp"
#include "uwblast/scenario/kinds.hpp"

namespace uwb::scenario {

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> kinds = {
      bubble_kind(),
      coupled_kind(),
      dem_kind(),
      repose_kind(),
      blast_kind(),
      fluid_kind(),
  };
  return kinds;
}

}  // namespace uwb::scenario

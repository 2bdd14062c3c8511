#include "uwblast/scenario/rank_summary.hpp"

namespace uwb::scenario {

void add_rank_share(nlohmann::json& j, const dem::System& s, long long rebalances) {
  if (!s.distributed()) return;
  const dem::System::RankShare r = s.rank_share();
  j["mpi_dem_blocks_min"] = r.owned_min;
  j["mpi_dem_blocks_max"] = r.owned_max;
  j["mpi_dem_ghosts_max"] = r.ghosts_max;
  j["mpi_dem_migrations"] = r.migrations;
  if (rebalances >= 0) j["mpi_rebalances"] = rebalances;
}

}  // namespace uwb::scenario

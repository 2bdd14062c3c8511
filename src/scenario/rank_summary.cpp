#include "uwblast/scenario/rank_summary.hpp"

namespace uwb::scenario {

void add_rank_share(nlohmann::json& j, const dem::System& s, long long rebalances,
                    long long dem_rebalances) {
  if (!s.distributed()) return;
  const dem::System::RankShare r = s.rank_share();
  j["mpi_dem_blocks_min"] = r.owned_min;
  j["mpi_dem_blocks_max"] = r.owned_max;
  j["mpi_dem_ghosts_max"] = r.ghosts_max;
  j["mpi_dem_migrations"] = r.migrations;
  if (rebalances >= 0) j["mpi_rebalances"] = rebalances;
  if (dem_rebalances >= 0) j["mpi_dem_rebalances"] = dem_rebalances;
}

}  // namespace uwb::scenario

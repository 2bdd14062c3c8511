#pragma once
// summary.json's keys for a DEM split over MPI ranks (issue 17): how the blocks are shared and
// how many changed rank. Not physics (the mpi_ prefix: scripts/compare-runs.py leaves them out).
#include <nlohmann/json.hpp>

#include "uwblast/dem/system.hpp"

namespace uwb::scenario {

/// mpi_dem_blocks_min / _max (owned by a rank), mpi_dem_ghosts_max, mpi_dem_migrations and, for
/// a coupled run (rebalances >= 0), mpi_rebalances; nothing for a DEM on one rank. Collective.
void add_rank_share(nlohmann::json& j, const dem::System& s, long long rebalances = -1,
                    long long dem_rebalances = -1);

}  // namespace uwb::scenario

#pragma once
// hypre's PCG for the struct interface, with exact inner products (pressure_pcg.cpp).
#include <HYPRE_struct_ls.h>

namespace uwb::fluid {

/// A PCG as HYPRE_StructPCGCreate makes it, but for its inner products; HYPRE_StructPCGDestroy
/// frees it.
HYPRE_StructSolver create_exact_pcg();

}  // namespace uwb::fluid

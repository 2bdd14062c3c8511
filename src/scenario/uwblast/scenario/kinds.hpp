#pragma once
#include "uwblast/scenario/kind.hpp"

namespace uwb::scenario {
Kind bubble_kind();  // spherical bubble ODE (Rayleigh–Plesset / Keller–Miksis)
}  // namespace uwb::scenario

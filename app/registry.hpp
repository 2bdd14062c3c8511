#pragma once
#include "uwblast/core/validation.hpp"

namespace uwb::app {
/// Every library's verification cases, in one registry.
validation::Registry validation_registry();
}  // namespace uwb::app

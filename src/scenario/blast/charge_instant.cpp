// charge.model = "instant": the study's gas region, all of the energy in the gas at t = 0.
#include "uwblast/scenario/blast/charge.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"

namespace uwb::scenario::blast {
namespace {

class InstantCharge final : public ChargeModel {
 public:
  ChargeStart start(const ChargeState& s, double, double, fluid::Solver& fluid) const override {
    return {fluid.start_charge(s.density, s.pressure), s.density, s.energy, 0.0, 0.0, ""};
  }
};

}  // namespace

std::unique_ptr<ChargeModel> make_instant_charge(const ChargeModelParams&) {
  return std::make_unique<InstantCharge>();
}

}  // namespace uwb::scenario::blast

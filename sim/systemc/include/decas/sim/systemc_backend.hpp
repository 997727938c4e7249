// systemc_backend.hpp -- `decas run --card --backend systemc` (docs/card.md, "decas run --card"):
// rtl/decas_card.v verilated with --sc at the run card's parameters (DECAS_RUN_CARD_*), in a
// SystemC simulation that the SystemC kernel clocks, behind the same pin interface as the card
// model and the verilated card (decas::card::CardDevice).
//
// Library decas_sccard, linked only into the decas-systemc binary: Verilator's SystemC runtime
// and the plain C++ runtime of decas_sim cannot share a process (`decas` hands a run with
// --backend systemc to decas-systemc beside it).
#pragma once

#include <memory>

#include "decas/card/card.hpp"

namespace decas::systemc_backend {

// The card just out of reset (two clocks with i_reset high, as the model starts). One per
// process: the SystemC kernel elaborates once, so a second call throws std::logic_error.
std::unique_ptr<card::CardDevice> make_card();

}  // namespace decas::systemc_backend

// systemc_card.cpp -- the card of `--backend systemc` (systemc_backend.hpp): the --sc verilated
// decas_card on an sc_clock, its pins sc_signals. clock() writes the input pins and runs the
// kernel for one clock period, which holds exactly one rising edge (the clock's first edge is
// at time 0, and sc_start(period) stops before the next one); outputs() reads the output pins
// between edges, where they are settled.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <systemc.h>
#include <verilated.h>

#include <Vsc_decas_card_run.h>

#include "decas/sim/systemc_backend.hpp"

namespace decas::systemc_backend {

namespace {

constexpr int kAxes = DECAS_RUN_CARD_AXES;
using PositionBits = sc_dt::sc_bv<kAxes * 32>;
const sc_core::sc_time kPeriod(10, sc_core::SC_NS);  // any period: only the order of edges matters

class SystemcCard final : public card::CardDevice {
public:
    SystemcCard()
        : clk_("clk", kPeriod, 0.5, sc_core::SC_ZERO_TIME, true), reset_("i_reset"), sclk_("i_sclk"),
          cs_n_("i_cs_n"), mosi_("i_mosi"), estop_("i_estop"), miso_("o_miso"), enable_("o_enable"),
          step_pin_("o_step_pin"), dir_pin_("o_dir_pin"), state_("o_state"), queue_level_("o_queue_level"),
          tag_("o_tag"), positions_("o_positions"), rtl_("card") {
        Verilated::randReset(0);
        rtl_.i_clk(clk_);
        rtl_.i_reset(reset_);
        rtl_.i_sclk(sclk_);
        rtl_.i_cs_n(cs_n_);
        rtl_.i_mosi(mosi_);
        rtl_.i_estop(estop_);
        rtl_.o_miso(miso_);
        rtl_.o_enable(enable_);
        rtl_.o_step_pin(step_pin_);
        rtl_.o_dir_pin(dir_pin_);
        rtl_.o_state(state_);
        rtl_.o_queue_level(queue_level_);
        rtl_.o_tag(tag_);
        rtl_.o_positions(positions_);
        reset_.write(true);
        cs_n_.write(true);
        for (int i = 0; i < 2; ++i) sc_core::sc_start(kPeriod);  // the card's reset, as the model starts
        reset_.write(false);
    }
    ~SystemcCard() override { rtl_.final(); }
    SystemcCard(const SystemcCard&) = delete;
    SystemcCard& operator=(const SystemcCard&) = delete;

    card::CardOutputs outputs() const override {
        card::CardOutputs out;
        out.miso = miso_.read();
        out.step_pin = step_pin_.read();
        out.dir_pin = dir_pin_.read();
        out.enable = enable_.read();
        out.state = static_cast<std::uint8_t>(state_.read());
        const PositionBits positions = positions_.read();
        for (int a = 0; a < kAxes; ++a) out.positions.push_back(positions.range(32 * a + 31, 32 * a).to_uint());
        out.queue_level = queue_level_.read();
        out.tag = tag_.read();
        return out;
    }
    void clock(const card::CardPins& pins) override {
        sclk_.write(pins.sclk);
        cs_n_.write(pins.cs_n);
        mosi_.write(pins.mosi);
        estop_.write(pins.estop);
        sc_core::sc_start(kPeriod);
    }

private:
    sc_core::sc_clock clk_;
    sc_core::sc_signal<bool> reset_, sclk_, cs_n_, mosi_, estop_, miso_, enable_;
    sc_core::sc_signal<std::uint32_t> step_pin_, dir_pin_, state_, queue_level_, tag_;
    sc_core::sc_signal<PositionBits> positions_;
    Vsc_decas_card_run rtl_;
};

bool made = false;

}  // namespace

std::unique_ptr<card::CardDevice> make_card() {
    if (made) throw std::logic_error("systemc_backend::make_card: one SystemC card per process");
    made = true;
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);  // the command's output is its own
    return std::make_unique<SystemcCard>();
}

}  // namespace decas::systemc_backend

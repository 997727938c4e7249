// verilated_card.cpp -- the verilated decas_card at its pins (verilator_backend.hpp, make_card):
// a decas::card::CardDevice like the card model, so that the host library drives either.
#include <memory>

#include <Vdecas_card_run.h>
#include <verilated.h>

#include "decas/card/card.hpp"
#include "decas/sim/verilator_backend.hpp"

namespace decas::verilator_backend {

namespace {

class VerilatedCard final : public card::CardDevice {
public:
    VerilatedCard() : context_(std::make_unique<VerilatedContext>()) {
        context_->randReset(0);
        rtl_ = std::make_unique<Vdecas_card_run>(context_.get(), "card");
        rtl_->i_reset = 1;
        rtl_->i_cs_n = 1;
        for (int i = 0; i < 2; ++i) edge();  // the card's reset, as the model starts
        rtl_->i_reset = 0;
        rtl_->eval();
    }
    ~VerilatedCard() override { rtl_->final(); }
    VerilatedCard(const VerilatedCard&) = delete;
    VerilatedCard& operator=(const VerilatedCard&) = delete;

    card::CardOutputs outputs() const override {
        card::CardOutputs out;
        out.miso = rtl_->o_miso;
        out.step_pin = rtl_->o_step_pin;
        out.dir_pin = rtl_->o_dir_pin;
        out.enable = rtl_->o_enable;
        out.state = rtl_->o_state;
        for (int a = 0; a < DECAS_RUN_CARD_AXES; ++a) out.positions.push_back(rtl_->o_positions[static_cast<std::size_t>(a)]);
        out.queue_level = rtl_->o_queue_level;
        out.tag = rtl_->o_tag;
        return out;
    }
    void clock(const card::CardPins& pins) override {
        rtl_->i_sclk = pins.sclk;
        rtl_->i_cs_n = pins.cs_n;
        rtl_->i_mosi = pins.mosi;
        rtl_->i_estop = pins.estop;
        edge();
    }

private:
    void edge() {
        rtl_->i_clk = 1;
        rtl_->eval();
        rtl_->i_clk = 0;
        rtl_->eval();
    }
    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<Vdecas_card_run> rtl_;
};

}  // namespace

std::unique_ptr<card::CardDevice> make_card() { return std::make_unique<VerilatedCard>(); }

}  // namespace decas::verilator_backend

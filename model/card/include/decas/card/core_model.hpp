// core_model.hpp -- the card's governed core at its load ports, clock by clock (docs/card.md,
// "Card top"): the load-port framing of rtl/decas_load_buffer.v, the exact-mode decas_core fed
// by load words (the image decoded into the kernel's cascade), and the governor behind its own
// profile port (decas_governed_core). Bit-exact with the RTL; the card lockstep compares the
// card's pins every clock.
//
// The datapath is decas_core's (one iteration per fire, at the fire's edge) or, with
// Datapath::Serial, decas_serial_core's (docs/governor.md 3.2): the governor fires only while
// the core is ready, the iteration's results come serial_clocks_per_iteration() - 1 edges after
// its fire, the next image activates at the end of the last iteration, and the governor's norm
// samples the core's flip-flop copy of D_1, rewritten chunk by chunk during an iteration.
//
// Use (each clock): set the inputs, read the combinational outputs (what the RTL shows before
// the edge; they depend on this clock's ce, enable and reset where the RTL's do), then clock().
// Errors: the constructors throw std::invalid_argument for a core the RTL does not elaborate
// (CoreConfig::validate; exact mode only) or a frame of fewer than 2 words.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas::card {

// decas_load_buffer: frames of `words` words, the last one marked; a frame whose mark comes
// early or is missing is rejected (error() pulses at the next clock) and the buffer resynchronizes.
class FrameBuffer {
public:
    explicit FrameBuffer(int words);
    void reset();
    bool ready(bool reset) const { return !pending_ && !reset; }  // o_ready
    bool pending() const { return pending_; }                      // o_pending
    const std::vector<std::uint32_t>& frame() const { return frame_; }  // the pending frame, word 0 first
    bool error() const { return error_; }                          // o_error: rejected at the last edge
    // The edge: a word offered (valid), the pending frame taken (take, only while pending).
    // Returns true when this edge completed a frame.
    bool clock(bool reset, bool valid, std::uint32_t data, bool last, bool take);

private:
    int words_;
    std::vector<std::uint32_t> frame_, filling_;
    bool skip_ = false, pending_ = false, error_ = false;
};

// The model cascade of an exact-mode image: header (m) and each axis's X, D_1 .. D_N, each
// register sign-extended from its RTL width (docs/algorithm.md 4.5, 6). Throws
// std::invalid_argument for an image of the wrong length or an m outside 1 .. m_max.
std::unique_ptr<Cascade> exact_cascade_from_image(const std::vector<std::uint32_t>& image, const CoreConfig& core);

// A profile frame (docs/governor.md 4) as the governor's registers take it: bits above the feed
// width VW ignored, kd all 32 bits.
governor::SegmentProfile profile_from_words(const std::vector<std::uint32_t>& words, int axes);

struct GovernedCoreInput {
    bool reset = false;       // i_reset
    bool enable = false;      // i_enable
    bool feed_hold = false;   // i_feed_hold
    bool ld_valid = false;    // i_ld_*
    std::uint32_t ld_data = 0;
    bool ld_last = false;
    bool gv_valid = false;    // i_gv_*
    std::uint32_t gv_data = 0;
    bool gv_last = false;
    governor::uint128 ahead = 0;  // i_ahead: the lengths queued ahead (with the stop ahead)
};

// The registered outputs of decas_governed_core (after an edge).
struct GovernedCoreOutputs {
    bool tick = false;
    std::uint32_t step = 0;   // bit per axis
    std::uint32_t dir = 0;    // bit per axis: 1 = negative
    std::uint32_t tag = 0;
    bool seg_last = false;
    bool fault = false;       // the core's o_fault
    int fault_code = 0;
    int ld_errors = 0;
    bool operator==(const GovernedCoreOutputs&) const = default;
};

// The core behind the governor (decas_governed_core's DATAPATH).
enum class Datapath { Parallel = DECAS_DATAPATH_PARALLEL, Serial = DECAS_DATAPATH_SERIAL };

class GovernedCoreModel {
public:
    // stop_ahead: decas_governed_core's STOP_AHEAD (docs/governor.md 3.3), as the card has it.
    explicit GovernedCoreModel(const CoreConfig& core, Datapath datapath = Datapath::Parallel, bool stop_ahead = false);
    void reset();

    // Before the edge (combinational, as decas_governed_core's ports).
    bool ld_ready(const GovernedCoreInput& in) const { return image_.ready(in.reset); }
    bool gv_ready(const GovernedCoreInput& in) const { return profile_.ready(in.reset); }
    bool busy() const { return active_ != nullptr; }
    bool pending() const { return image_.pending(); }
    bool ce(const GovernedCoreInput& in) const;  // o_ce: the governor fires in this clock
    bool iter_ready() const;                     // the core can start an iteration (serial: o_iter_ready)
    std::uint64_t feed() const { return governor_.feed(); }  // o_feed (V)
    // o_at_target: V equals the governor's target T (it does not ramp at this edge)
    bool at_target(bool feed_hold) const { return governor_.control().target_feed(feed_hold) == governor_.feed(); }
    bool governor_fault() const { return governor_.fault(); }
    int governor_fault_code() const { return governor_.fault_code(); }
    int governor_ld_errors() const { return gv_ld_errors_; }
    const GovernedCoreOutputs& outputs() const { return out_; }

    // The edge with these inputs.
    void clock(const GovernedCoreInput& in);

    const governor::Governor& governor() const { return governor_; }
    std::uint64_t iterations() const { return iterations_; }  // iterations performed since construction

private:
    bool velocity_rule_broken() const;
    std::vector<std::int64_t> norm_inputs() const;
    void set_d1_copy_from_active();

    CoreConfig core_;
    Datapath datapath_;
    bool stop_ahead_;
    FrameBuffer image_, profile_;
    governor::Governor governor_;
    std::unique_ptr<Cascade> active_, finished_;
    std::uint32_t active_tag_ = 0;
    std::uint64_t active_iteration_ = 0;
    int gv_ld_errors_ = 0;
    GovernedCoreOutputs out_;
    std::uint64_t iterations_ = 0;
    // Serial datapath: the iteration in flight (edges since its start edge) and the D_1 copy
    // the norm samples (old D_1, chunks rewritten so far with the new one).
    bool in_flight_ = false;
    int age_ = 0;
    std::vector<WideInt> d1_copy_, d1_next_;
};

}  // namespace decas::card

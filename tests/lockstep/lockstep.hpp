// lockstep.hpp -- runs the Verilated core and the C++ model side by side and compares them at
// every clock edge.
//
// InterfaceModel is a cycle-level reference of decas_core's pins built on decas::Cascade: it
// follows the load handshake, the double buffer (pending image, activation when idle or at the
// edge of the last iteration) and runs one model iteration per edge with i_ce high while a
// segment is active. Lockstep drives a Dut and an InterfaceModel with the same random stimulus
// (i_ce gaps, i_ld_valid gaps, resets) and compares every output at every edge: o_tick, the
// signed step of every axis (o_step/o_dir -> -1/0/+1; axes beyond the segment's must not
// step), o_tag (held between ticks), o_seg_last, o_fault, o_fault_code, and before every edge o_ld_ready, o_busy
// and o_pending. On a rational core (docs/algorithm.md 7) also every register after every edge:
// V_0 .. V_N and T_0 .. T_N of every axis, modulo 2^WR, against the model cascade's.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/path.hpp"
#include "decas/sim/dut.hpp"

namespace decas::tb {

// The device-under-test interface and the core registry are the simulation layer's (sim/).
using namespace decas::sim;  // NOLINT(google-build-using-namespace): test code only

// One segment to run, with its m (>= the segment's minimum for the mode, <= the core's M_MAX).
struct SegmentSpec {
    Segment segment;
    int m = 1;
    // Rational core only: alters the segment's image for the RTL and the model alike (the
    // model cascade then starts from the altered registers: a corrupt image, docs/algorithm.md 7.4).
    std::function<void(std::vector<std::uint32_t>&)> edit_image = {};
};

// A segment as the testbench loads it: the image words and, once loaded, the model cascade.
struct Job {
    SegmentSpec spec;
    std::uint64_t index = 0;  // running number since the start of the run
    std::uint32_t tag = 0;    // header tag (index mod 2^16)
    std::vector<std::uint32_t> image;
    std::uint32_t rtl_header = 0;  // the header word the RTL gets (image[0] unless corrupted)
    // The load frame as sent: `image` (words dropped or added by a framing test) with i_ld_last
    // on word `last_mark` (default: the frame's last word; none when `unmarked`). The model
    // decides from the words it sees, as the RTL does.
    std::optional<std::size_t> last_mark;
    bool unmarked = false;
    bool marked(std::size_t word) const {
        if (unmarked) return false;
        return last_mark ? word == *last_mark : word + 1 == image.size();
    }
};

// Expected registered outputs of one edge.
struct Expected {
    bool tick = false;
    StepVector step{};
    bool step_known = true;  // false after a paper-mode overflow (the model stops there)
    std::uint32_t tag = 0;
    bool seg_last = false;
    bool fault = false;
    int fault_code = 0;  // DECAS_FAULT_*
    int ld_errors = 0;   // o_ld_errors
};

// What happened at an edge, for the benches' corner-case counts.
struct EdgeEvents {
    bool image_completed = false;     // the last word of an image was accepted
    bool last_iteration = false;      // a segment's last iteration was performed
    bool reset_on_activation = false; // a reset came at an edge that would have activated an image
    bool frame_rejected = false;      // a load frame was rejected
    bool activated = false;           // an image became active (the core's o_activate)
};

class InterfaceModel {
public:
    // fault_latency: clocks from the o_tick of the iteration that overflows to o_fault
    // (decas_core registers the overflow check in the axes: 1).
    explicit InterfaceModel(const CoreParams& params, int fault_latency = 1);
    // Whether a reset edge also forgets the images being streamed (the SystemC bench's loader
    // discards them itself, see discard_loading()).
    void set_clear_jobs_on_reset(bool clear) { clear_jobs_on_reset_ = clear; }
    void discard_loading() { loading_.clear(); }

    // The loader has started to stream this job's image (the jobs complete in this order).
    void push_job(std::shared_ptr<const Job> job);

    // Combinational outputs for the inputs of the coming edge.
    bool ld_ready(const DutInputs& in) const { return !pending_ && !in.reset; }
    bool busy() const { return active_ != nullptr; }
    bool pending() const { return pending_; }

    // Advances one rising edge with the given inputs; returns the registered outputs.
    const Expected& edge(const DutInputs& in);
    const Expected& expected() const { return out_; }
    const EdgeEvents& events() const { return events_; }

    // Describes the iteration just compared (for messages).
    struct Where {
        std::shared_ptr<const Job> job;
        std::uint64_t local_iteration = 0;  // 0-based iteration inside the segment
    };
    const Where& last_iteration() const { return last_; }
    bool idle() const { return !active_ && !pending_ && loading_.empty(); }
    // The cascade of the active segment (its registers are the core's before the coming
    // edge), or nullptr while no segment is active.
    const Cascade* active_cascade() const { return active_ ? active_->cascade.get() : nullptr; }
    // The cascade whose D_1 registers the core's o_d1 shows with o_m_onehot's m, which the
    // governor's norm pipeline samples every clock: the active segment's; after a segment ended,
    // until the next activation or a reset, the last one's (the registers keep their final
    // values and o_m_onehot its m: "active (or last)", rtl/decas_core.v); nullptr after a reset
    // (o_m_onehot is 0, the pipeline samples 0).
    const Cascade* d1_cascade() const {
        if (active_) return active_->cascade.get();
        return finished_ ? finished_->cascade.get() : nullptr;
    }
    std::uint64_t overflows() const { return overflows_; }
    bool faulted() const { return out_.fault; }

private:
    struct Active {
        std::shared_ptr<const Job> job;
        std::unique_ptr<Cascade> cascade;
        std::uint64_t iteration = 0;
        bool overflowed = false;
    };
    std::unique_ptr<Active> make_active(std::shared_ptr<const Job> job) const;
    bool velocity_rule_broken() const;  // exact mode: an axis's D_1 outside [-2^s, 2^s]
    bool rational_test_fails() const;   // rational mode: the fault test of docs/algorithm.md 7.4
    void accept_word(bool last_mark);

    CoreParams params_;
    CoreConfig config_;
    int words_per_segment_;
    std::deque<std::shared_ptr<const Job>> loading_;  // images being streamed, in order
    int words_received_ = 0;        // words of the current frame (the RTL's word counter)
    bool skipping_ = false;         // discarding the rest of a rejected frame
    std::size_t front_words_ = 0;   // words of loading_.front() accepted so far
    bool frame_error_ = false;      // a frame was rejected at the last edge (counted at the next)
    EdgeEvents events_;
    bool pending_ = false;
    std::unique_ptr<Active> pending_segment_;
    std::unique_ptr<Active> active_;
    std::unique_ptr<Active> finished_;  // the segment that ended last, while none is active
    Expected out_;
    Where last_;
    std::uint64_t overflows_ = 0;
    int fault_latency_;
    bool fault_pending_ = false;
    bool clear_jobs_on_reset_ = true;
};

// The comparisons of one clock, shared by Lockstep and the SystemC checker. Each returns ""
// when the outputs match, else what differs. check_after_edge counts the axis steps.
std::string check_before_edge(const InterfaceModel& model, const DutInputs& in, const DutOutputs& out);
std::string check_after_edge(int axes, const Expected& exp, const DutOutputs& out, int* steps);
std::string describe_iteration(const InterfaceModel::Where& where, std::uint64_t global_iteration);

struct StimulusOptions {
    double ce_probability = 1.0;     // i_ce high at a clock
    double valid_probability = 1.0;  // i_ld_valid high at a clock while the loader has a word
    double reset_probability = 0.0;  // a reset of 1..3 clocks starts at a clock
    double idle_probability = 0.0;   // the loader pauses 1..64 clocks before an image
    std::uint64_t first_index = 0;   // running number (and tag, mod 2^16) of the first segment
    int fault_latency = 1;           // see InterfaceModel
    int clocks_after_fault = 64;     // the run goes on this long after o_fault (the core stays halted)
    // Self-test of the checker: alters the first image sent to the RTL (not the model's).
    std::function<void(std::vector<std::uint32_t>&)> corrupt_first_image;
    // Framing tests: alters the load frame of the first segment as sent (words, last mark);
    // the model sees the same frame.
    std::function<void(Job&)> misframe_image;
    std::uint64_t misframe_offset = 1;  // which image: first_index + misframe_offset
    int long_ce_low = 16;            // a run of this many i_ce-low clocks while busy is counted
};

struct LockstepStats {
    std::uint64_t iterations = 0;  // matched o_tick pulses
    std::uint64_t steps = 0;       // matched axis steps (sum over axes of |step|)
    std::uint64_t segments = 0;    // segments whose last iteration matched
    std::uint64_t cycles = 0;
    std::uint64_t resets = 0;
    std::uint64_t register_checks = 0;  // rational core: clocks whose registers were compared
    std::uint64_t faults = 0;      // expected (and matched) paper-mode overflows
    int fault_code = 0;            // o_fault_code of the last fault (matched), 0 if none
    std::uint64_t clocks_after_fault = 0;  // compared clocks with o_fault high and no o_tick
    int ld_errors = 0;             // o_ld_errors at the end (matched every clock)
    // Corner cases hit (counted by the bench, printed with the match counts):
    std::uint64_t last_word_on_last_edge = 0;  // an image completed at a segment's last iteration
    std::uint64_t resets_on_activation = 0;    // a reset at an edge that would have activated
    std::uint64_t long_ce_low_runs = 0;        // runs of >= long_ce_low i_ce-low clocks while busy
    std::string corner_cases() const;          // "K last-word-on-last-edge, R resets-on-activation, L long-ce-low"
};

// The next segment to load, or nothing when the source is exhausted.
using SegmentSource = std::function<std::optional<SegmentSpec>()>;

class Lockstep {
public:
    Lockstep(Dut& dut, const StimulusOptions& options, std::uint64_t seed);

    // Resets the core, then runs until the source is exhausted and the core has finished every
    // loaded segment, or until `max_iterations` iterations matched, or until a mismatch.
    // Returns false on a mismatch (failure() says where; the trace, if any, is flushed).
    bool run(const SegmentSource& source, std::uint64_t max_iterations = UINT64_MAX);

    const LockstepStats& stats() const { return stats_; }
    const std::string& failure() const { return failure_; }
    std::string summary() const;  // "matched N iterations, M steps"

private:
    bool fail(const std::string& what);
    bool compare_before_edge(const DutInputs& in);
    bool compare_after_edge(const Expected& exp);
    bool compare_rational_registers();
    std::string describe_current() const;

    Dut& dut_;
    StimulusOptions options_;
    std::mt19937_64 rng_;
    InterfaceModel model_;
    LockstepStats stats_;
    std::string failure_;
    std::uint64_t next_index_ = 0;
    std::uint64_t rtl_iterations_ = 0;  // o_tick pulses seen
    std::uint64_t iteration_index_ = 0;
};

// ---------------------------------------------------------------- random segments

enum class SegmentKind {
    Random,      // degrees 1..DEGREE, 1..AXES axes, random legs and m
    NearLimits,  // |c| close to (or at) 2^23 with short legs
    LongLegs,    // legs of 2^M_MAX / degree: m = M_MAX (2^M_MAX iterations)
    Degenerate,  // all control points equal
    Mixed,       // mostly Random, sometimes one of the others (never LongLegs)
};

struct SegmentOptions {
    SegmentKind kind = SegmentKind::Random;
    // Rational core: the share of segments given weights (the others run with equal weights).
    double rational_share = 0.75;
    int m_cap = 10;           // largest m drawn for Random/NearLimits/Degenerate (<= M_MAX)
    int min_axes = 1;         // axes of a segment: min_axes .. max_axes (0: the core's AXES)
    int max_axes = 0;
};

// A random segment that runs on the core: degree <= DEGREE, axes <= AXES, m <= M_MAX, and in
// paper mode free of integrand overflow at its m. In exact and rational mode its points have the
// core's FRAC_BITS fraction bits (random fractional control points, docs/algorithm.md 4.7). On a
// rational core a share of the segments (not LongLegs) get weights below 2^WEIGHT_BITS, spread
// up to 1:64 within a segment and over the whole range between segments, m from the dry run.
SegmentSpec random_segment(std::mt19937_64& rng, const CoreParams& core, const SegmentOptions& options);

// A paper-mode segment whose integrands overflow at its m (velocity-rule m): the core must
// raise o_fault at the iteration where the model throws CascadeOverflow. nullopt if none found.
std::optional<SegmentSpec> overflowing_paper_segment(std::mt19937_64& rng, const CoreParams& core);

// A source of `count` segments from random_segment.
SegmentSource random_source(std::uint64_t seed, const CoreParams& core, const SegmentOptions& options,
                            std::uint64_t count);
// A source over a fixed list.
SegmentSource list_source(std::vector<SegmentSpec> specs);

std::string describe_segment(const SegmentSpec& spec);

// One iteration an exact-mode core must report (the serial datapath's benches compare them
// iteration by iteration).
struct IterationExpectation {
    std::uint64_t segment = 0;    // running number of the frame
    std::uint64_t iteration = 0;  // within its segment
    StepVector step{};
    bool step_known = true;       // false: only count the tick (an edited image)
    bool seg_last = false;
    std::uint32_t tag = 0;
};
// Appends the exact-mode iterations of `spec` on a core of scale degree `scale_degree` and
// `frac_bits` fraction bits (decas::Cascade), as the `segment`-th frame with header tag `tag`.
void append_iterations(const SegmentSpec& spec, int scale_degree, int frac_bits, std::uint64_t segment,
                       std::uint32_t tag, std::deque<IterationExpectation>& out);

}  // namespace decas::tb

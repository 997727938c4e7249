// verilated_harness.hpp -- the clock edges and the VCD trace of one verilated module, for the
// lockstep benches (tests/card, tests/lockstep): the trace gets both edges of every clock and is
// removed at the end unless a comparison failed, so a failing run keeps its waveform. Header
// only; a test that includes it is built with Verilator's include paths (verilate()).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <verilated.h>
#include <verilated_vcd_c.h>

namespace decas::test {

// Where a comparison happens, put into words only for a mismatch (the benches compare every
// output every clock, so nothing is formatted on the way).
struct Where {
    std::uint64_t clock = 0;
    int frame = -1;  // -1: the bench has no frames
    int axis = -1;   // -1: not a per-axis signal
    std::string text() const {
        std::string s = "clock " + std::to_string(clock);
        if (frame >= 0) s += ", frame " + std::to_string(frame);
        if (axis >= 0) s += ", axis " + std::to_string(axis);
        return s;
    }
};

template <class Rtl>
class VerilatedHarness {
public:
    // trace_path: the VCD file ("": no trace, for long runs). levels: how deep the trace goes
    // into the hierarchy (1: the top's ports only, for a big design). rand_reset: Verilator's
    // initial values (0: zeros; 2: random, so that nothing may depend on them).
    explicit VerilatedHarness(const std::string& trace_path, const char* instance = "dut", int levels = 99,
                              int rand_reset = 0)
        : context_(std::make_unique<VerilatedContext>()), trace_path_(trace_path) {
        context_->randReset(rand_reset);
        context_->traceEverOn(!trace_path_.empty());
        rtl_ = std::make_unique<Rtl>(context_.get(), instance);
        if (!trace_path_.empty()) {
            trace_ = std::make_unique<VerilatedVcdC>();
            rtl_->trace(trace_.get(), levels);
            trace_->open(trace_path_.c_str());
        }
    }
    ~VerilatedHarness() {
        if (trace_) trace_->close();
        rtl_->final();
        if (trace_ && !failed_) std::filesystem::remove(trace_path_);
    }
    VerilatedHarness(const VerilatedHarness&) = delete;
    VerilatedHarness& operator=(const VerilatedHarness&) = delete;

    Rtl& rtl() { return *rtl_; }
    // One rising and one falling edge of i_clk, both in the trace.
    void edge() {
        rtl_->i_clk = 1;
        rtl_->eval();
        ++trace_time_;
        if (trace_) trace_->dump(trace_time_);
        rtl_->i_clk = 0;
        rtl_->eval();
        ++trace_time_;
        if (trace_) trace_->dump(trace_time_);
    }
    // Reports a mismatch (`what` names the clock, the signal, expected and actual) and keeps
    // the trace. Returns false, for use in a chain of comparisons.
    bool fail(const std::string& what) {
        ADD_FAILURE() << what << (trace_ ? " (trace kept: " + trace_path_ + ")" : std::string(" (no trace: rerun with one)"));
        failed_ = true;
        return false;
    }
    // The signal at `where`: expected and actual.
    bool compare(const Where& where, const char* signal, std::uint64_t want, std::uint64_t got) {
        if (want == got) return true;
        return fail(where.text() + ", " + signal + ": expected " + std::to_string(want) + ", got " + std::to_string(got));
    }
    bool failed() const { return failed_; }

private:
    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<Rtl> rtl_;
    std::unique_ptr<VerilatedVcdC> trace_;
    std::string trace_path_;
    std::uint64_t trace_time_ = 0;
    bool failed_ = false;
};

}  // namespace decas::test

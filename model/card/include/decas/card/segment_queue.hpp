// segment_queue.hpp -- the card's segment queue, cycle by cycle (docs/card.md, "Segment
// queue"); bit-exact with rtl/decas_segment_queue.v, which the lockstep compares every clock.
//
// An entry is one load word with its port (0: the core's image port, 1: the governor's profile
// port) and "last". Writes are staged behind the committed entries and become visible on a
// commit, or are dropped by a discard; the head goes out on its port's valid/ready stream.
//
// Use: each cycle, set the inputs (QueueInput), read outputs() (what the RTL shows before the
// clock edge; no output depends on this cycle's inputs), then clock() (the edge). The RAM array
// and its read register are modelled as the RTL holds them, starting at 0 (the Verilator bench
// initialises its state to 0; the hardware's power-up content is unknown, and only the data
// outputs show it, while their valid is low). Errors: the constructor throws
// std::invalid_argument for depth_log2 outside 2..14.
#pragma once

#include <cstdint>
#include <vector>

namespace decas::card {

struct QueueInput {
    bool reset = false;         // i_reset
    bool wr_valid = false;      // i_wr_valid
    std::uint32_t wr_word = 0;  // i_wr_word
    bool wr_port = false;       // i_wr_port: 1 = governor profile port
    bool wr_last = false;       // i_wr_last
    bool commit = false;        // i_commit
    bool discard = false;       // i_discard
    bool flush = false;         // i_flush
    bool ld_ready = false;      // i_ld_ready
    bool gv_ready = false;      // i_gv_ready
};

struct QueueOutputs {
    bool wr_room = false;      // o_wr_room
    bool wr_overflow = false;  // o_wr_overflow (sticky)
    std::uint32_t level = 0;   // o_level
    std::uint32_t free = 0;    // o_free
    std::uint32_t staged = 0;  // o_staged
    std::uint32_t frames = 0;  // o_frames
    bool ld_valid = false;     // o_ld_valid
    std::uint32_t ld_data = 0; // o_ld_data
    bool ld_last = false;      // o_ld_last
    bool gv_valid = false;     // o_gv_valid
    std::uint32_t gv_data = 0; // o_gv_data
    bool gv_last = false;      // o_gv_last
    bool operator==(const QueueOutputs& other) const = default;
};

class SegmentQueue {
public:
    explicit SegmentQueue(int depth_log2);

    // i_reset: the counts and pointers (not the RAM nor its read register).
    void reset();
    QueueOutputs outputs() const;
    // The clock edge with these inputs.
    void clock(const QueueInput& in);

    int depth_log2() const { return depth_log2_; }
    std::uint32_t capacity() const { return depth_; }

private:
    struct Entry {
        std::uint32_t word = 0;
        bool port = false;
        bool last = false;
    };
    bool taken(const QueueInput& in) const;

    int depth_log2_;
    std::uint32_t depth_;
    std::vector<Entry> ram_;
    Entry head_;  // the RAM's read register
    bool head_valid_ = false;
    std::uint32_t wr_ptr_ = 0, rd_ptr_ = 0;
    std::uint32_t level_ = 0, staged_ = 0, frames_ = 0, staged_frames_ = 0;
    bool overflow_ = false;
};

}  // namespace decas::card

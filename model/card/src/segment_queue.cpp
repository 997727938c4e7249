// segment_queue.cpp -- the segment queue (segment_queue.hpp); the RTL is
// rtl/decas_segment_queue.v, statement for statement.
#include "decas/card/segment_queue.hpp"

#include <stdexcept>

namespace decas::card {

SegmentQueue::SegmentQueue(int depth_log2) : depth_log2_(depth_log2) {
    if (depth_log2 < 2 || depth_log2 > 14) throw std::invalid_argument("SegmentQueue: depth_log2 must be 2..14");
    depth_ = std::uint32_t{1} << depth_log2;
    ram_.assign(depth_, Entry{});
    reset();
}

void SegmentQueue::reset() {
    head_valid_ = false;
    wr_ptr_ = rd_ptr_ = 0;
    level_ = staged_ = frames_ = staged_frames_ = 0;
    overflow_ = false;
}

bool SegmentQueue::taken(const QueueInput& in) const {
    return head_valid_ && (head_.port ? in.gv_ready : in.ld_ready) && !in.reset && !in.flush;
}

QueueOutputs SegmentQueue::outputs() const {
    QueueOutputs out;
    out.free = depth_ - level_ - staged_;
    out.wr_room = out.free != 0;
    out.wr_overflow = overflow_;
    out.level = level_;
    out.staged = staged_;
    out.frames = frames_;
    out.ld_valid = head_valid_ && !head_.port;
    out.gv_valid = head_valid_ && head_.port;
    out.ld_data = out.gv_data = head_.word;
    out.ld_last = out.gv_last = head_.last;
    return out;
}

void SegmentQueue::clock(const QueueInput& in) {
    const std::uint32_t mask = depth_ - 1;
    const bool room = level_ + staged_ < depth_;
    const bool flush = in.reset || in.flush;
    const bool write = in.wr_valid && room && !flush;
    const bool commit = in.commit && !in.discard && !flush;
    const bool take = taken(in);
    const std::uint32_t unread = level_ - (head_valid_ ? 1 : 0);
    const std::uint32_t staged_now = staged_ + (write ? 1 : 0);
    const std::uint32_t staged_frames_now = staged_frames_ + (write && !in.wr_port && in.wr_last ? 1 : 0);
    const bool fetch = (!head_valid_ || take) && !flush && (unread != 0 || (commit && staged_ != 0));
    const std::uint32_t frame_taken = take && !head_.port && head_.last ? 1 : 0;

    // the RAM: the read sees the array before this edge's write (never the same address)
    const Entry read = ram_[rd_ptr_];
    if (write) ram_[(wr_ptr_ + staged_) & mask] = Entry{in.wr_word, in.wr_port, in.wr_last};
    if (fetch) head_ = read;

    if (flush || in.discard) {
        overflow_ = false;
    } else if (in.wr_valid && !room) {
        overflow_ = true;
    }
    if (flush) {
        head_valid_ = false;
        wr_ptr_ = rd_ptr_ = 0;
        level_ = staged_ = frames_ = staged_frames_ = 0;
        return;
    }
    if (fetch) {
        head_valid_ = true;
        rd_ptr_ = (rd_ptr_ + 1) & mask;
    } else if (take) {
        head_valid_ = false;
    }
    if (commit) {
        wr_ptr_ = (wr_ptr_ + staged_now) & mask;
        level_ = level_ + staged_now - (take ? 1 : 0);
        frames_ = frames_ + staged_frames_now - frame_taken;
        staged_ = staged_frames_ = 0;
    } else {
        level_ -= take ? 1 : 0;
        frames_ -= frame_taken;
        staged_ = in.discard ? 0 : staged_now;
        staged_frames_ = in.discard ? 0 : staged_frames_now;
    }
}

}  // namespace decas::card

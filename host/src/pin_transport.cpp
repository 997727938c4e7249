// pin_transport.cpp -- a simulated card behind SPI pins (pin_transport.hpp).
#include "decas/host/pin_transport.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "decas/card/frame.hpp"
#include "decas/kernel/defs.hpp"

namespace decas::host {

PinTransport::PinTransport(card::CardDevice& card, int axes, double clock_hz, int sclk_divider)
    : card_(card), axes_(axes), clock_hz_(clock_hz), divider_(sclk_divider) {
    if (sclk_divider < 4) throw std::invalid_argument("PinTransport: the SCLK divider must be >= 4");
    if (axes < 1 || axes > kMaxAxes) throw std::invalid_argument("PinTransport: axes must be 1 .. " + std::to_string(kMaxAxes));
    last_tag_ = card_.outputs().tag;
}

void PinTransport::set_polarity(std::uint32_t step_invert, std::uint32_t dir_invert) {
    step_invert_ = step_invert;
    dir_invert_ = dir_invert;
    last_step_ = card_.outputs().step_pin ^ step_invert_;
}

void PinTransport::corrupt_frames(int count, std::uint64_t seed) {
    corrupt_left_ = count;
    rng_.seed(seed);
}

// One card clock with these pins, and the step pins read back after its edge.
void PinTransport::clock(bool sclk, bool cs_n, bool mosi) {
    const bool estop = estop_at_ && started_at_ && clocks_ - *started_at_ >= *estop_at_;
    card_.clock(card::CardPins{sclk, cs_n, mosi, estop});
    ++clocks_;
    const card::CardOutputs out = card_.outputs();
    const std::uint32_t step = out.step_pin ^ step_invert_;
    if (!started_at_ && (out.state & card::kStateStarted)) started_at_ = clocks_;
    const std::uint32_t rose = step & ~last_step_;
    if (rose != 0) {
        // the segment: o_tag before this edge, unwrapped (segments only go forward)
        std::int64_t segment = segment_base_ + last_tag_;
        if (segment < last_segment_) {
            segment_base_ += std::int64_t{1} << DECAS_HDR_TAG_BITS;
            segment += std::int64_t{1} << DECAS_HDR_TAG_BITS;
        }
        last_segment_ = static_cast<int>(segment);
        StepRecord r;
        r.tick = clocks_ - started_at_.value_or(0);
        r.segment = last_segment_;
        const std::uint32_t negative = out.dir_pin ^ dir_invert_;
        for (int a = 0; a < axes_; ++a) {
            if ((rose >> a) & 1U) r.step[static_cast<std::size_t>(a)] = ((negative >> a) & 1U) ? -1 : 1;
        }
        steps_.push_back(r);
    }
    last_step_ = step;
    last_tag_ = out.tag;
    if (record_pins_ && (pins_.back().step != out.step_pin || pins_.back().dir != out.dir_pin || pins_.back().enable != out.enable)) {
        pins_.push_back({clocks_, out.step_pin, out.dir_pin, out.enable});
    }
}

void PinTransport::record_pins() {
    record_pins_ = true;
    const card::CardOutputs out = card_.outputs();
    pins_ = {{clocks_, out.step_pin, out.dir_pin, out.enable}};
}

void write_pins_vcd(const std::vector<PinChange>& changes, int axes, double clock_hz,
                    const std::function<void(std::string_view)>& sink) {
    const long long period_ps = std::llround(1e12 / clock_hz);
    std::string out = "$comment decas run --card: the card's drive pins; clock_hz=";
    out += std::to_string(std::llround(clock_hz));
    out += " period_ps=";
    out += std::to_string(period_ps);
    out += " $end\n$timescale 1ps $end\n$scope module card $end\n";
    // identifiers: step pins 's0'.., dir pins 'd0'.., enable 'e'
    for (const char* kind : {"s", "d"}) {
        for (int a = 0; a < axes; ++a) {
            const std::string n = std::to_string(a);
            out += "$var wire 1 ";
            out += kind;
            out += n;
            out += kind[0] == 's' ? " step_" : " dir_";
            out += n;
            out += " $end\n";
        }
    }
    out += "$var wire 1 e enable $end\n$upscope $end\n$enddefinitions $end\n";
    const PinChange* last = nullptr;
    for (const PinChange& c : changes) {
        out += '#';
        out += std::to_string(static_cast<long long>(c.clock) * period_ps);
        out += '\n';
        // one line per pin that changed: its value, then its identifier
        const auto put = [&out](bool value, char kind, int axis) {
            out.push_back(value ? '1' : '0');
            out.push_back(kind);
            if (axis >= 0) out += std::to_string(axis);
            out.push_back('\n');
        };
        for (int a = 0; a < axes; ++a) {
            const std::uint32_t bit = std::uint32_t{1} << a;
            const bool s = (c.step & bit) != 0, d = (c.dir & bit) != 0;
            if (!last || s != ((last->step & bit) != 0)) put(s, 's', a);
            if (!last || d != ((last->dir & bit) != 0)) put(d, 'd', a);
        }
        if (!last || c.enable != last->enable) put(c.enable, 'e', -1);
        last = &c;
        if (out.size() > 65536) {
            sink(out);
            out.clear();
        }
    }
    sink(out);
}

std::vector<std::uint8_t> PinTransport::transfer(std::span<const std::uint8_t> mosi) {
    std::vector<std::uint8_t> bytes(mosi.begin(), mosi.end());
    if (corrupt_left_ > 0 && bytes.size() >= card::kHeaderBytes + card::kCrcBytes &&
        std::bernoulli_distribution(0.5)(rng_)) {
        const std::size_t len = (std::size_t{bytes[2]} << 8) | bytes[3];
        const std::size_t request = std::min(bytes.size(), card::kHeaderBytes + len + card::kCrcBytes);
        std::size_t bit;
        do {
            bit = std::uniform_int_distribution<std::size_t>(0, 8 * request - 1)(rng_);
        } while (bit / 8 == 2 || bit / 8 == 3);
        bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] ^ (0x80U >> (bit % 8)));
        --corrupt_left_;
        ++corrupted_;
    }
    const int low = divider_ / 2, high = divider_ - low;
    std::vector<std::uint8_t> miso(bytes.size(), 0);
    for (int i = 0; i < 2; ++i) clock(false, true, false);  // CS high before
    bool value = false;
    for (std::size_t b = 0; b < 8 * bytes.size(); ++b) {
        value = ((bytes[b / 8] >> (7 - b % 8)) & 1U) != 0;
        for (int i = 0; i < low; ++i) clock(false, false, value);
        // MISO is sampled as SCLK rises: the card's output in the first high clock
        if (card_.outputs().miso) miso[b / 8] = static_cast<std::uint8_t>(miso[b / 8] | (0x80U >> (b % 8)));
        for (int i = 0; i < high; ++i) clock(true, false, value);
    }
    for (int i = 0; i < low; ++i) clock(false, false, value);  // the last low phase, then CS high
    for (int i = 0; i < 2; ++i) clock(false, true, false);
    return miso;
}

void PinTransport::idle_clocks(std::uint64_t clocks) {
    for (std::uint64_t i = 0; i < clocks; ++i) clock(false, true, false);
}

void PinTransport::idle(double seconds) {
    if (seconds > 0) idle_clocks(static_cast<std::uint64_t>(std::ceil(seconds * clock_hz_)));
}

}  // namespace decas::host

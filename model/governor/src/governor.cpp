// governor.cpp -- the feed governor's registers, clock by clock (docs/governor.md sections 1-4).
#include "decas/governor/governor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace decas::governor {

namespace {

constexpr int clog2(int value) {
    int bits = 0;
    while ((1 << bits) < value) ++bits;
    return bits;
}
constexpr int latency_of(int axes) { return 1 + (axes - 1) * kCordicStages; }
constexpr int budget_width_of(int axes) {
    return kNormFracBits + axes + kBudgetShift + clog2(latency_of(axes) + 2) + 1;
}
// Every register and every product the model forms fits an int64 with room to spare.
static_assert(budget_width_of(kMaxAxes) <= 62, "the budget must fit 62 bits");
static_assert(latency_of(kMaxAxes) <= 63, "the fire history is a 64-bit mask");
static_assert(kNormFracBits + kMaxAxes + 2 + 18 <= 62, "x * GAIN_Q16 must fit an int64");
static_assert(static_cast<int>(kGainQ16.size()) >= kMaxAxes - 2, "one gain per CORDIC after the first");

void require_axes(int axes) {
    if (axes < 1 || axes > kMaxAxes) {
        throw std::invalid_argument("governor: axes " + std::to_string(axes) + " outside 1 .. " + std::to_string(kMaxAxes));
    }
}

// One stage i of the vectoring CORDIC (docs/governor.md section 2, step 3).
inline void cordic_stage(std::int64_t& x, std::int64_t& y, int i) {
    const std::int64_t xs = x >> i;  // arithmetic shift: floor
    const std::int64_t ys = y >> i;
    if (y >= 0) {
        x += ys;
        y -= xs;
    } else {
        x -= ys;
        y += xs;
    }
}

// y_j of the combining step: x_1 as it is, x_j (j >= 2) scaled by the gain of the j-1
// CORDICs its partner r_{j-1} went through.
inline std::int64_t scaled_input(std::int64_t x, int j) {
    return j == 1 ? x : (x * kGainQ16[j - 2]) >> 16;
}

}  // namespace

double cordic_gain(int stages) {
    double k = 1.0;
    for (int i = 0; i < stages; ++i) k *= std::sqrt(1.0 + std::ldexp(1.0, -2 * i));
    return k;
}

int GovernorConfig::norm_width() const { return kNormFracBits + axes + 2; }
int GovernorConfig::latency() const { return latency_of(axes); }
int GovernorConfig::feed_width() const { return kNormFracBits + axes + kBudgetShift; }
int GovernorConfig::budget_width() const { return budget_width_of(axes); }
std::int64_t GovernorConfig::budget_cap() const { return (std::int64_t{1} << (budget_width() - 1)) - 1; }
double GovernorConfig::gain() const { return std::pow(cordic_gain(), axes - 1); }
void GovernorConfig::validate() const {
    require_axes(axes);
    if (stop_ahead && (m_max < kMinM || m_max > kCoreMaxM)) {
        throw std::invalid_argument("governor: m_max " + std::to_string(m_max) + " outside " + std::to_string(kMinM) +
                                    " .. " + std::to_string(kCoreMaxM));
    }
}
int GovernorConfig::length_width() const { return m_max + kNormFracBits + axes + 1; }
int GovernorConfig::ahead_width() const { return length_width() + kStopAheadLog2; }
int GovernorConfig::stop_distance_width() const { return ahead_width() + kStopShift + 1; }

std::vector<std::uint32_t> profile_words(const SegmentProfile& profile) {
    static_assert(kProfileWords == 9 && kProfileLenWord == 7, "profile_words: the layout of docs/governor.md 4");
    const auto low = [](std::uint64_t v) { return static_cast<std::uint32_t>(v); };
    const auto high = [](std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); };
    return {low(profile.cruise), high(profile.cruise), low(profile.exit),  high(profile.exit),
            low(profile.accel),  high(profile.accel),  profile.decel_iteration,
            low(profile.length), high(profile.length)};
}

std::int64_t normalize_d1(const WideInt& d1, int binary_point) {
    if (binary_point < 0) throw std::invalid_argument("normalize_d1: negative binary point");
    const WideInt magnitude = d1.negative() ? -d1 : d1;
    const std::uint64_t mask = (std::uint64_t{1} << (kNormFracBits + 1)) - 1;  // bits s-CF .. s
    const int shift = binary_point - kNormFracBits;
    if (shift <= 0) return static_cast<std::int64_t>((magnitude.low64() << -shift) & mask);
    const auto& limbs = magnitude.limbs();
    const int limb = shift / 64, offset = shift % 64;
    std::uint64_t window = limbs[limb] >> offset;
    if (offset != 0 && limb + 1 < WideInt::kLimbs) window |= limbs[limb + 1] << (64 - offset);
    return static_cast<std::int64_t>(window & mask);
}

std::int64_t norm_of(const std::int64_t* x, int axes) {
    require_axes(axes);
    for (int a = 0; a < axes; ++a) {
        if (x[a] < 0 || x[a] >= (std::int64_t{2} << kNormFracBits)) {
            throw std::invalid_argument("norm_of: input " + std::to_string(x[a]) + " outside 0 .. 2^(CF+1)-1");
        }
    }
    std::int64_t r = x[0];
    for (int j = 1; j < axes; ++j) {
        std::int64_t y = scaled_input(x[j], j);
        for (int i = 0; i < kCordicStages; ++i) cordic_stage(r, y, i);
    }
    return r;
}

std::int64_t norm_of(const std::vector<std::int64_t>& x) {
    if (x.empty() || x.size() > static_cast<std::size_t>(kMaxAxes)) {
        throw std::invalid_argument("norm_of: " + std::to_string(x.size()) + " axes");
    }
    return norm_of(x.data(), static_cast<int>(x.size()));
}

// ------------------------------------------------------------------ NormPipeline

NormPipeline::NormPipeline(const GovernorConfig& config) : axes_(config.axes), stages_(kCordicStages) {
    config.validate();
    x0_.assign(axes_, 0);
    cx_.assign(static_cast<std::size_t>((axes_ - 1) * stages_), 0);
    cy_.assign(cx_.size(), 0);
    delay_.resize(axes_);
    for (int j = 2; j < axes_; ++j) delay_[j].assign(static_cast<std::size_t>((j - 1) * stages_), 0);
}

void NormPipeline::reset() {
    std::fill(x0_.begin(), x0_.end(), 0);
    std::fill(cx_.begin(), cx_.end(), 0);
    std::fill(cy_.begin(), cy_.end(), 0);
    for (auto& line : delay_) std::fill(line.begin(), line.end(), 0);
}

void NormPipeline::clock(const std::int64_t* x) {
    // Every register takes its new value from the old values: update from the last stage back.
    for (int j = axes_ - 1; j >= 1; --j) {
        const std::size_t base = static_cast<std::size_t>((j - 1) * stages_);
        for (int i = stages_ - 1; i >= 1; --i) {
            std::int64_t nx = cx_[base + i - 1], ny = cy_[base + i - 1];
            cordic_stage(nx, ny, i);
            cx_[base + i] = nx;
            cy_[base + i] = ny;
        }
        // Stage 0: r_{j-1} and x_j of the same sample.
        std::int64_t nx = j == 1 ? x0_[0] : cx_[base - 1];
        const std::int64_t xj = j == 1 ? x0_[1] : delay_[j].back();
        std::int64_t ny = scaled_input(xj, j);
        cordic_stage(nx, ny, 0);
        cx_[base] = nx;
        cy_[base] = ny;
    }
    for (int j = 2; j < axes_; ++j) {
        auto& line = delay_[j];
        for (std::size_t i = line.size() - 1; i >= 1; --i) line[i] = line[i - 1];
        line[0] = x0_[j];
    }
    for (int a = 0; a < axes_; ++a) x0_[a] = x[a];
}

std::int64_t NormPipeline::output() const { return axes_ == 1 ? x0_[0] : cx_.back(); }
std::int64_t NormPipeline::cordic_x(int j, int stage) const { return cx_.at(static_cast<std::size_t>((j - 1) * stages_ + stage)); }
std::int64_t NormPipeline::cordic_y(int j, int stage) const { return cy_.at(static_cast<std::size_t>((j - 1) * stages_ + stage)); }
std::int64_t NormPipeline::sample(int axis) const { return x0_.at(static_cast<std::size_t>(axis)); }

// ------------------------------------------------------------------ GovernorControl

namespace {
uint128 mask_of(int bits) { return bits >= 128 ? ~uint128{0} : (uint128{1} << bits) - 1; }
}  // namespace

GovernorControl::GovernorControl(const GovernorConfig& config)
    : latency_(config.latency()),
      history_mask_((std::uint64_t{1} << config.latency()) - 1),
      cap_(config.budget_cap()) {
    config.validate();
    stop_ahead_ = config.stop_ahead;
    if (stop_ahead_) {
        length_mask_ = mask_of(config.length_width());
        ahead_mask_ = mask_of(config.ahead_width());
        dist_max_ = mask_of(config.stop_distance_width());
    }
    reset();
}

void GovernorControl::reset() {
    feed_ = 0;
    budget_ = 0;
    fired_ = 0;
    in_flight_ = 0;
    k_ = 0;
    warm_ = latency_;  // as rtl/decas_governor.v's reset: a governor held from reset on still warms up
    active_ = pending_ = SegmentProfile{};
    active_valid_ = pending_valid_ = false;
    fault_code_ = 0;
    ra_ = sa_ = dist_ = 0;
    stop_ = false;
}

void GovernorControl::push_profile(const SegmentProfile& profile) {
    if (pending_valid_) throw std::logic_error("governor: a profile is already pending");
    pending_ = profile;
    // the RTL takes L's LW bits of words 7-8 (without the stop ahead they are not used)
    if (stop_ahead_) pending_.length = static_cast<std::uint64_t>(profile.length & length_mask_);
    pending_valid_ = true;
}

std::optional<SegmentProfile> GovernorControl::active_profile() const {
    if (!active_valid_) return std::nullopt;
    return active_;
}

bool GovernorControl::stop_down() const {
    return stop_ && dist_ > (uint128{1} << (kStopFloorLog2 + kStopShift));
}

std::uint64_t GovernorControl::target_feed(bool feed_hold) const {
    if (feed_hold || stop_down()) return 0;
    return k_ >= active_.decel_iteration ? active_.exit : active_.cruise;
}

bool GovernorControl::fire(bool busy, std::int64_t c, bool core_fault, bool iter_ready) const {
    if (core_fault || !iter_ready || !running(busy)) return false;
    return budget_ >= (static_cast<std::int64_t>(in_flight_) + 1) * c * (std::int64_t{1} << kBudgetShift);
}

void GovernorControl::clock(bool busy, bool activate, std::int64_t c, bool core_fault, bool feed_hold,
                            bool iter_ready, uint128 ahead) {
    // The stop ahead (section 3.3) from this clock's registers and inputs: D + floor(B / 2^SH)
    // 2^DS >= (ahead - Sa + Ra) 2^DS, or D saturated.
    bool stop_next = false;
    if (stop_ahead_) {
        const uint128 queued = (ahead - sa_) & ahead_mask_;  // L of the whole segments queued, not activated
        const uint128 need = (queued + ra_) << kStopShift;
        const int128 have = static_cast<int128>(dist_) + static_cast<int128>(budget_ >> kBudgetShift) * (int128{1} << kStopShift);
        stop_next = dist_ == dist_max_ || have >= static_cast<int128>(need);
    }
    const bool take = activate && pending_valid_;
    if (core_fault || fault_code_ != 0) {
        // hold: a fault (the core's or the governor's own) freezes the registers.
    } else if (!busy) {
        feed_ = 0;
        budget_ = 0;
        fired_ = 0;
        in_flight_ = 0;
        k_ = 0;
        warm_ = latency_;
        ra_ = 0;     // the charges still in flight go with F
        dist_ = 0;
    } else if (warm_ > 0) {
        --warm_;
    } else if (active_valid_) {
        const bool fired = fire(true, c, false, iter_ready);
        const bool charged = ((fired_ >> (latency_ - 1)) & 1U) != 0;  // F[P]
        const std::int64_t charge = charged ? c : 0;
        const std::int64_t next = budget_ + static_cast<std::int64_t>(feed_) - (charge << kBudgetShift);
        budget_ = next < cap_ ? next : cap_;
        fired_ = ((fired_ << 1) | (fired ? 1U : 0U)) & history_mask_;
        in_flight_ += (fired ? 1 : 0) - (charged ? 1 : 0);
        const std::uint64_t target = target_feed(feed_hold);
        const std::uint64_t a = active_.accel;
        const std::uint64_t old_feed = feed_;
        bool ramp_down = false;
        if (feed_ < target) {
            feed_ = target - feed_ <= a ? target : feed_ + a;
        } else if (feed_ > target) {
            ramp_down = feed_ - target > a;
            feed_ = ramp_down ? feed_ - a : target;
        }
        k_ += fired ? 1 : 0;
        if (stop_ahead_) {
            ra_ = ra_ >= static_cast<uint128>(charge) ? ra_ - static_cast<uint128>(charge) : 0;
            constexpr int kDown = kBudgetShift - kStopShift;  // V in D's units
            if (feed_ == 0) {
                dist_ = 0;
            } else if (feed_ > old_feed) {
                const uint128 up = (feed_ >> kDown) + ((feed_ & ((std::uint64_t{1} << kDown) - 1)) != 0 ? 1 : 0);
                dist_ = dist_ + up > dist_max_ ? dist_max_ : dist_ + up;
            } else if (ramp_down) {
                const uint128 down = old_feed >> kDown;
                dist_ = dist_ >= down ? dist_ - down : 0;
            }
        }
    }
    // (busy and warmed up without a valid profile cannot happen: the activation that made the
    // core busy took a profile or faulted.)
    if (take && stop_ahead_) {
        ra_ = (ra_ + pending_.length) & ahead_mask_;
        sa_ = (sa_ + pending_.length) & ahead_mask_;
    }
    stop_ = stop_next;
    if (activate) {
        k_ = 0;
        if (pending_valid_) {
            active_ = pending_;
            active_valid_ = true;
            pending_valid_ = false;
        } else if (fault_code_ == 0) {
            fault_code_ = static_cast<int>(GovernorFault::NoProfile);
        }
    }
}

// The budget after `count` quiet clocks from now (before the saturation at CAP): the feed of
// those clocks is V, V + a, .. on a rising ramp (V - a, .. falling), reaching T after
// ramp_clocks() clocks; count <= ramp_clocks() when V != T.
int128 GovernorControl::budget_after(std::uint64_t count) const {
    // count (count - 1) / 2 without a 128-bit division; count <= ramp_clocks() <= 2^VW here.
    const std::uint64_t half = count / 2, odd = count - 2 * half;  // count = 2 half + odd
    const int128 pairs = odd != 0 ? static_cast<int128>(count) * half : static_cast<int128>(half) * (count - 1);
    const int128 j = count;
    const int128 ramp = pairs * static_cast<int128>(active_.accel);
    const std::uint64_t target = target_feed();
    const int128 sum = j * static_cast<int128>(feed_) + (feed_ < target ? ramp : feed_ > target ? -ramp : 0);
    return static_cast<int128>(budget_) + sum;
}

std::uint64_t GovernorControl::ramp_clocks() const {
    constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t target = target_feed();
    const std::uint64_t gap = feed_ < target ? target - feed_ : feed_ - target;
    if (gap == 0) return kForever;
    return (gap + active_.accel - 1) / active_.accel;  // a >= 1 on every valid profile
}

std::uint64_t GovernorControl::quiet_clocks(std::int64_t c) const {
    constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();
    if (warm_ != 0 || !active_valid_ || fault_code_ != 0 || stop_ahead_) return 0;
    if (active_.accel == 0 && feed_ != target_feed()) return 0;  // a = 0: V never moves; step it
    // Clocks until F[P] is set: the oldest fire in flight reaches position P.
    std::uint64_t limit = kForever;
    if (fired_ != 0) {
        const int highest = 63 - __builtin_clzll(fired_);  // F[highest + 1]
        limit = static_cast<std::uint64_t>(latency_ - 1 - highest);
    }
    // A ramp ends after ramp_clocks(); up to there the budget follows budget_after.
    limit = std::min(limit, ramp_clocks());
    // Clocks until B >= (n + 1) c 2^SH, which never exceeds CAP (BW has room for P + 2 of them):
    // the smallest j with budget_after(j) >= need (non-decreasing in j: V >= 0).
    const std::int64_t need = (static_cast<std::int64_t>(in_flight_) + 1) * c * (std::int64_t{1} << kBudgetShift);
    if (budget_ >= need) return 0;
    if (feed_ == target_feed()) {
        if (feed_ == 0) return limit;
        const std::uint64_t to_fire = (static_cast<std::uint64_t>(need - budget_) + feed_ - 1) / feed_;
        return std::min(to_fire, limit);
    }
    if (budget_after(limit) < need) return limit;
    // On a ramp: the root of B + j V +- a j (j - 1) / 2 = need in doubles, then exact steps to
    // the smallest j; a binary search if the estimate is off by more than a few clocks.
    const double a = static_cast<double>(active_.accel) * (feed_ < target_feed() ? 1.0 : -1.0);
    const double b = static_cast<double>(feed_) - a / 2, gap = static_cast<double>(need - budget_);
    const double disc = b * b + 2 * a * gap;
    const double root = disc >= 0 ? (a > 0 ? (-b + std::sqrt(disc)) / a : 2 * gap / (b + std::sqrt(disc))) : 0;
    if (std::isfinite(root) && root >= 1 && root < static_cast<double>(limit)) {
        std::uint64_t j = static_cast<std::uint64_t>(root);
        for (int step = 0; step < 4; ++step) {
            const bool here = budget_after(j) >= need;
            const bool before = budget_after(j - 1) >= need;
            if (here && !before) return j;
            if (before && j > 1) --j;
            else if (!here && j < limit) ++j;
            else break;
        }
    }
    std::uint64_t low = 0, high = limit;  // budget_after(low) < need <= budget_after(high)
    while (high - low > 1) {
        const std::uint64_t middle = low + (high - low) / 2;
        (budget_after(middle) >= need ? high : low) = middle;
    }
    return high;
}

void GovernorControl::skip_quiet_clocks(std::uint64_t count, std::int64_t c) {
    if (count == 0) return;
    if (count > quiet_clocks(c)) throw std::logic_error("governor: skip_quiet_clocks beyond the quiet clocks");
    const int128 budget = budget_after(count);
    budget_ = budget > cap_ ? cap_ : static_cast<std::int64_t>(budget);
    const std::uint64_t target = target_feed();
    if (count >= ramp_clocks()) {
        feed_ = target;
    } else if (feed_ < target) {
        feed_ += count * active_.accel;
    } else if (feed_ > target) {
        feed_ -= count * active_.accel;
    }
    fired_ = count >= 64 ? 0 : (fired_ << count) & history_mask_;
    // n = F[1] + .. + F[P]: a skip past a charge would break it.
    if (__builtin_popcountll(fired_) != in_flight_) throw std::logic_error("governor: skipped past a charge");
}

// ------------------------------------------------------------------ Governor

Governor::Governor(const GovernorConfig& config) : config_(config), pipeline_(config), control_(config) {}

void Governor::reset() {
    pipeline_.reset();
    control_.reset();
}
void Governor::push_profile(const SegmentProfile& profile) { control_.push_profile(profile); }
bool Governor::profile_pending() const { return control_.profile_pending(); }
bool Governor::fire(bool busy, bool core_fault, bool iter_ready) const {
    return control_.fire(busy, pipeline_.output(), core_fault, iter_ready);
}
void Governor::clock(bool busy, bool activate, const std::vector<std::int64_t>& x, bool core_fault, bool feed_hold,
                     bool iter_ready, uint128 ahead) {
    if (x.size() != static_cast<std::size_t>(config_.axes)) {
        throw std::invalid_argument("Governor::clock: " + std::to_string(x.size()) + " inputs for " +
                                    std::to_string(config_.axes) + " axes");
    }
    control_.clock(busy, activate, pipeline_.output(), core_fault, feed_hold, iter_ready, ahead);
    pipeline_.clock(x.data());
}
std::uint64_t Governor::feed() const { return control_.feed(); }
std::int64_t Governor::budget() const { return control_.budget(); }
std::int64_t Governor::norm() const { return pipeline_.output(); }
bool Governor::fault() const { return control_.fault(); }
int Governor::fault_code() const { return control_.fault_code(); }

}  // namespace decas::governor

// plan.cpp -- the host side of the governor (docs/governor.md section 5): the clock caps, the
// feed plan with them, and its rounding to the registers.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/errors.hpp"

namespace decas::governor {

namespace {

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

void require_positive(double value, const char* name, const char* unit) {
    if (!(std::isfinite(value) && value > 0)) {
        throw InputError(std::string("governor option ") + name + ": must be a positive finite number (" + unit +
                         "), got " + number_text(value));
    }
}

void check_request(const FeedRequest& request) {
    require_positive(request.feed, "feed", "BLU/s");
    require_positive(request.accel, "accel", "BLU/s^2");
    require_positive(request.clock_hz, "clock rate", "Hz");
    if (request.rapid_feed) require_positive(*request.rapid_feed, "rapid feed", "BLU/s");
    if (request.clocks_per_iteration < 1) {
        throw InputError("governor option clocks per iteration: must be 1 or more, got " +
                         std::to_string(request.clocks_per_iteration));
    }
    const auto at_most_one_blu_per_clock = [&](double feed, const char* name) {
        if (feed > request.clock_hz) {
            throw InputError(std::string("governor option ") + name + ": " + number_text(feed) +
                             " BLU/s is above one BLU per clock at the clock rate " + number_text(request.clock_hz) +
                             " Hz");
        }
    };
    at_most_one_blu_per_clock(request.feed, "feed");
    if (request.rapid_feed) at_most_one_blu_per_clock(*request.rapid_feed, "rapid feed");
}

// |B'(u)| from the hodograph n (P[i+1] - P[i]), by de Casteljau in doubles.
class Speed {
public:
    explicit Speed(const Segment& segment) : degree_(segment.degree()), axes_(static_cast<int>(segment.points[0].size())) {
        for (int a = 0; a < axes_; ++a) {
            for (int k = 0; k < degree_; ++k) {
                hodograph_.push_back(static_cast<double>(degree_) *
                                     std::ldexp(static_cast<double>(segment.points[k + 1][a] - segment.points[k][a]),
                                                -segment.fraction_bits));
            }
        }
    }
    double at(double u) const {
        double sum = 0;
        std::array<double, kMaxDegree> w{};
        for (int a = 0; a < axes_; ++a) {
            std::copy_n(hodograph_.begin() + a * degree_, degree_, w.begin());
            for (int level = 1; level < degree_; ++level) {
                for (int k = 0; k + level < degree_; ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
            }
            sum += w[0] * w[0];
        }
        return std::sqrt(sum);
    }

private:
    int degree_, axes_;
    std::vector<double> hodograph_;
};

std::uint64_t register_value(double value, const GovernorConfig& config, const std::string& what) {
    const double limit = std::ldexp(1.0, config.feed_width());
    const double rounded = std::nearbyint(value);
    if (!(rounded >= 1 && rounded < limit)) {
        throw InputError("governor: " + what + " is " + number_text(value) + " in register units, outside 1 .. 2^" +
                         std::to_string(config.feed_width()) + " - 1 (the " + std::to_string(config.feed_width()) +
                         "-bit register of " + std::to_string(config.axes) + " axes)");
    }
    return static_cast<std::uint64_t>(rounded);
}

}  // namespace

double clock_feed_cap(const Segment& segment, int m, double clock_hz) {
    constexpr int kSlices = 256;
    const Speed speed(segment);
    double slowest = std::numeric_limits<double>::infinity();
    double left = speed.at(0.0);
    bool moves = left > 0;
    for (int i = 0; i < kSlices; ++i) {
        const double u0 = static_cast<double>(i) / kSlices;
        const double middle = speed.at(u0 + 0.5 / kSlices);
        const double right = speed.at(static_cast<double>(i + 1) / kSlices);
        moves = moves || middle > 0 || right > 0;
        slowest = std::min(slowest, (left + 4 * middle + right) / 6);  // Simpson: the slice's mean
        left = right;
    }
    if (!moves) return 0;
    return clock_hz * (1 - kClockCapMargin) * std::ldexp(slowest, -m);
}

std::uint64_t segment_length(const Segment& segment, int m, int axes) {
    GovernorConfig{axes}.validate();
    const std::unique_ptr<Cascade> cascade = make_cascade(segment, Mode::Exact, m, 0);
    if (cascade->axes() > axes) throw std::invalid_argument("segment_length: more segment axes than governor axes");
    const int s = m * segment.degree() + segment.fraction_bits;
    std::array<std::int64_t, kMaxAxes> x{};
    std::uint64_t length = 0;
    while (!cascade->done()) {
        for (int a = 0; a < cascade->axes(); ++a) x[static_cast<std::size_t>(a)] = normalize_d1(cascade->exact_register(a, 1), s);
        length += static_cast<std::uint64_t>(norm_of(x.data(), axes));
        cascade->step();
    }
    return length;
}

GovernorPlan plan_governor(const Path& path, const std::vector<int>& ms, const GovernorConfig& config,
                           const FeedRequest& request) {
    config.validate();
    check_request(request);
    if (ms.size() != path.segments.size()) {
        throw std::invalid_argument("plan_governor: " + std::to_string(ms.size()) + " values of m for " +
                                    std::to_string(path.segments.size()) + " segments");
    }
    if (path.axis_count() > config.axes) {
        throw std::invalid_argument("plan_governor: a path of " + std::to_string(path.axis_count()) +
                                    " axes on a governor of " + std::to_string(config.axes));
    }
    GovernorPlan result;
    result.config = config;
    result.request = request;

    // The clock caps enter the planner as segment feeds (which only ever lower a segment's cap).
    Path capped = path;
    const double rapid = request.rapid_feed.value_or(request.feed);
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        Segment& segment = capped.segments[i];
        double requested = segment.rapid ? rapid : request.feed;
        if (segment.feed) requested = std::min(requested, *segment.feed);
        const double cap = clock_feed_cap(segment, ms[i], request.clock_hz / request.clocks_per_iteration);
        if (cap > 0 && cap < requested) {
            result.caps.push_back(FeedCap{static_cast<int>(i), requested, cap});
            segment.feed = cap;
        }
    }
    planner::PlanOptions options;
    options.feed = request.feed;
    options.accel = request.accel;
    options.rapid_feed = request.rapid_feed;
    options.junction_deviation = request.junction_deviation;
    options.normal_accel = request.normal_accel;
    result.plan = planner::plan_feed(capped, options);

    // Registers (docs/governor.md section 5).
    const std::size_t n = path.segments.size();
    const double units = config.gain() * std::ldexp(1.0, kNormFracBits + kBudgetShift) / request.clock_hz;
    const double floor_speed = std::sqrt(request.accel * 1.0);
    // v_floor at join i: the governor never runs slower than this, and no faster than the caps
    // of the segments that meet there.
    std::vector<double> join_floor(n + 1, floor_speed);
    for (std::size_t i = 0; i < n; ++i) {
        const double cap = result.plan.segments[i].feed_cap;
        join_floor[i] = std::min(join_floor[i], cap);
        join_floor[i + 1] = std::min(join_floor[i + 1], cap);
    }
    const double accel_register = request.accel * units / request.clock_hz;
    if (!(accel_register < std::ldexp(1.0, config.feed_width()))) {
        throw InputError("governor option accel: " + number_text(request.accel) + " BLU/s^2 is " +
                         number_text(accel_register) + " in register units, beyond the " +
                         std::to_string(config.feed_width()) + "-bit register");
    }
    const std::uint64_t accel = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::nearbyint(accel_register)));
    for (std::size_t i = 0; i < n; ++i) {
        const planner::SegmentPlan& sp = result.plan.segments[i];
        const std::string where = "segment " + std::to_string(i) + ": ";
        SegmentProfile profile;
        profile.cruise = register_value(std::max(sp.cruise_feed, std::min(join_floor[i], join_floor[i + 1])) * units,
                                        config, where + "the cruise feed");
        profile.exit = register_value(std::max(sp.exit_feed, join_floor[i + 1]) * units, config, where + "the exit feed");
        profile.accel = accel;
        const double u = result.plan.arc_lengths[i].u_at(std::min(sp.decel_start, sp.length));
        const double kd = std::floor(std::ldexp(u, ms[i]));
        profile.decel_iteration = static_cast<std::uint32_t>(std::min(kd, 4294967295.0));
        profile.length = segment_length(path.segments[i], ms[i], config.axes);
        result.profiles.push_back(profile);
    }
    return result;
}

}  // namespace decas::governor

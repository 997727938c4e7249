// card_program.cpp -- a path made ready for the card (card_program.hpp).
#include "decas/host/card_program.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "decas/kernel/core_config.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/kernel/subdivide.hpp"

namespace decas::host {

std::vector<std::uint8_t> push_payload(std::span<const PushEntry> entries) {
    std::vector<std::uint8_t> out;
    out.reserve(entries.size() * card::kPushEntryBytes);
    for (const PushEntry& e : entries) {
        out.push_back(static_cast<std::uint8_t>((e.profile ? card::kPushFlagPort : 0) | (e.last ? card::kPushFlagLast : 0)));
        for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>((e.word >> shift) & 0xFFU));
    }
    return out;
}

std::vector<std::uint8_t> config_payload(std::uint8_t address, std::uint32_t value) {
    return {address, static_cast<std::uint8_t>(value >> 24), static_cast<std::uint8_t>(value >> 16),
            static_cast<std::uint8_t>(value >> 8), static_cast<std::uint8_t>(value)};
}

std::size_t CardProgram::entry_count() const {
    std::size_t n = 0;
    for (const auto& e : entries) n += e.size();
    return n;
}

CardProgram plan_card_program(const Path& path, const card::CardConfig& card, const governor::FeedRequest& request) {
    card.validate();
    const CoreConfig core = card.core();
    if (path.axis_count() > core.axes) {
        throw InputError("the path has " + std::to_string(path.axis_count()) + " axes, the card " +
                         std::to_string(core.axes));
    }
    if (path.fraction_bits() > core.frac_bits) {
        throw InputError("the path has " + std::to_string(path.fraction_bits()) + " fraction bits, the card's FRAC_BITS is " +
                         std::to_string(core.frac_bits));
    }
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& s = path.segments[i];
        if (s.rational()) {
            throw InputError("segment " + std::to_string(i) + ": rational; the card's feed governor takes polynomial segments only");
        }
        if (s.degree() > core.degree) {
            throw InputError("segment " + std::to_string(i) + ": degree " + std::to_string(s.degree()) +
                             ", the card's DEGREE is " + std::to_string(core.degree));
        }
    }
    CardProgram program;
    FittedPath fitted = fit_to_m_max(path, core.m_max);
    program.path = std::move(fitted.path);
    program.source = std::move(fitted.source);
    program.split_segments = fitted.split_segments;
    program.rounding_bound = fitted.rounding_bound;
    for (const Segment& s : program.path.segments) program.ms.push_back(std::max(velocity_m(s), kMinM));
    governor::GovernorConfig gov;
    gov.axes = core.axes;
    // The governor normalizes every axis of the card: a path with fewer axes runs on the first ones.
    Path padded = program.path;
    padded.axes.resize(static_cast<std::size_t>(core.axes), "");
    for (Segment& s : padded.segments) {
        for (Point& p : s.points) p.resize(static_cast<std::size_t>(core.axes), 0);
    }
    program.plan = governor::plan_governor(padded, program.ms, gov, request);
    for (std::size_t i = 0; i < program.path.segments.size(); ++i) {
        std::vector<PushEntry> e;
        const std::vector<std::uint32_t> profile = governor::profile_words(program.plan.profiles[i]);
        for (std::size_t w = 0; w < profile.size(); ++w) e.push_back({profile[w], true, w + 1 == profile.size()});
        const std::vector<std::uint32_t> image =
            make_load_image(program.path.segments[i], program.ms[i], static_cast<std::uint32_t>(i), core);
        for (std::size_t w = 0; w < image.size(); ++w) e.push_back({image[w], false, w + 1 == image.size()});
        program.entries.push_back(std::move(e));
    }
    return program;
}

namespace {
void check_full(int full, const char* who) {
    if (full < static_cast<int>(card::kOverrideFullMin) || full > static_cast<int>(card::kOverrideFullMax)) {
        throw InputError(std::string(who) + ": FULL must be " + std::to_string(card::kOverrideFullMin) + " .. " +
                         std::to_string(card::kOverrideFullMax) + " %");
    }
}
}  // namespace

void plan_for_override(Path& path, governor::FeedRequest& request, int full) {
    check_full(full, "override");
    const double scale = full / 100.0;
    request.feed *= scale;
    if (request.rapid_feed) *request.rapid_feed *= scale;
    for (Segment& segment : path.segments) {
        if (segment.feed) *segment.feed *= scale;
    }
}

std::uint16_t override_ramp_clocks(double planned_feed, double clock_hz, int full, double accel) {
    for (const double v : {planned_feed, clock_hz, accel}) {
        if (!std::isfinite(v) || v <= 0) throw InputError("override ramp: the feed, clock and acceleration must be positive");
    }
    check_full(full, "override ramp");
    const double clocks = std::ceil(planned_feed * clock_hz / (static_cast<double>(full) * accel));
    if (clocks > static_cast<double>(card::kOverrideRampMax)) {
        throw InputError("override ramp: " + std::to_string(static_cast<long long>(clocks)) +
                         " clocks per percent needed, the card's RAMP holds at most " + std::to_string(card::kOverrideRampMax));
    }
    return static_cast<std::uint16_t>(std::max(1.0, clocks));
}

}  // namespace decas::host

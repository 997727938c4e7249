// cascade.hpp -- the cascaded de Casteljau DDA of one segment, in both modes.
//
// A Cascade runs one segment iteration by iteration (step()), exactly as the RTL does, and
// exposes its registers for debugging and lockstep comparison. docs/algorithm.md is the spec.
//
// Errors: make_* throw std::invalid_argument on arguments outside their preconditions (a bug of
// the caller: choose m with kernel/plan.hpp); the register views throw std::logic_error when
// asked of the other mode. A paper-mode overflow is a result, not an exception (overflowed()).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas {

// Where a paper-mode integrand left its range: iteration (0-based), axis, point (r, k).
struct CascadeOverflowAt {
    std::uint64_t iteration = 0;
    int axis = 0, r = 0, k = 0;
    // A rational segment (docs/algorithm.md 7.3): the iteration would need two steps on `axis`
    // (m too small); r and k are unused.
    bool rational = false;
    std::string describe() const;  // "paper-mode integrand overflow at iteration ..."
};

// The per-iteration interface. One object runs one segment of 2^m iterations.
class Cascade {
public:
    virtual ~Cascade() = default;
    // Performs one iteration; returns the signed step of each axis (unused axes are 0).
    // Precondition: !done() and !overflowed(). In paper mode an integrand may leave its range
    // (m too small for the published method): then overflowed() turns true, the returned steps
    // are not meaningful, and the cascade must not be stepped again.
    virtual StepVector step() = 0;
    bool overflowed() const { return overflow_.has_value(); }
    const std::optional<CascadeOverflowAt>& overflow() const { return overflow_; }
    std::uint64_t iteration() const { return iteration_; }        // iterations done so far
    std::uint64_t iterations() const { return std::uint64_t{1} << m_; }
    bool done() const { return iteration_ >= iterations(); }
    int axes() const { return axes_; }
    int m() const { return m_; }

    // Debug view of the registers. Exact: register t of an axis (t = 0 is X), as a WideInt.
    // Paper: integrand/accumulator of point (r, k).
    virtual WideInt exact_register(int axis, int t) const;
    virtual std::int64_t paper_integrand(int axis, int r, int k) const;
    virtual std::int64_t paper_accumulator(int axis, int r, int k) const;
    // Rational: T_t of an axis and the shared V_t (docs/algorithm.md 7.1), exact.
    virtual WideInt rational_remainder(int axis, int t) const;
    virtual WideInt rational_weight(int t) const;

protected:
    Cascade(int axes, int m) : axes_(axes), m_(m) {}
    int axes_;
    int m_;
    std::uint64_t iteration_ = 0;
    std::optional<CascadeOverflowAt> overflow_;
};


std::unique_ptr<Cascade> make_exact_cascade(const ExactSetup& setup);
std::unique_ptr<Cascade> make_paper_cascade(const PaperSetup& setup);
std::unique_ptr<Cascade> make_rational_cascade(const RationalSetup& setup);

// Builds the cascade for `segment` in `mode` with the given m (scale degree for exact mode:
// `scale_degree`, or the segment's degree when 0). A rational segment in exact mode, and every
// segment in rational mode, runs the rational cascade; paper mode takes polynomial segments only
// (std::invalid_argument otherwise).
std::unique_ptr<Cascade> make_cascade(const Segment& segment, Mode mode, int m, int scale_degree = 0);

}  // namespace decas

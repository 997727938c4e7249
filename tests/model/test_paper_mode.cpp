// Paper mode: the published method. A line is exact; above degree 1 it shows the flaws the
// paper admits (errors beyond the lattice limit, paths that do not close). The figures are
// pinned to the table of docs/paper-mode.md (printed by decas_paper_figures).
#include <gtest/gtest.h>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/test/figures.hpp"

namespace decas {
namespace {

TEST(PaperMode, LineMatchesExactMode) {
    const Segment line{{{0, 0, 0}, {-250, 77, 1000}}};
    const int m = choose_m(line, Mode::Paper, 0, 0);
    auto paper = make_cascade(line, Mode::Paper, m);
    auto exact = make_cascade(line, Mode::Exact, m);
    while (!paper->done()) ASSERT_EQ(paper->step(), exact->step()) << "iteration " << paper->iteration();
}

TEST(PaperMode, IntegrandsFollowTheParentsPulses) {
    // Level-2 integrand of a quadratic = 2 (Q_1^1 - Q_0^1): starts at 2 (P_1 - P_0) and moves by
    // 2 per parent pulse.
    const Segment segment{{{0}, {64}, {64}}};
    auto cascade = make_cascade(segment, Mode::Paper, 8);
    EXPECT_EQ(cascade->paper_integrand(0, 1, 0), 64);
    EXPECT_EQ(cascade->paper_integrand(0, 1, 1), 0);
    EXPECT_EQ(cascade->paper_integrand(0, 2, 0), 128);
    EXPECT_EQ(cascade->paper_accumulator(0, 2, 0), 128);
    int parent_pulses = 0;
    while (!cascade->done()) {
        const std::int64_t before = cascade->paper_accumulator(0, 1, 0);
        cascade->step();
        if (cascade->paper_accumulator(0, 1, 0) < before) ++parent_pulses;  // wrapped: pulse +1
        ASSERT_EQ(cascade->paper_integrand(0, 2, 0), 128 - 2 * parent_pulses);
    }
    EXPECT_EQ(parent_pulses, 64);
}

TEST(PaperMode, PublishedFlawsOnFixedSeeds) {
    // The same call as decas_paper_figures (200 segments, legs <= 500, seed 1 + degree).
    const ModeFigures line = mode_figures(Mode::Paper, 1, 2, 500, 200, 2);
    EXPECT_EQ(line.not_closed, 0);
    EXPECT_LE(line.max_axis_error, 0.5 + 1e-9);
    const ModeFigures quadratic = mode_figures(Mode::Paper, 2, 2, 500, 200, 3);
    const ModeFigures cubic = mode_figures(Mode::Paper, 3, 2, 500, 200, 4);
    const ModeFigures quintic = mode_figures(Mode::Paper, 5, 2, 500, 200, 6);
    EXPECT_GT(quadratic.max_axis_error, 0.5);
    EXPECT_GT(cubic.max_axis_error, 0.5);
    EXPECT_GT(quintic.max_axis_error, 2.0);
    EXPECT_GT(quintic.not_closed, 0);
    EXPECT_GE(quintic.max_closure, 2.0);
    // Pinned values of docs/paper-mode.md.
    EXPECT_NEAR(quadratic.max_axis_error, 1.394, 1e-3);
    EXPECT_NEAR(cubic.max_axis_error, 2.353, 1e-3);
    EXPECT_NEAR(quintic.max_axis_error, 5.036, 1e-3);
    EXPECT_EQ(quintic.not_closed, 189);
    // Exact mode on the same segments: always closed, within half a unit.
    const ModeFigures exact = mode_figures(Mode::Exact, 5, 2, 500, 200, 6);
    EXPECT_EQ(exact.not_closed, 0);
    EXPECT_LE(exact.max_axis_error, 0.5 + 1e-9);
}

TEST(PaperMode, MIsChosenByDryRunAndCheckedWhenGiven) {
    const Segment segment{{{0, 0}, {3, 0}, {-3, 1}, {4, 0}, {-2, 2}, {0, 0}}};
    const int m = choose_m(segment, Mode::Paper, 0, 0);
    EXPECT_GE(m, velocity_m(segment));
    auto cascade = make_cascade(segment, Mode::Paper, m);
    while (!cascade->done() && !cascade->overflowed()) cascade->step();
    EXPECT_FALSE(cascade->overflowed());
    EXPECT_TRUE(m_is_valid(segment, Mode::Paper, m));
    // The velocity bound alone is too small here for the published method.
    if (m > velocity_m(segment)) {
        EXPECT_THROW(choose_m(segment, Mode::Paper, velocity_m(segment), 0), InputError);
        auto tight = make_cascade(segment, Mode::Paper, velocity_m(segment));
        while (!tight->done() && !tight->overflowed()) tight->step();
        ASSERT_TRUE(tight->overflowed());
        EXPECT_FALSE(paper_runs_clean(segment, velocity_m(segment)));
        EXPECT_NE(m_problem(segment, Mode::Paper, velocity_m(segment)).find("too small for paper mode"), std::string::npos);
        EXPECT_NE(tight->overflow()->describe().find("paper-mode integrand overflow at iteration"), std::string::npos);
    }
}

}  // namespace
}  // namespace decas

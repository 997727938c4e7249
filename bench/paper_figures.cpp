// paper_figures -- prints the accuracy of both modes over fixed random segments, degree by
// degree: the table in docs/paper-mode.md. Usage: decas_paper_figures [count] [seed]
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

#include "decas/test/figures.hpp"

int main(int argc, char** argv) {
    const int count = argc > 1 ? std::atoi(argv[1]) : 200;
    const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    std::printf("%d random 2-axis segments per row, legs up to 500 BLU, seed %llu\n", count, seed);
    std::printf("| degree | mode | mean max axis error | max axis error | max closure | segments not closed |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (int degree = 1; degree <= 7; ++degree) {
        for (decas::Mode mode : {decas::Mode::Paper, decas::Mode::Exact}) {
            const decas::ModeFigures f = decas::mode_figures(mode, degree, 2, 500, count, seed + degree);
            std::printf("| %d | %s | %.3f | %.3f | %.0f | %d of %d |\n", degree, decas::mode_name(mode),
                        f.mean_max_axis_error, f.max_axis_error, f.max_closure, f.not_closed, f.segments);
        }
    }
    return 0;
}

// cascade.cpp -- the Cascade base defaults and the mode dispatch of make_cascade.
#include <stdexcept>
#include <string>

#include "decas/kernel/cascade.hpp"

namespace decas {

std::string CascadeOverflowAt::describe() const {
    if (rational) {
        return "rational segment needs two steps in one iteration at iteration " + std::to_string(iteration) +
               ", axis " + std::to_string(axis) + " (m too small)";
    }
    return "paper-mode integrand overflow at iteration " + std::to_string(iteration) + ", axis " +
           std::to_string(axis) + ", point (" + std::to_string(r) + "," + std::to_string(k) + ")";
}

WideInt Cascade::exact_register(int, int) const { throw std::logic_error("not an exact-mode cascade"); }
std::int64_t Cascade::paper_integrand(int, int, int) const { throw std::logic_error("not a paper-mode cascade"); }
std::int64_t Cascade::paper_accumulator(int, int, int) const { throw std::logic_error("not a paper-mode cascade"); }
WideInt Cascade::rational_remainder(int, int) const { throw std::logic_error("not a rational cascade"); }
WideInt Cascade::rational_weight(int) const { throw std::logic_error("not a rational cascade"); }

std::unique_ptr<Cascade> make_cascade(const Segment& segment, Mode mode, int m, int scale_degree) {
    const int n = scale_degree > 0 ? scale_degree : segment.degree();
    if (mode == Mode::Rational || (mode == Mode::Exact && segment.rational())) {
        return make_rational_cascade(make_rational_setup(segment, m, n));
    }
    if (mode == Mode::Exact) return make_exact_cascade(make_exact_setup(segment, m, n));
    if (segment.rational()) throw std::invalid_argument("make_cascade: paper mode takes polynomial segments only");
    return make_paper_cascade(make_paper_setup(segment, m));
}

}  // namespace decas

// cascade.cpp -- the Cascade base defaults and the mode dispatch of make_cascade.
#include <stdexcept>
#include <string>

#include "decas/kernel/cascade.hpp"

namespace decas {

std::string CascadeOverflowAt::describe() const {
    return "paper-mode integrand overflow at iteration " + std::to_string(iteration) + ", axis " +
           std::to_string(axis) + ", point (" + std::to_string(r) + "," + std::to_string(k) + ")";
}

WideInt Cascade::exact_register(int, int) const { throw std::logic_error("not an exact-mode cascade"); }
std::int64_t Cascade::paper_integrand(int, int, int) const { throw std::logic_error("not a paper-mode cascade"); }
std::int64_t Cascade::paper_accumulator(int, int, int) const { throw std::logic_error("not a paper-mode cascade"); }

std::unique_ptr<Cascade> make_cascade(const Segment& segment, Mode mode, int m, int scale_degree) {
    if (mode == Mode::Exact) {
        return make_exact_cascade(make_exact_setup(segment, m, scale_degree > 0 ? scale_degree : segment.degree()));
    }
    return make_paper_cascade(make_paper_setup(segment, m));
}

}  // namespace decas

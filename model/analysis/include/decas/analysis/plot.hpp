// plot.hpp -- an SVG picture of a run for a person: exact curve, control polygon, stepped path,
// and the contour error along the path.
#pragma once

#include <string>

#include "decas/formats/report.hpp"
#include "decas/kernel/path.hpp"
#include "decas/formats/steps.hpp"

namespace decas {

std::string render_plot_svg(const Path& path, const StepFile& steps, const Report& report,
                            const std::string& title);

}  // namespace decas

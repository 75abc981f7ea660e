#pragma once
/// The plan report page (issue 11): one self-contained HTML file (pictures as PNG data URIs, plots
/// as inline SVG, the 3-D scene as base64 GLB with three.js inlined) that opens offline from any
/// folder. Every section whose inputs are absent says so. Opened with the fragment #selftest,
/// the page checks itself (console errors, decoded picture sizes, the 3-D view, the step
/// slider, Pareto markers, comparison bars) and writes the result as JSON into <pre id="selftest-result">.
#include <string>

#include "apps/report/inputs.hpp"
#include "apps/report/pictures.hpp"

namespace asmplan::report {

/// The page for `inputs`; pictures and the 3-D view need both `assembly` and `relations`.
std::string report_html(const ReportInputs& inputs, const PictureSizes& sizes = {});

/// RFC 4648 base64 of `bytes` (with padding), for data URIs.
std::string base64(const std::string& bytes);

}  // namespace asmplan::report
